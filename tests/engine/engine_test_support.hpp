// Small parameter sets for engine tests: one particle, an active slope, plain molecular dynamics.
#pragma once

#include <cstring>

#include "engine/params.hpp"

namespace rainslide::test {

// Bit for bit: same size and the same bytes (NaN equals NaN of the same bits, +0 is not -0).
template <class A>
bool same_bits(const A& a, const A& b) {
  using T = typename A::Scalar;
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(T) * static_cast<std::size_t>(a.size())) == 0;
}
inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Simulation 1 under the paper's literal reading (g = 9.81, eps = 1e-3, Eq. 5 unbounded, no runout
// zone): the mechanics tests below are about the integrator, the forces and Eq. 2, not the water.
inline engine::Params paper() { return engine::preset("sim1", "paper"); }

// One particle on a uniform surface: no disorder, no rain, friction constant unless changed.
inline engine::Params single_particle(double slope_deg, double cohesion, double mu_s, double mu_d) {
  engine::Params p = paper();
  p.grid_nx = p.grid_ny = 1;
  p.slope_length = 1000;
  p.slope_width = 10;
  p.slope_angle = slope_deg;
  p.cohesion = cohesion;
  p.cohesion_noise = 0;
  p.friction_spread = 0;
  p.static_friction_dry = p.static_friction_wet = mu_s;
  p.dynamic_friction_dry = p.dynamic_friction_wet = mu_d;
  p.rain_intensity = 0;
  p.friction_driver = engine::FrictionDriver::kTime;
  return p;
}

// A small slope where avalanches happen within a few thousand steps, whatever the defaults:
// steep (tan 45 = 1 > mu_s wet), fast rain, weak cohesion.
inline engine::Params active_slope(int n, double length) {
  engine::Params p = paper();
  p.grid_nx = p.grid_ny = n;
  p.slope_length = length;
  p.slope_width = n;
  p.slope_angle = 45;
  p.lubrication_rate = 0.05;
  p.friction_spread = 0.3;
  p.rain_rate = 0.3;
  p.cohesion = 0.001;
  p.cohesion_noise = 0.001;
  p.epsilon = 1e-3;
  return p;
}

// Plain molecular dynamics: no gravity, friction, cohesion or rain, nothing ever stops; the
// particles interact only with each other (Eqs. 6-7) and move by velocity Verlet.
inline engine::Params frictionless_gravity_free() {
  engine::Params p = paper();
  p.gravity = 0;
  p.static_friction_dry = p.static_friction_wet = 0;
  p.dynamic_friction_dry = p.dynamic_friction_wet = 0;
  p.cohesion = p.cohesion_noise = 0;
  p.friction_spread = 0;
  p.rain_intensity = 0;
  p.velocity_threshold = 0;
  return p;
}

}  // namespace rainslide::test
