// A run folder written by `rainslide run --out DIR`, read back for plotting.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/observables.hpp"
#include "engine/param_table.hpp"
#include "engine/particles.hpp"

namespace rainslide::exporter {

// run.json: who made the run and how.
struct RunInfo {
  int schema = 1;              // the folder's layout (run.json "schema"; 1 when absent: a folder
                               // written before the field), at most schema::kRunFolderVersion
  std::string scenario;
  std::uint64_t seed = 0;
  std::string version;
  double until = 0;            // [time] rain-clock horizon
  std::string reading;         // how the paper's numbers were read ("effective", "paper", ...);
                               // empty when run.json names none
  std::string units_name;      // "cgs (cm, g, s)" or "model units"; empty when not recorded
                               // (the plots go by params["units"])
  std::string status;          // "completed", "interrupted", ...
  double wall_seconds = 0;
  std::int64_t steps = 0;
  std::map<std::string, engine::ParamValue> params;  // every parameter by name (numbers as Real)
};

// particles.csv: the final state of one particle.
struct ParticleRow {
  int id = 0;
  double x0 = 0, y0 = 0;       // [length] initial position (the grid)
  double x = 0, y = 0;         // [length] final position
  double vx = 0, vy = 0;       // [length/time]
  double mass = 0;             // [mass] dry mass
  double water = 0;            // [mass]
  double saturation = 0;       // water / capacity (0 without a capacity); NaN when the file
                               // has no such column (a folder from before the water model)
  double pore_pressure_ratio = 0;  // r_u at the sliding surface; NaN when absent, as above
  engine::ParticleStatus status = engine::ParticleStatus::kResting;
};

// trigger_vs_slope.csv (Fig. 3b scenario): simulated trigger time against Eq. 18's prediction.
struct TriggerVsSlopeRow {
  double slope_angle = 0;      // [deg]
  double trigger_time = 0;     // [time] simulated; NaN when nothing triggered
  double predicted = 0;        // [time] Eq. 18; NaN where Eq. 18 has no solution
};

// One timeseries.csv row: the step's observables and the slope's state.
struct TimeseriesRow : engine::Observables, engine::SlopeState {};

struct RunData {
  std::filesystem::path folder;
  std::optional<RunInfo> info;                       // run.json
  std::vector<TimeseriesRow> timeseries;  // timeseries.csv (wetting, substeps unset; columns a
                                          // folder lacks are NaN)
  std::vector<engine::EventRecord> events;           // events.csv
  std::vector<engine::TriggerRecord> triggers;       // triggers.csv
  std::vector<ParticleRow> particles;                // particles.csv
  std::vector<TriggerVsSlopeRow> trigger_vs_slope;   // trigger_vs_slope.csv
  // Which files were present (an absent file leaves its vector empty and a line in `notes`).
  bool has_timeseries = false, has_events = false, has_triggers = false, has_particles = false,
       has_trigger_vs_slope = false;
  std::vector<std::string> notes;

  // "SCENARIO" / seed from run.json, or the folder name and 0 without it.
  [[nodiscard]] std::string scenario() const;
  [[nodiscard]] std::uint64_t seed() const;
  [[nodiscard]] std::string version() const;
};

// Reads every known file of `folder`. Columns are found by header name (extra columns are
// ignored, so the writer may add some). Throws std::runtime_error naming the file and line on a
// malformed row or a missing column, when `folder` is not a directory, or when it holds none of
// the known files, or when run.json names a schema newer than schema::kRunFolderVersion (the
// message gives both versions). A missing file is not an error: it is noted in RunData::notes.
RunData read_run_folder(const std::filesystem::path& folder);
// run.json alone (what an animation needs of a folder, without reading its tables); throws as
// read_run_folder does for it.
RunInfo read_run_info(const std::filesystem::path& file);

// "resting" | "moving" | "left"; throws std::invalid_argument otherwise.
engine::ParticleStatus parse_particle_status(const std::string& text);
const char* particle_status_name(engine::ParticleStatus status);

}  // namespace rainslide::exporter
