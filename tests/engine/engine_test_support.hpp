// Small parameter sets for engine tests: one particle, a quiet slope, a gas in a box.
#pragma once

#include "engine/params.hpp"

namespace rainslide::test {

// One particle on a uniform surface: no disorder, no rain, friction constant unless changed.
inline engine::Params single_particle(double slope_deg, double cohesion, double mu_s, double mu_d) {
  engine::Params p;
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
  p.lubrication = engine::Lubrication::kTimeDriven;
  return p;
}

}  // namespace rainslide::test
