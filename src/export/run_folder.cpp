// Reading a run folder: the CSV files by column name, run.json with nlohmann_json.
#include "export/run_folder.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <type_traits>

#include "export/csv_table.hpp"
#include "export/json_integer.hpp"
#include "export/run_schema.hpp"

namespace rainslide::exporter {

namespace {

namespace fs = std::filesystem;

int to_int(const CsvTable& t, std::size_t row, std::size_t col) {
  const std::int64_t v = t.integer(row, col);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    throw std::runtime_error(t.where(row) + "column '" + t.header()[col] + "': " +
                             std::to_string(v) + " is out of range");
  return static_cast<int>(v);
}

// A reader of a column that older writers did not write: its value, or NaN when it is absent.
auto optional_real(const CsvTable& t, std::string_view name) {
  const bool has = t.has_column(name);
  const std::size_t c = has ? t.column(name) : 0;
  return [&t, has, c](std::size_t r) {
    return has ? t.real(r, c) : std::numeric_limits<double>::quiet_NaN();
  };
}

std::vector<TimeseriesRow> read_timeseries(const CsvTable& t) {
  namespace col = schema::timeseries;
  const auto c_step = t.column(col::step), c_rain = t.column(col::rain_time),
             c_dyn = t.column(col::dynamics_time), c_ke = t.column(col::kinetic_energy),
             c_moving = t.column(col::moving), c_trig = t.column(col::triggered),
             c_left = t.column(col::left), c_on = t.column(col::on_slope),
             c_speed = t.column(col::mean_speed_moving), c_water = t.column(col::total_water),
             c_mus = t.column(col::mean_static_friction),
             c_mud = t.column(col::mean_dynamic_friction),
             c_rain_i = t.column(col::rain_intensity), c_events = t.column(col::events);
  // Columns of the water model: absent from folders written before it, then NaN.
  const auto runoff = optional_real(t, col::runoff),
             saturation = optional_real(t, col::mean_saturation),
             pressure = optional_real(t, col::mean_pore_pressure_ratio),
             max_pressure = optional_real(t, col::max_pore_pressure_ratio),
             min_fs = optional_real(t, col::min_factor_of_safety),
             mean_fs = optional_real(t, col::mean_factor_of_safety),
             below_one = optional_real(t, col::below_one);
  std::vector<TimeseriesRow> rows(t.rows());
  for (std::size_t r = 0; r < t.rows(); ++r) {
    auto& o = rows[r];
    o.step = t.integer(r, c_step);
    o.rain_time = t.real(r, c_rain);
    o.dynamics_time = t.real(r, c_dyn);
    o.kinetic_energy = t.real(r, c_ke);
    o.moving = to_int(t, r, c_moving);
    o.triggered = t.integer(r, c_trig);
    o.left = to_int(t, r, c_left);
    o.on_slope = to_int(t, r, c_on);
    o.mean_speed_moving = t.real(r, c_speed);
    o.total_water = t.real(r, c_water);
    o.mean_static_friction = t.real(r, c_mus);
    o.mean_dynamic_friction = t.real(r, c_mud);
    o.rain_intensity = t.real(r, c_rain_i);
    o.events = t.integer(r, c_events);
    o.runoff = runoff(r);
    o.mean_saturation = saturation(r);
    o.mean_pore_pressure_ratio = pressure(r);
    o.max_pore_pressure_ratio = max_pressure(r);
    o.min_factor_of_safety = min_fs(r);
    o.mean_factor_of_safety = mean_fs(r);
    const double below = below_one(r);
    o.below_one = std::isfinite(below) ? static_cast<int>(below) : -1;
  }
  return rows;
}

std::vector<engine::EventRecord> read_events(const CsvTable& t) {
  namespace col = schema::events;
  const auto c_id = t.column(col::id), c_trig = t.column(col::trigger_time),
             c_start = t.column(col::start_dynamics_time),
             c_end = t.column(col::end_dynamics_time), c_dur = t.column(col::duration),
             c_part = t.column(col::particles), c_left = t.column(col::left),
             c_peak = t.column(col::peak_kinetic_energy),
             c_int = t.column(col::kinetic_energy_integral),
             c_first = t.column(col::first_particle), c_fx = t.column(col::first_x),
             c_fy = t.column(col::first_y);
  std::vector<engine::EventRecord> rows(t.rows());
  for (std::size_t r = 0; r < t.rows(); ++r) {
    auto& e = rows[r];
    e.id = t.integer(r, c_id);
    e.trigger_time = t.real(r, c_trig);
    e.start_dynamics_time = t.real(r, c_start);
    e.end_dynamics_time = t.real(r, c_end);
    e.duration = t.real(r, c_dur);
    e.particles = to_int(t, r, c_part);
    e.left = to_int(t, r, c_left);
    e.peak_kinetic_energy = t.real(r, c_peak);
    e.kinetic_energy_integral = t.real(r, c_int);
    e.first_particle = to_int(t, r, c_first);
    e.first_x = t.real(r, c_fx);
    e.first_y = t.real(r, c_fy);
  }
  return rows;
}

std::vector<engine::TriggerRecord> read_triggers(const CsvTable& t) {
  namespace col = schema::triggers;
  const auto c_rain = t.column(col::rain_time), c_dyn = t.column(col::dynamics_time),
             c_part = t.column(col::particle), c_event = t.column(col::event),
             c_x = t.column(col::x), c_y = t.column(col::y);
  std::vector<engine::TriggerRecord> rows(t.rows());
  for (std::size_t r = 0; r < t.rows(); ++r) {
    auto& g = rows[r];
    g.rain_time = t.real(r, c_rain);
    g.dynamics_time = t.real(r, c_dyn);
    g.particle = to_int(t, r, c_part);
    g.event = t.integer(r, c_event);
    g.x = t.real(r, c_x);
    g.y = t.real(r, c_y);
  }
  return rows;
}

std::vector<ParticleRow> read_particles(const CsvTable& t) {
  namespace col = schema::particles;
  const auto c_id = t.column(col::id), c_x0 = t.column(col::x0), c_y0 = t.column(col::y0),
             c_x = t.column(col::x), c_y = t.column(col::y), c_vx = t.column(col::vx),
             c_vy = t.column(col::vy), c_mass = t.column(col::mass),
             c_water = t.column(col::water), c_status = t.column(col::status);
  // The water model's columns: absent from folders written before it, then NaN.
  const auto saturation = optional_real(t, col::saturation),
             pressure = optional_real(t, col::pore_pressure_ratio);
  std::vector<ParticleRow> rows(t.rows());
  for (std::size_t r = 0; r < t.rows(); ++r) {
    auto& p = rows[r];
    p.id = to_int(t, r, c_id);
    p.x0 = t.real(r, c_x0);
    p.y0 = t.real(r, c_y0);
    p.x = t.real(r, c_x);
    p.y = t.real(r, c_y);
    p.vx = t.real(r, c_vx);
    p.vy = t.real(r, c_vy);
    p.mass = t.real(r, c_mass);
    p.water = t.real(r, c_water);
    p.saturation = saturation(r);
    p.pore_pressure_ratio = pressure(r);
    try {
      p.status = parse_particle_status(t.text(r, c_status));
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(t.where(r) + "column 'status': " + e.what());
    }
  }
  return rows;
}

std::vector<TriggerVsSlopeRow> read_trigger_vs_slope(const CsvTable& t) {
  namespace col = schema::trigger_vs_slope;
  const auto c_slope = t.column(col::slope_angle), c_time = t.column(col::trigger_time),
             c_pred = t.column(col::predicted);
  std::vector<TriggerVsSlopeRow> rows(t.rows());
  for (std::size_t r = 0; r < t.rows(); ++r) {
    rows[r].slope_angle = t.real(r, c_slope);
    rows[r].trigger_time = t.real(r, c_time);
    rows[r].predicted = t.real(r, c_pred);
  }
  return rows;
}

RunInfo read_run_json(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open for reading");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    // A syntax error (e.what() carries "at line L, column C"), or a number past a double
    // (out_of_range 406, found by fuzzing), both named with the file.
    throw std::runtime_error(file.string() + ": " + e.what());
  }
  if (!j.is_object()) throw std::runtime_error(file.string() + ":1: expected a JSON object");
  RunInfo info;
  // Before any other field: a folder of a layout this build does not know is refused whole.
  if (j.contains("schema")) {
    const auto& v = j.at("schema");
    if (!v.is_number_integer() || v.get<std::int64_t>() < 1)
      throw std::runtime_error(file.string() +
                               ": field 'schema': expected a version number >= 1, not " +
                               v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
    const auto version = v.get<std::int64_t>();
    if (version > schema::kRunFolderVersion)
      throw std::runtime_error(file.string() + ": run folder schema " + std::to_string(version) +
                               ": this build of rainslide reads schemas 1 to " +
                               std::to_string(schema::kRunFolderVersion) +
                               " (the folder was written by a newer rainslide; plot it with that)");
    info.schema = static_cast<int>(version);
  }
  const auto field = [&](const char* name, auto& out) {
    if (!j.contains(name)) return;  // older writers may omit some fields
    try {
      using T = std::decay_t<decltype(out)>;
      if constexpr (std::is_integral_v<T>)
        out = json_integer<T>(j.at(name));
      else
        j.at(name).get_to(out);
    } catch (const std::exception& e) {  // nlohmann's type errors and json_integer's range
      throw std::runtime_error(file.string() + ": field '" + name + "': " + e.what());
    }
  };
  field("scenario", info.scenario);
  field("seed", info.seed);
  field("version", info.version);
  field("until", info.until);
  field("reading", info.reading);
  field("units_name", info.units_name);
  field("status", info.status);
  field("wall_seconds", info.wall_seconds);
  field("steps", info.steps);
  if (j.contains("params")) {
    const auto& params = j.at("params");
    if (!params.is_object())
      throw std::runtime_error(file.string() + ": field 'params': expected an object");
    for (const auto& [name, value] : params.items()) {
      if (value.is_boolean())
        info.params[name] = value.get<bool>();
      else if (value.is_number())
        info.params[name] = value.get<double>();
      else if (value.is_string())
        info.params[name] = value.get<std::string>();
      else
        throw std::runtime_error(file.string() + ": params." + name +
                                 ": expected a number, boolean or string");
    }
  }
  return info;
}

}  // namespace

RunInfo read_run_info(const fs::path& file) { return read_run_json(file); }

engine::ParticleStatus parse_particle_status(const std::string& text) {
  if (text == "resting") return engine::ParticleStatus::kResting;
  if (text == "moving") return engine::ParticleStatus::kMoving;
  if (text == "left") return engine::ParticleStatus::kLeft;
  throw std::invalid_argument("'" + text + "' is not a particle status (resting, moving, left)");
}

const char* particle_status_name(engine::ParticleStatus status) {
  switch (status) {
    case engine::ParticleStatus::kResting: return "resting";
    case engine::ParticleStatus::kMoving: return "moving";
    case engine::ParticleStatus::kLeft: return "left";
  }
  return "unknown";
}

std::string RunData::scenario() const {
  if (info && !info->scenario.empty()) return info->scenario;
  return folder.filename().string();
}
std::uint64_t RunData::seed() const { return info ? info->seed : 0; }
std::string RunData::version() const { return info ? info->version : std::string("unknown"); }

RunData read_run_folder(const fs::path& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw std::runtime_error(folder.string() + ": not a directory (expected a run folder)");
  RunData run;
  run.folder = folder;
  int found = 0;
  const auto load = [&](std::string_view name, bool& has, auto reader, auto& out) {
    const fs::path file = folder / name;
    if (!fs::exists(file, ec)) {
      run.notes.push_back(std::string(name) + " not found in " + folder.string());
      return;
    }
    const CsvTable table = CsvTable::read(file);
    out = reader(table);
    run.notes.insert(run.notes.end(), table.warnings().begin(), table.warnings().end());
    has = true;
    ++found;
  };
  const fs::path json = folder / "run.json";
  if (fs::exists(json, ec) && fs::is_regular_file(json, ec) && fs::file_size(json, ec) == 0) {
    // What a writer that truncated it before writing left (older versions, on any failure):
    // the data files still plot.
    run.notes.push_back("run.json in " + folder.string() +
                        " is empty (its run stopped while writing it): scenario, seed and "
                        "version unknown");
  } else if (fs::exists(json, ec)) {
    run.info = read_run_json(json);
    ++found;
  } else {
    run.notes.push_back("run.json not found in " + folder.string() +
                        ": scenario, seed and version unknown");
  }
  load(schema::timeseries::kFile, run.has_timeseries, read_timeseries, run.timeseries);
  load(schema::events::kFile, run.has_events, read_events, run.events);
  load(schema::triggers::kFile, run.has_triggers, read_triggers, run.triggers);
  load(schema::particles::kFile, run.has_particles, read_particles, run.particles);
  // trigger_vs_slope.csv only comes from the Fig. 3b scenario: its absence is not worth a note.
  const fs::path tvs = folder / schema::trigger_vs_slope::kFile;
  if (fs::exists(tvs, ec)) {
    const CsvTable table = CsvTable::read(tvs);
    run.trigger_vs_slope = read_trigger_vs_slope(table);
    run.notes.insert(run.notes.end(), table.warnings().begin(), table.warnings().end());
    run.has_trigger_vs_slope = true;
    ++found;
  }
  if (found == 0)
    throw std::runtime_error(folder.string() +
                             ": not a run folder (none of run.json, timeseries.csv, events.csv, "
                             "triggers.csv, particles.csv, trigger_vs_slope.csv)");
  return run;
}

}  // namespace rainslide::exporter
