// Sim 1 on an 8 x 8 slope that fails within a few time units (the app tests' small slope), for
// the export tests that need a real run's frames.
#pragma once

#include "engine/param_table.hpp"
#include "engine/params.hpp"

namespace rainslide::test {

inline engine::Params failing_slope() {
  engine::Params p = engine::preset("sim1", "effective");
  p.grid_nx = 8;
  p.grid_ny = 8;
  p.slope_length = 20;
  p.slope_width = 8;
  engine::set_param(p, "rain_rate", 0.2);
  engine::set_param(p, "slope_angle", 34.0);
  engine::set_param(p, "friction_spread", 0.3);
  engine::set_param(p, "infiltration_lag", 0.0);
  return p;
}

}  // namespace rainslide::test
