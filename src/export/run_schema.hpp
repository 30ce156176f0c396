// The run folder's files and columns, once: the writer's headers, the reader's lookups and the
// tests' fixture all come from here (docs/plots.md "The run folder" describes them).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

namespace rainslide::exporter::schema {

// run.json "schema": the layout of the folder. Version 1 is every folder written before the
// field existed (read as such when it is absent); a reader refuses a version above its own.
//   1  the CSV files below, the water model's columns optional
//   2  run.json carries "schema"
inline constexpr int kRunFolderVersion = 2;

// Columns in the order the writer puts them. Names are constants so that a reader's lookup of
// a column that does not exist is a compile error, not a runtime "missing column".
namespace timeseries {
inline constexpr std::string_view kFile = "timeseries.csv";
inline constexpr std::string_view step = "step", rain_time = "rain_time",
                                  dynamics_time = "dynamics_time",
                                  kinetic_energy = "kinetic_energy", moving = "moving",
                                  triggered = "triggered", left = "left", on_slope = "on_slope",
                                  mean_speed_moving = "mean_speed_moving",
                                  total_water = "total_water",
                                  mean_static_friction = "mean_static_friction",
                                  mean_dynamic_friction = "mean_dynamic_friction",
                                  rain_intensity = "rain_intensity", events = "events",
                                  // the water model's (absent from older folders)
                                  runoff = "runoff", mean_saturation = "mean_saturation",
                                  mean_pore_pressure_ratio = "mean_pore_pressure_ratio",
                                  max_pore_pressure_ratio = "max_pore_pressure_ratio",
                                  min_factor_of_safety = "min_factor_of_safety",
                                  mean_factor_of_safety = "mean_factor_of_safety",
                                  below_one = "below_one";
inline constexpr std::array kColumns = {
    step, rain_time, dynamics_time, kinetic_energy, moving, triggered, left, on_slope,
    mean_speed_moving, total_water, mean_static_friction, mean_dynamic_friction, rain_intensity,
    events, runoff, mean_saturation, mean_pore_pressure_ratio, max_pore_pressure_ratio,
    min_factor_of_safety, mean_factor_of_safety, below_one};
inline constexpr std::size_t kRequired = 14;  // the columns before the water model's
}  // namespace timeseries

namespace events {
inline constexpr std::string_view kFile = "events.csv";
inline constexpr std::string_view id = "id", trigger_time = "trigger_time",
                                  start_dynamics_time = "start_dynamics_time",
                                  end_dynamics_time = "end_dynamics_time", duration = "duration",
                                  particles = "particles", left = "left",
                                  peak_kinetic_energy = "peak_kinetic_energy",
                                  kinetic_energy_integral = "kinetic_energy_integral",
                                  first_particle = "first_particle", first_x = "first_x",
                                  first_y = "first_y";
inline constexpr std::array kColumns = {id,
                                        trigger_time,
                                        start_dynamics_time,
                                        end_dynamics_time,
                                        duration,
                                        particles,
                                        left,
                                        peak_kinetic_energy,
                                        kinetic_energy_integral,
                                        first_particle,
                                        first_x,
                                        first_y};
inline constexpr std::size_t kRequired = kColumns.size();
}  // namespace events

namespace triggers {
inline constexpr std::string_view kFile = "triggers.csv";
inline constexpr std::string_view rain_time = "rain_time", dynamics_time = "dynamics_time",
                                  particle = "particle", event = "event", x = "x", y = "y";
inline constexpr std::array kColumns = {rain_time, dynamics_time, particle, event, x, y};
inline constexpr std::size_t kRequired = kColumns.size();
}  // namespace triggers

namespace particles {
inline constexpr std::string_view kFile = "particles.csv";
inline constexpr std::string_view id = "id", x0 = "x0", y0 = "y0", x = "x", y = "y", vx = "vx",
                                  vy = "vy", mass = "mass", water = "water", status = "status",
                                  // the water model's (absent from older folders)
                                  saturation = "saturation",
                                  pore_pressure_ratio = "pore_pressure_ratio";
inline constexpr std::array kColumns = {id,   x0,    y0,     x,          y,
                                        vx,   vy,    mass,   water,      status,
                                        saturation, pore_pressure_ratio};
inline constexpr std::size_t kRequired = 10;
}  // namespace particles

// The Fig. 3b scenario's table (written by its script, read by the plots).
namespace trigger_vs_slope {
inline constexpr std::string_view kFile = "trigger_vs_slope.csv";
inline constexpr std::string_view slope_angle = "slope_angle", trigger_time = "trigger_time",
                                  predicted = "predicted";
inline constexpr std::array kColumns = {slope_angle, trigger_time, predicted};
inline constexpr std::size_t kRequired = kColumns.size();
}  // namespace trigger_vs_slope

// The header line of a file: its first `count` columns joined by ',', then '\n'.
template <std::size_t N>
std::string header(const std::array<std::string_view, N>& columns, std::size_t count = N) {
  std::string line;
  for (std::size_t k = 0; k < count && k < N; ++k) {
    if (k > 0) line += ',';
    line += columns[k];
  }
  return line + '\n';
}

}  // namespace rainslide::exporter::schema
