// Quenched disorder of the sliding surface: per-cell cohesion c' and friction factor (Eq. 1, 2).
#pragma once

#include <Eigen/Core>

#include "engine/params.hpp"

namespace rainslide::engine {

enum class SurfaceField { kCohesion, kFrictionFactor };

// Fields sampled on a regular grid of cells of side params.surface_cell over
// [0, slope_length) x [0, slope_width). Row = x cell, column = y cell.
struct Surface {
  Real cell = 1.0;                                      // [length]
  Eigen::Array<Real, Eigen::Dynamic, Eigen::Dynamic> cohesion;        // [force] c'
  Eigen::Array<Real, Eigen::Dynamic, Eigen::Dynamic> friction_factor; // multiplies mu_s and mu_d

  [[nodiscard]] int nx() const { return static_cast<int>(cohesion.rows()); }
  [[nodiscard]] int ny() const { return static_cast<int>(cohesion.cols()); }
  // Index of the cell under (x, y); positions outside are clamped to the edge cells.
  [[nodiscard]] int cell_x(Real x) const;
  [[nodiscard]] int cell_y(Real y) const;
};

// Draws both fields from the seed: cohesion = c + noise * u, factor = 1 + spread * (2u - 1).
Surface make_surface(const Params& params, std::uint64_t seed);

}  // namespace rainslide::engine
