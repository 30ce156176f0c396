// Parameter validation (the one place) and the Table 1 presets.
#include "engine/params.hpp"

#include "engine/pair_potential.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace rainslide::engine {
namespace {

template <class T>
void require(bool ok, const char* name, const char* rule, T value) {
  if (ok) return;
  std::ostringstream message;
  message << "parameter " << name << " = " << value << ": " << rule;
  throw std::invalid_argument(message.str());
}

// Written as !(x >= lo) etc. so that NaN fails every check.
void positive(Real x, const char* name) { require(x > 0 && std::isfinite(x), name, "must be a finite number > 0", x); }
void non_negative(Real x, const char* name) {
  require(x >= 0 && std::isfinite(x), name, "must be a finite number >= 0", x);
}

std::string memory(std::int64_t count, std::int64_t bytes_each) {
  const double bytes = static_cast<double>(count) * static_cast<double>(bytes_each);
  std::ostringstream out;
  out.precision(3);
  if (bytes >= 1e12) out << bytes / 1e12 << " TB";
  else if (bytes >= 1e9) out << bytes / 1e9 << " GB";
  else out << bytes / 1e6 << " MB";
  return out.str();
}

// "<what> = <count> <noun> (about M): at most <max> (about M); <advice>"
void within(std::int64_t count, std::int64_t max, std::int64_t bytes_each, const std::string& what,
            const char* noun, const char* advice) {
  if (count <= max) return;
  std::ostringstream message;
  message << what << " = " << count << ' ' << noun << " (about " << memory(count, bytes_each)
          << "): at most " << max << " (about " << memory(max, bytes_each) << "); " << advice;
  throw std::invalid_argument(message.str());
}

// a * b for counts in [1, 2^62], saturating at 2^62 (a count that large is refused anyway).
std::int64_t product(std::int64_t a, std::int64_t b) {
  constexpr std::int64_t kSaturated = std::int64_t{1} << 62;
  std::int64_t result = 0;
  if (__builtin_mul_overflow(a, b, &result) || result > kSaturated) return kSaturated;
  return result;
}

// The sizes of the arrays the engine allocates, in 64 bits, against kSizeLimits. Runs after
// the lengths and cell sides are known finite and positive.
void validate_sizes(const Params& p) {
  const auto& limits = kSizeLimits;
  // The cell list and the linked cells use cells of side >= cutoff (the list's are larger).
  const std::int64_t cells_x = cell_count(p.slope_length, p.cutoff, false);
  const std::int64_t cells_y = cell_count(p.slope_width, p.cutoff, false);
  within(product(cells_x, cells_y), limits.cells,
         limits.bytes_per_cell, "slope_length / cutoff * slope_width / cutoff", "cells",
         "lower slope_length or slope_width, or raise cutoff");
  const std::int64_t surface_x = cell_count(p.slope_length, p.surface_cell, true);
  const std::int64_t surface_y = cell_count(p.slope_width, p.surface_cell, true);
  within(product(surface_x, surface_y), limits.surface_cells, limits.bytes_per_surface_cell,
         "slope_length / surface_cell * slope_width / surface_cell", "surface cells",
         "raise surface_cell, or lower slope_length or slope_width");
}

}  // namespace

std::int64_t cell_count(Real extent, Real side, bool round_up) {
  const Real ratio = extent / side;
  constexpr Real kHuge = 4.611686018427387904e18;  // 2^62
  if (!(ratio < kHuge)) return std::int64_t{1} << 62;
  const Real cells = round_up ? std::ceil(ratio) : std::floor(ratio);
  return cells < 1 ? 1 : static_cast<std::int64_t>(cells);
}

void check_particle_count(std::int64_t n, const std::string& what) {
  within(n, kSizeLimits.particles, kSizeLimits.bytes_per_particle, what, "particles",
         what == "grid_nx * grid_ny" ? "lower grid_nx or grid_ny" : "use a smaller frame");
}

void validate(const Params& p) {
  require(p.grid_nx >= 1, "grid_nx", "must be >= 1", p.grid_nx);
  require(p.grid_ny >= 1, "grid_ny", "must be >= 1", p.grid_ny);
  check_particle_count(std::int64_t{p.grid_nx} * std::int64_t{p.grid_ny}, "grid_nx * grid_ny");
  positive(p.grid_spacing, "grid_spacing");
  positive(p.slope_length, "slope_length");
  positive(p.slope_width, "slope_width");
  require(p.grid_nx * p.grid_spacing <= p.slope_length * (1 + 1e-12), "slope_length",
          "must hold the initial grid (grid_nx * grid_spacing)", p.slope_length);
  require(p.grid_ny * p.grid_spacing <= p.slope_width * (1 + 1e-12), "slope_width",
          "must hold the initial grid (grid_ny * grid_spacing)", p.slope_width);
  require(std::isfinite(p.toe), "toe",
          "must be finite (negative or beyond slope_length: no runout zone)", p.toe);
  positive(p.radius, "radius");
  positive(p.mass, "mass");
  non_negative(p.gravity, "gravity");
  require(p.slope_angle >= 0 && p.slope_angle < 90, "slope_angle", "must be in [0, 90) degrees",
          p.slope_angle);
  non_negative(p.epsilon, "epsilon");
  non_negative(p.contact_strength, "contact_strength");
  non_negative(p.sigma, "sigma");
  positive(p.cutoff, "cutoff");
  require(p.slope_length >= p.cutoff, "slope_length", "must be at least the cutoff", p.slope_length);
  require(p.slope_width >= p.cutoff, "slope_width", "must be at least the cutoff", p.slope_width);
  if (p.lateral == LateralBoundary::kPeriodic)
    require(p.slope_width >= 3 * p.cutoff, "slope_width", "must be >= 3 cutoffs when periodic",
            p.slope_width);
  if (p.downslope == DownslopeBoundary::kPeriodic)
    require(p.slope_length >= 3 * p.cutoff, "slope_length", "must be >= 3 cutoffs when periodic",
            p.slope_length);
  non_negative(p.static_friction_dry, "static_friction_dry");
  non_negative(p.static_friction_wet, "static_friction_wet");
  non_negative(p.dynamic_friction_dry, "dynamic_friction_dry");
  non_negative(p.dynamic_friction_wet, "dynamic_friction_wet");
  require(p.static_friction_wet <= p.static_friction_dry, "static_friction_wet",
          "rain lubricates (Eq. 9): must not exceed static_friction_dry", p.static_friction_wet);
  require(p.dynamic_friction_wet <= p.dynamic_friction_dry, "dynamic_friction_wet",
          "rain lubricates (Eq. 9): must not exceed dynamic_friction_dry", p.dynamic_friction_wet);
  require(p.dynamic_friction_dry <= p.static_friction_dry, "dynamic_friction_dry",
          "must not exceed static_friction_dry", p.dynamic_friction_dry);
  require(p.dynamic_friction_wet <= p.static_friction_wet, "dynamic_friction_wet",
          "must not exceed static_friction_wet", p.dynamic_friction_wet);
  non_negative(p.lubrication_rate, "lubrication_rate");
  require(p.friction_spread >= 0 && p.friction_spread < 1, "friction_spread", "must be in [0, 1)",
          p.friction_spread);
  non_negative(p.cohesion, "cohesion");
  non_negative(p.cohesion_noise, "cohesion_noise");
  positive(p.surface_cell, "surface_cell");
  validate_sizes(p);
  non_negative(p.rain_intensity, "rain_intensity");
  non_negative(p.rain_rate, "rain_rate");
  require(p.water_capacity > 0 && std::isfinite(p.water_capacity), "water_capacity",
          "must be a finite fraction of the dry mass > 0", p.water_capacity);
  non_negative(p.drainage_rate, "drainage_rate");
  non_negative(p.infiltration_lag, "infiltration_lag");
  require(p.saturated_pore_pressure_ratio >= 0 && p.saturated_pore_pressure_ratio < 1,
          "saturated_pore_pressure_ratio", "must be in [0, 1)", p.saturated_pore_pressure_ratio);
  require(p.initial_saturation >= 0 && p.initial_saturation <= 1, "initial_saturation",
          "must be in [0, 1]", p.initial_saturation);
  non_negative(p.suction_cohesion, "suction_cohesion");
  if (p.hydrology == Hydrology::kUnbounded) {
    // These need a capacity to know how wet the soil is.
    require(p.friction_driver != FrictionDriver::kEffectiveStress, "friction_driver",
            "effective_stress needs hydrology = reservoir (unbounded water builds no pore "
            "pressure)", "effective_stress");
    require(p.suction_cohesion == 0, "suction_cohesion",
            "needs hydrology = reservoir (unbounded water has no saturation)", p.suction_cohesion);
    require(p.initial_saturation == 0, "initial_saturation",
            "needs hydrology = reservoir (unbounded water has no saturation)",
            p.initial_saturation);
  }
  if (p.units == Units::kCgs)
    require(p.gravity >= 975 && p.gravity <= 985, "gravity",
            "units = cgs reads lengths in cm: gravity must be Earth's, about 981 cm/s^2 (set "
            "units = \"model\" for another gravity)",
            p.gravity);
  non_negative(p.velocity_threshold, "velocity_threshold");
  positive(p.dt, "dt");
  const ModelBounds& bounds = kModelBounds;
  require(p.dt >= bounds.min_dt && p.dt <= bounds.max_dt, "dt",
          "must be in [1e-06, 10]: below, the outputs grow while the clock hardly moves; above, "
          "one step outlasts every time scale of the model",
          p.dt);
  require(p.rain_intensity <= bounds.max_rain_intensity, "rain_intensity",
          "must be <= 1000 (a thousand times the paper's rain)", p.rain_intensity);
  const Real intake = p.rain_intensity * p.rain_rate * p.dt;
  if (!(intake <= bounds.max_intake_per_step)) {
    std::ostringstream message;
    message << "parameter rain_rate = " << p.rain_rate << ": rain_intensity * rain_rate * dt = "
            << intake << " is the water one step adds per unit of mass; at most "
            << bounds.max_intake_per_step << " (lower rain_rate, rain_intensity or dt)";
    throw std::invalid_argument(message.str());
  }
  positive(p.max_displacement, "max_displacement");
  positive(p.substeps_per_contact_period, "substeps_per_contact_period");
  require(p.threads >= 0 && p.threads <= kMaxThreads, "threads",
          "must be in [0, 256] (0: every core for large slopes)", p.threads);
  if (p.epsilon == 0) {
    const Real eps = effective_epsilon(p);
    require(eps > 0 && std::isfinite(eps), "epsilon",
            "is 0, which takes it from contact_strength * mass * gravity and the force at "
            "0.9 x 2r; that gives no repulsion (give epsilon > 0, or gravity, contact_strength > 0 "
            "and a sigma that repels at 0.9 x 2r)",
            eps);
  }
}

Real effective_epsilon(const Params& p) {
  if (p.epsilon > 0) return p.epsilon;
  // The load that a contact carries at 0.9 x 2r is contact_strength dry weights: eps scales with
  // the weight (docs/model.md "Blocks that hold their load").
  const PairPotential unit{p.potential, 1.0, effective_sigma(p), p.cutoff, false};
  const Real squeezed = 0.9 * 2 * p.radius;
  const Real force_per_epsilon = unit.force_over_r(squeezed * squeezed) * squeezed;
  return p.contact_strength * p.mass * p.gravity / force_per_epsilon;
}

Real effective_sigma(const Params& p) {
  if (p.sigma > 0) return p.sigma;
  // The minimum of 4 eps [(s/R)^2n - (s/R)^n] lies at R = 2^(1/n) sigma; put it at contact 2r.
  const Real n = p.potential == Potential::kLennardJones12_6 ? 6 : 1;
  return 2 * p.radius / std::pow(2.0, 1 / n);
}

std::vector<std::string> preset_names() { return {"default", "sim1", "sim1b", "sim2", "sim3"}; }
std::vector<std::string> reading_names() { return {"effective", "cgs", "paper"}; }

namespace {
std::string known_list(const std::vector<std::string>& names) {
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  return known;
}
}  // namespace

void apply_reading(Params& p, std::string_view reading) {
  // What every reading shares: the unstated values of docs/model.md ("Parameters").
  p.slope_angle = 22;
  p.friction_spread = 0.6;
  p.lubrication_rate = 1e-3;
  p.rain_rate = 1e-2;
  if (reading == "effective" || reading == "cgs") {
    p.units = Units::kCgs;
    p.gravity = 981;
    p.epsilon = 0;  // from contact_strength: contacts carry the weight
    p.hydrology = Hydrology::kReservoir;
    p.rain_mode = RainMode::kAdditive;
    p.friction_driver =
        reading == "effective" ? FrictionDriver::kEffectiveStress : FrictionDriver::kWetting;
    p.toe = 60;
    return;
  }
  if (reading == "paper") {
    p.units = Units::kModel;
    p.gravity = 9.81;
    p.epsilon = 1e-3;
    p.hydrology = Hydrology::kUnbounded;
    p.rain_mode = RainMode::kMultiplicative;
    p.friction_driver = FrictionDriver::kWetting;
    p.toe = -1;
    p.initial_saturation = 0;
    p.suction_cohesion = 0;
    return;
  }
  throw std::invalid_argument("unknown reading '" + std::string(reading) +
                              "' (known: " + known_list(reading_names()) + ")");
}

Params preset(std::string_view name, std::string_view reading) {
  Params p;  // the defaults are Simulation 1 of Table 1 under the default reading
  apply_reading(p, reading);
  if (name == "default" || name == "sim1" || name == "sim1b") return p;
  if (name == "sim2") {
    p.cohesion = 1.0;  // c' = 1 + eps
    return p;
  }
  if (name == "sim3") {
    p.static_friction_dry = 0.85;
    p.static_friction_wet = 0.4;
    p.dynamic_friction_dry = 0.35;
    p.dynamic_friction_wet = 0.14;
    return p;
  }
  throw std::invalid_argument("unknown preset '" + std::string(name) +
                              "' (known: " + known_list(preset_names()) + ")");
}

Real preset_rain_stop_time(std::string_view name) { return name == "sim1b" ? 20.0 : -1.0; }

}  // namespace rainslide::engine
