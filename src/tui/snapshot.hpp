// A read-only picture of the run for the view: built from the simulation, never pointing into it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/interventions.hpp"
#include "engine/observables.hpp"
#include "engine/params.hpp"
#include "engine/particles.hpp"
#include "tui/log.hpp"

namespace rainslide::engine {
class Simulation;
}

namespace rainslide::tui {

using engine::Real;


// What the live loop knows that the simulation does not.
struct RunInfo {
  std::string scenario;      // name shown in the header
  std::uint64_t seed = 0;
  double until = -1;         // [time] rain-clock horizon; < 0: none
  bool paused = false;
  std::string state = "running";  // "running", "paused", "completed", "script error" ...
  double speed = 1;          // [sim time / real second] requested
  double behind = 0;         // [s of real time] how far the simulation lags the requested speed
  double steps_per_second = 0;  // achieved, over the last second
  double frames_per_second = 0; // redraws over the last second (0: not measured yet)
  std::vector<LogEntry> log;    // the lines the log pane may show, most recent last (never kDetail)
  std::size_t log_older = 0;    // lines kept before those in `log` (scrolled out at the top)
  std::size_t log_newer = 0;    // lines after those in `log` (the view is scrolled back)
};

struct Snapshot {
  RunInfo run;
  engine::Observables observables;
  engine::SlopeState slope;
  Real dt = 0.01;                 // [time]
  Real rain_intensity = 0;        // I set now (takes effect from the next step)
  Real slope_length = 0, slope_width = 0;  // [length] the domain [0, L) x [0, W)
  Real toe = -1;                  // [length] start of the runout zone; < 0: none
  Real radius = 0.5;              // [length]
  Real mass = 1e-4;               // [mass] a particle's dry mass m (params)
  Real grid_spacing = 1;          // [length] initial lattice spacing (density 1 / spacing^2)
  Real static_friction_base = 0;  // mu_s now (Eq. 9, or dry under effective stress), before the
                                  // local friction factor
  Real dynamic_friction_base = 0; // mu_d now, likewise
  bool effective_stress = false;  // friction acts on the effective normal load, 1 - r_u of it
  Real friction_spread = 0;       // the friction factor f is uniform in [1 - spread, 1 + spread]
  Real cohesion_low = 0;          // [force] c' is uniform in [cohesion_low, + cohesion_noise)
  Real cohesion_noise = 0;        // [force]
  Real slope_angle = 0;           // [deg]
  engine::Units units = engine::Units::kModel;  // what the numbers are read in (labels)
  bool has_water_capacity = false;  // reservoir hydrology: saturation and r_u mean something
  Real velocity_threshold = 0;    // [length/time]
  std::int64_t event_count = 0;
  std::int64_t last_event_particles = 0;  // particles in the latest event (0 if none)

  // Per particle, indexed by id 0..N-1 (particles that left keep their slot).
  std::vector<Real> x, y;          // [length]
  std::vector<Real> vx, vy;        // [length/time]
  std::vector<Real> water_ratio;   // w_i / m_i, dimensionless
  std::vector<Real> saturation;    // w_i / capacity, in [0, 1] (0 without a capacity)
  std::vector<Real> pore_pressure_ratio;  // r_u at the sliding surface, in [0, 1)
  std::vector<Real> safety;        // factor of safety (Eq. 2): > 1 holds, < 1 slides; +inf: no load
  std::vector<Real> infinite_slope_safety;  // [c' + (N - u) tan phi] / T, no interaction
                                            // forces; +inf on flat ground
  std::vector<Real> static_friction;  // local mu_s
  std::vector<Real> cohesion;      // [force] local c'
  std::vector<engine::ParticleStatus> status;
  std::vector<Real> driving, resisting;  // [force] |F^(a)| and F^(s) + c' of Eq. 2 (0: left)
  std::vector<std::uint8_t> held;        // 1: held against a wall's face
  // Interventions in force and assets at risk (engine/interventions.hpp).
  std::vector<engine::Intervene> interventions;  // oldest first
  std::vector<engine::Asset> assets;
  std::vector<int> asset_hits;  // per asset: the avalanches that reached it
  Real wall_force = 0;          // [force] what the walls hold now

  // The quenched surface fields, row-major with x cells as rows (as engine::Surface).
  Real surface_cell = 1;           // [length]
  int surface_nx = 0, surface_ny = 0;
  std::vector<Real> surface_cohesion;        // [force]
  std::vector<Real> surface_friction_factor; // multiplies mu_s and mu_d

  [[nodiscard]] int size() const { return static_cast<int>(x.size()); }
  [[nodiscard]] bool on_slope(int i) const { return status[i] != engine::ParticleStatus::kLeft; }
  [[nodiscard]] Real speed(int i) const;  // [length/time] |v_i|
};

// Fills `out` from the simulation (reusing its storage: no allocation once sized) and the run
// info. Only reads the simulation's public interface.
void fill_snapshot(Snapshot& out, const engine::Simulation& simulation, RunInfo run);
Snapshot make_snapshot(const engine::Simulation& simulation, RunInfo run);

}  // namespace rainslide::tui
