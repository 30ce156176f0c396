// Quenched surface fields drawn from their own seeded stream.
#include "engine/surface.hpp"

#include <algorithm>
#include <cmath>

#include "engine/rng.hpp"

namespace rainslide::engine {

int Surface::cell_x(Real x) const {
  return std::clamp(static_cast<int>(std::floor(x / cell)), 0, nx() - 1);
}

int Surface::cell_y(Real y) const {
  return std::clamp(static_cast<int>(std::floor(y / cell)), 0, ny() - 1);
}

Surface make_surface(const Params& params, std::uint64_t seed) {
  Surface s;
  s.cell = params.surface_cell;
  const int nx = std::max(1, static_cast<int>(std::ceil(params.slope_length / s.cell)));
  const int ny = std::max(1, static_cast<int>(std::ceil(params.slope_width / s.cell)));
  s.cohesion.resize(nx, ny);
  s.friction_factor.resize(nx, ny);
  Rng rng(seed, kSurfaceStream);
  // Row-major draw order, cohesion then factor per cell: fixed so fields are reproducible.
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      s.cohesion(i, j) = params.cohesion + params.cohesion_noise * rng.uniform();
      s.friction_factor(i, j) = 1 + params.friction_spread * (2 * rng.uniform() - 1);
    }
  }
  return s;
}

}  // namespace rainslide::engine
