// Parameters of the particle landslide model: one plain struct, validated once, up front.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace rainslide::engine {

using Real = double;

// Pair potential V(R) = 4 eps [(sigma/R)^(2n) - (sigma/R)^n]  (Eq. 6 read with sigma/R, see
// docs/model.md). n = 6 is Lennard-Jones 12-6, n = 1 the "2-1" form.
enum class Potential { kLennardJones12_6, kLennardJones2_1 };
// How rain adds water (Eq. 5), both as a fraction of mass per unit time (rain_rate):
// multiplicative w <- w + (m + w) I u dt, additive w <- w + m I u dt, u uniform in [0, rain_rate).
enum class RainMode { kMultiplicative, kAdditive };
// What the water does to the soil (hydrology.hpp): Eq. 5 literally (water accumulates without
// bound, no pore pressure), or a soil with a capacity, drainage and a lagged pore pressure.
enum class Hydrology { kUnbounded, kReservoir };
// What weakens the sliding surface (strength.hpp): Eq. 9 on the wetting clock (the rain
// received), Eq. 9 on the literal time, or effective stress (the dry coefficients, the normal
// force reduced by the pore pressure ratio r_u: mu (1 - r_u) N).
enum class FrictionDriver { kWetting, kTime, kEffectiveStress };
// The units the numbers are read in, for labels only: the paper's unnamed units, or cgs
// (cm, g, s: g = 981 cm/s^2).
enum class Units { kModel, kCgs };
// What happens at the lateral edges y = 0 and y = width.
enum class LateralBoundary { kOpen, kWall, kPeriodic };
// What happens at the upper (x = 0) and lower (x = length) edges.
// kOpenBelow: wall above, particles crossing x = length leave the slope (runout).
// kPeriodic: both ends periodic (benchmarks, gases); nothing ever leaves.
enum class DownslopeBoundary { kOpenBelow, kPeriodic };

// Lengths in the grid spacing's unit, masses in the dry mass's, times in dt's (dt = 0.01 is one
// rain step), forces in mass * length / time^2; `units` names them (cgs: cm, g, s, dyn).
// Angles in degrees. The defaults are Simulation 1 of Table 1 under the default reading
// (docs/model.md "Readings").
struct Params {
  // --- geometry and initial grid (Fig. 1) ---
  int grid_nx = 50;                 // particles along the slope (x, downslope)
  int grid_ny = 50;                 // particles across the slope (y)
  Real grid_spacing = 1.0;          // [length] lattice spacing of the initial grid
  Real slope_length = 100.0;        // [length] domain extent in x; the grid starts at x = 0
  Real slope_width = 50.0;          // [length] domain extent in y
  Real toe = 60.0;                  // [length] x of the toe line; beyond it the ground is flat
                                    // (alpha = 0, runout zone). < 0 or >= slope_length: none
  LateralBoundary lateral = LateralBoundary::kOpen;
  DownslopeBoundary downslope = DownslopeBoundary::kOpenBelow;

  // --- particles ---
  Real radius = 0.5;                // [length] r, Table 1
  Real mass = 1e-4;                 // [mass] dry mass m, Table 1

  // --- gravity (Eq. 4) ---
  Real gravity = 981;               // [length/time^2] g (cgs: cm/s^2)
  Units units = Units::kCgs;        // what the numbers are read in (labels only)
  Real slope_angle = 22.0;          // [deg] alpha; not stated in the paper (docs/model.md)

  // --- interaction (Eqs. 6-7) ---
  Potential potential = Potential::kLennardJones12_6;
  Real epsilon = 0;                 // [force*length] eps; 0: from contact_strength
  Real contact_strength = 50;       // [dry weights m g] with epsilon = 0: the load that squeezes
                                    // a contact to 0.9 x 2r (docs/model.md "Blocks that hold")
  Real sigma = 0.0;                 // [length] 0: chosen so the minimum sits at 2r
  Real cutoff = 1.0;                // [length] truncation radius = cell side L (Fig. 2)
  bool shift_potential = false;     // V(R) - V(L): the paper does not shift

  // --- friction (Eqs. 8, 9, 11) ---
  Real static_friction_dry = 1.15;  // mu_s^(0)
  Real static_friction_wet = 0.7;   // mu_s^(inf) (Eq. 9 drivers only)
  Real dynamic_friction_dry = 0.65; // mu_d^(0)
  Real dynamic_friction_wet = 0.34; // mu_d^(inf) (Eq. 9 drivers only)
  FrictionDriver friction_driver = FrictionDriver::kEffectiveStress;
  Real lubrication_rate = 1e-3;     // [1/time] w0 of Eq. 9 (Eq. 9 drivers only); not stated
  Real friction_spread = 0.6;       // relative half-width of the quenched friction factor field:
                                    // factor uniform in [1 - s, 1 + s], per surface cell

  // --- cohesion (Eq. 1, 2): c' = cohesion + cohesion_noise * u, u uniform in [0, 1) ---
  Real cohesion = 0.01;             // [force] c', Table 1
  Real cohesion_noise = 0.01;       // [force] amplitude of the quenched epsilon of Table 1
  Real suction_cohesion = 0;        // [force] apparent cohesion of dry soil, falling linearly
                                    // with the saturation to 0 (reservoir hydrology)
  Real surface_cell = 1.0;          // [length] resolution of the quenched surface fields

  // --- rain (Eq. 5) and the water in the soil (hydrology.hpp) ---
  RainMode rain_mode = RainMode::kAdditive;
  Real rain_intensity = 1.0;        // I, dimensionless; 0 = no rain
  Real rain_rate = 1e-2;            // [1/time] u uniform in [0, rain_rate): the paper's "factor
                                    // between 0 and 1e-4" per step of 0.01
  Hydrology hydrology = Hydrology::kReservoir;
  Real water_capacity = 0.3;        // [per dry mass] water a particle holds at saturation
  Real drainage_rate = 1e-3;        // [1/time] k_d of the linear reservoir; 0: no drainage
  Real infiltration_lag = 1000;     // [time] tau of the pore pressure at the sliding surface;
                                    // 0: it follows the water at once
  Real saturated_pore_pressure_ratio = 0.52;  // r_u at saturation (water table at the surface)
  Real initial_saturation = 0;      // water / capacity at t = 0 (pore pressure in equilibrium)

  // --- trigger (Eq. 2) ---
  Real velocity_threshold = 1e-3;   // [length/time] below it a particle may stop

  // --- time ---
  Real dt = 0.01;                   // [time] rain/output step (Sec. 3)
  Real max_displacement = 0.05;     // sub-step so no particle moves more than this * sigma
  Real substeps_per_contact_period = 20;  // and at most this many per period 2 pi sqrt(m / k)
                                          // of a contact at 2r (Verlet stays stable in contacts)
  int max_substeps = 100000;        // beyond this the step fails with a clear message
  bool time_scale_separation = true; // rain clock stands still while anything slides (Sec. 3.1)

  // --- computation ---
  int threads = 0;                  // threads of the step; 0: every core from kThreadedParticles
                                    // particles (workers.hpp), one below. Never changes a bit.

  std::uint64_t seed = 1;
};

// Throws std::invalid_argument naming the first offending parameter.
void validate(const Params& params);

// Sizes the engine allocates from the parameters, checked by validate() before any allocation
// (docs/reliability.md "Sizes"). The maxima keep a run within a classroom machine's memory and
// every index within int.
struct SizeLimits {
  std::int64_t particles;      // grid_nx * grid_ny
  std::int64_t bytes_per_particle;  // estimate: state, cell list, Verlet pairs, output rows
  std::int64_t cells;          // linked cells of side cutoff over the slope
  std::int64_t bytes_per_cell;
  std::int64_t surface_cells;  // quenched surface fields, cells of side surface_cell
  std::int64_t bytes_per_surface_cell;
};
inline constexpr SizeLimits kSizeLimits{4'000'000, 320, 16'777'216, 8, 4'194'304, 16};
// Where the model stops meaning anything (docs/reliability.md "Numbers"), checked by validate().
struct ModelBounds {
  Real max_rain_intensity;     // I: a thousand times the paper's rain
  Real max_intake_per_step;    // I * rain_rate * dt: water a step adds per unit of (dry) mass
  Real min_dt, max_dt;         // [time] the rain / output step
};
inline constexpr ModelBounds kModelBounds{1e3, 1, 1e-6, 10};
// Most threads a step may run on (Params::threads).
inline constexpr int kMaxThreads = 256;
// Throws std::invalid_argument when n particles (from a grid or a --from frame) exceed the
// maximum; `what` names where the count comes from.
void check_particle_count(std::int64_t n, const std::string& what);
// Cells of side `side` over an extent (floor or ceil of extent / side, at least 1), in 64 bits;
// +inf-safe: a count beyond 2^62 is returned as 2^62.
std::int64_t cell_count(Real extent, Real side, bool round_up);

// eps actually used: params.epsilon, or (0) the value that makes a contact carry
// contact_strength dry weights m g at 0.9 x 2r.
Real effective_epsilon(const Params& params);

// sigma actually used: params.sigma, or the value that puts the potential minimum at 2r.
Real effective_sigma(const Params& params);

// How the paper's printed numbers are read (docs/model.md "Readings"). Each reading sets the
// units, gravity, rain, water model, friction driver, contacts and geometry it stands for:
//   "effective" (the default): cgs units (g = 981 cm/s^2), Eq. 5's rain per step into a soil
//       that holds water up to a capacity and drains, strength by effective stress with the
//       pore pressure following the water after an infiltration lag, contacts that carry the
//       blocks' weight, a flat runout zone below the slope;
//   "cgs": the same, with friction falling by Eq. 9 on the wetting clock (the paper's
//       lubrication) instead of effective stress;
//   "paper": the paper's numbers in its own units with g = 9.81, Eq. 5 multiplicative and
//       unbounded, Eq. 9 on the wetting clock, eps = 1e-3, no runout zone.
inline constexpr std::string_view kDefaultReading = "effective";
std::vector<std::string> reading_names();
// Throws std::invalid_argument for an unknown name, listing the known ones.
void apply_reading(Params& params, std::string_view reading);

// Table 1 presets: "sim1", "sim1b", "sim2", "sim3", plus "default" (= sim1), under a reading.
// Throws std::invalid_argument for an unknown name, listing the known ones.
Params preset(std::string_view name, std::string_view reading = kDefaultReading);
std::vector<std::string> preset_names();
// The rain stop time of a preset (sim1b: 20), or < 0 when the rain never stops.
Real preset_rain_stop_time(std::string_view name);

}  // namespace rainslide::engine
