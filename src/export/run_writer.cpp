// The run folder, written incrementally so nothing computed is lost when a run stops early.
#include "export/run_writer.hpp"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "engine/param_table.hpp"
#include "engine/units.hpp"
#include "export/number_format.hpp"
#include "export/run_schema.hpp"
#include "export/xyz.hpp"

namespace rainslide::exporter {
namespace {

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// errno after a failed open or flush, in words (the streams do not keep it).
std::string reason() {
  const int error = errno;
  return error != 0 ? std::strerror(error) : "write error";
}

std::ofstream open_file(const std::filesystem::path& path) {
  errno = 0;
  std::ofstream out(path, std::ios::trunc);
  if (!out)
    throw OutputError("cannot write " + path.string() + ": " + reason() +
                      " (is the folder writable?)");
  return out;
}

// `text` as FILE.tmp, then renamed over FILE: the old file stays until the new one is whole.
void write_whole(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::path temporary = path;
  temporary += ".tmp";
  std::error_code ec;
  {
    std::ofstream out = open_file(temporary);
    errno = 0;
    out << text;
    out.flush();
    if (!out) {
      const std::string why = reason();
      std::filesystem::remove(temporary, ec);
      throw OutputError("cannot write " + temporary.string() + ": " + why + " (" +
                        path.filename().string() + " keeps its previous version)");
    }
  }
  std::filesystem::rename(temporary, path, ec);
  if (ec) throw OutputError("cannot rename " + temporary.string() + " to " + path.string() + ": " +
                            ec.message());
}

template <class... Values>
void put_row(std::ostream& out, const Values&... values) {
  bool first = true;
  auto put = [&](const auto& v) {
    if (!first) out << ',';
    first = false;
    if constexpr (std::is_floating_point_v<std::decay_t<decltype(v)>>) put_number(out, v);
    else out << v;
  };
  (put(values), ...);
  out << '\n';
}

// A row of a schema file: one value per column, checked when it is compiled.
template <std::size_t N, class... Values>
void put_record(std::ostream& out, const std::array<std::string_view, N>& /*columns*/,
                const Values&... values) {
  static_assert(sizeof...(Values) == N, "a row has one value per column of its schema");
  put_row(out, values...);
}

const char* status_name(engine::ParticleStatus s) {
  switch (s) {
    case engine::ParticleStatus::kResting: return "resting";
    case engine::ParticleStatus::kMoving: return "moving";
    case engine::ParticleStatus::kLeft: return "left";
  }
  return "?";
}

void put_event(std::ostream& out, const engine::EventRecord& e) {
  put_record(out, schema::events::kColumns, e.id, e.trigger_time, e.start_dynamics_time,
             e.end_dynamics_time, e.duration, e.particles, e.left, e.peak_kinetic_energy,
             e.kinetic_energy_integral, e.first_particle, e.first_x, e.first_y);
}

}  // namespace

RunWriter::RunWriter(const std::filesystem::path& dir, RunWriterConfig info, const engine::Simulation& sim)
    : dir_(dir), info_(std::move(info)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw OutputError("cannot create output folder " + dir_.string() + ": " + ec.message());
  lock_ = FolderLock(dir_);
  timeseries_ = open_file(dir_ / "timeseries.csv");
  events_ = open_file(dir_ / "events.csv");
  triggers_ = open_file(dir_ / "triggers.csv");
  timeseries_ << schema::header(schema::timeseries::kColumns);
  events_ << schema::header(schema::events::kColumns);
  triggers_ << schema::header(schema::triggers::kColumns);
  if (info_.frame_interval > 0 || info_.event_frame_interval > 0) {
    frames_ = open_file(dir_ / "frames.xyz");
    next_frame_ = sim.observables().rain_time;
    if (info_.vtk) {
      std::filesystem::create_directories(dir_ / "frames", ec);
      if (ec)
        throw OutputError("cannot create " + (dir_ / "frames").string() + ": " + ec.message());
    }
  }
  initial_params_ = sim.params();
  x0_ = sim.particles().x;
  y0_ = sim.particles().y;
  write_run_json(sim, "running", "", 0);
  write_step(sim);  // the initial state is row 0
  flush();          // a file that cannot be written is found before the run, not after it
}

void RunWriter::check(const std::ofstream& stream, const char* file) {
  if (!stream.is_open() || stream) return;
  // The first failure of a file keeps its reason: errno is gone by the next check.
  std::string& failure = failures_[file];
  if (failure.empty())
    failure = "cannot write " + (dir_ / file).string() + ": " + reason() +
              " (rows flushed before are kept)";
  throw OutputError(failure);
}

void RunWriter::write_step(const engine::Simulation& sim) {
  errno = 0;  // so that check() reports this step's failure, not an older one
  const auto& o = sim.observables();
  const bool active = o.moving > 0 || o.triggered != last_triggered_ || o.substeps > 0;
  last_triggered_ = o.triggered;
  if (active || o.step == 0 || ++quiet_since_row_ >= info_.quiet_stride) {
    quiet_since_row_ = 0;
    const auto& slope = sim.slope_state();
    put_record(timeseries_, schema::timeseries::kColumns, o.step, o.rain_time, o.dynamics_time,
               o.kinetic_energy, o.moving, o.triggered, o.left, o.on_slope, o.mean_speed_moving,
               o.total_water, slope.mean_static_friction, slope.mean_dynamic_friction,
               o.rain_intensity, o.events, o.runoff, slope.mean_saturation,
               slope.mean_pore_pressure_ratio, slope.max_pore_pressure_ratio,
               slope.min_factor_of_safety, slope.mean_factor_of_safety, slope.below_one);
  }
  const auto& triggers = sim.triggers();
  for (; triggers_written_ < triggers.size(); ++triggers_written_) {
    const auto& t = triggers[triggers_written_];
    put_record(triggers_, schema::triggers::kColumns, t.rain_time, t.dynamics_time, t.particle,
               t.event, t.x, t.y);
  }
  const auto& events = sim.events();
  for (; events_written_ < events.size() && !events[events_written_].ongoing(); ++events_written_)
    put_event(events_, events[events_written_]);
  if (frames_.is_open()) write_due_frame(sim);
  // A row that did not fit the buffer went to the file just now: a failure shows here at once.
  check(timeseries_, "timeseries.csv");
  check(triggers_, "triggers.csv");
  check(events_, "events.csv");
  check(frames_, "frames.xyz");
  if (now_ns() - last_flush_ns_ > 1'000'000'000) flush();
}

void RunWriter::write_due_frame(const engine::Simulation& sim) {
  const auto& o = sim.observables();
  bool due = o.step == 0;
  // One interval on per frame (an interval below dt: a frame every step).
  if (info_.frame_interval > 0 && o.rain_time + 1e-9 >= next_frame_) {
    due = true;
    next_frame_ += info_.frame_interval;
  }
  // During an event the rain clock stands still: frames on the dynamics clock, from the step
  // the event starts, so the animation shows the slide itself.
  const auto& events = sim.events();
  const bool running = !events.empty() && events.back().ongoing();
  if (info_.event_frame_interval > 0 && running) {
    if (framed_event_ < events.size()) {  // its first step
      framed_event_ = events.size();
      next_event_frame_ = o.dynamics_time;
    }
    if (o.dynamics_time + 1e-9 >= next_event_frame_) {
      due = true;
      next_event_frame_ += info_.event_frame_interval;
    }
  }
  if (due) write_frame(sim);
}

void RunWriter::write_frame(const engine::Simulation& sim) {
  write_xyz_frame(frames_, sim, info_.scenario);
  if (!info_.vtk) return;
  char name[40];
  std::snprintf(name, sizeof name, "frames/frame_%06zu.vtp", vtk_frames_.size());
  std::ostringstream vtp;
  write_vtp(vtp, sim);
  write_whole(dir_ / name, vtp.str());
  vtk_frames_.push_back({sim.observables().dynamics_time, name});
  pvd_stale_ = true;
}

void RunWriter::flush() {
  last_flush_ns_ = now_ns();
  const std::pair<std::ofstream*, const char*> files[] = {{&timeseries_, "timeseries.csv"},
                                                          {&events_, "events.csv"},
                                                          {&triggers_, "triggers.csv"},
                                                          {&frames_, "frames.xyz"}};
  // Every file is flushed even when one fails (a failed file's rows are lost, not the others').
  std::string failure;
  for (const auto& [stream, name] : files) {
    if (!stream->is_open()) continue;
    try {
      check(*stream, name);  // failed earlier: its first reason is kept
      errno = 0;
      stream->flush();
      check(*stream, name);
    } catch (const OutputError& error) {
      if (failure.empty()) failure = error.what();
    }
  }
  if (pvd_stale_) {
    try {
      std::ostringstream pvd;
      write_pvd(pvd, vtk_frames_);
      write_whole(dir_ / "frames.pvd", pvd.str());
      pvd_stale_ = false;
    } catch (const OutputError& error) {
      if (failure.empty()) failure = error.what();
    }
  }
  if (!failure.empty()) throw OutputError(failure);
}

void RunWriter::finish(const engine::Simulation& sim, const std::string& status,
                       const std::string& message, double wall_seconds) {
  const auto& events = sim.events();
  for (std::size_t k = events_written_; k < events.size(); ++k) put_event(events_, events[k]);
  events_written_ = events.size();
  // The folder is complete (or as complete as it will get): another run may start in it.
  struct Release {
    FolderLock& lock;
    ~Release() { lock.release(); }
  } release{lock_};
  snapshot(sim, status, message, wall_seconds);
}

void RunWriter::snapshot(const engine::Simulation& sim, const std::string& status,
                         const std::string& message, double wall_seconds) {
  // run.json is written even when another file failed, and says so: the folder tells its state.
  std::string failure;
  try {
    std::ostringstream particles;
    particles << schema::header(schema::particles::kColumns);
    const auto& p = sim.particles();
    for (int i = 0; i < p.size(); ++i)
      put_record(particles, schema::particles::kColumns, i, x0_[i], y0_[i], p.x[i], p.y[i], p.vx[i],
                 p.vy[i], p.dry_mass[i], p.water[i], status_name(p.status[i]), sim.saturation_at(i),
                 p.pore_pressure_ratio[i]);
    write_whole(dir_ / "particles.csv", particles.str());
  } catch (const OutputError& error) {
    failure = error.what();
  }
  try {
    flush();
  } catch (const OutputError& error) {
    if (failure.empty()) failure = error.what();
  }
  const std::string said = failure.empty()   ? message
                           : message.empty() ? failure
                                             : message + "; " + failure;
  write_run_json(sim, status, said, wall_seconds);
  if (!failure.empty()) throw OutputError(failure);
}

void RunWriter::write_run_json(const engine::Simulation& sim, const std::string& status,
                               const std::string& message, double wall_seconds) {
  nlohmann::ordered_json json;
  json["schema"] = schema::kRunFolderVersion;
  json["scenario"] = info_.scenario;
  json["seed"] = sim.params().seed;
  json["version"] = info_.version;
  json["until"] = info_.until;
  if (!info_.reading.empty()) json["reading"] = info_.reading;
  json["units_name"] = std::string(engine::units_name(initial_params_.units));
  json["status"] = status;
  if (!message.empty()) json["message"] = message;
  json["wall_seconds"] = wall_seconds;
  json["steps"] = sim.observables().step;
  json["rain_time"] = sim.observables().rain_time;
  json["dynamics_time"] = sim.observables().dynamics_time;
  json["events"] = sim.events().size();
  json["quiet_stride"] = info_.quiet_stride;
  auto& params = json["params"];
  for (const auto& info : engine::param_table()) {
    const auto value = engine::get_param(initial_params_, info.name);
    std::visit([&](const auto& v) { params[std::string(info.name)] = v; }, value);
  }
  params["seed"] = initial_params_.seed;  // exact, not through a double
  // Scenario names, paths and error messages may hold any bytes: a bad one becomes U+FFFD
  // here, before run.json is touched (the strict dump threw after truncating it).
  write_whole(dir_ / "run.json",
              json.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + '\n');
}

}  // namespace rainslide::exporter
