// Interaction forces (Eqs. 6-7) on a cell list with the half-shell of Fig. 2b.
#include "engine/cell_list.hpp"

#include <algorithm>
#include <cmath>

namespace rainslide::engine {
namespace {

// Lennard-Jones 12-6: V = 4 eps (s^12 - s^6), s = sigma / R.
struct Kernel12_6 {
  Real sigma2, four_eps, twenty_four_eps, rc2, shift;
  Real energy(Real r2) const {
    const Real s2 = sigma2 / r2;
    const Real s6 = s2 * s2 * s2;
    return four_eps * (s6 * s6 - s6) - shift;
  }
  Real force_over_r(Real r2) const {
    const Real s2 = sigma2 / r2;
    const Real s6 = s2 * s2 * s2;
    return twenty_four_eps * (2 * s6 * s6 - s6) / r2;
  }
};

// The "2-1" form: V = 4 eps (s^2 - s).
struct Kernel2_1 {
  Real sigma, four_eps, rc2, shift;
  Real energy(Real r2) const {
    const Real s = sigma / std::sqrt(r2);
    return four_eps * (s * s - s) - shift;
  }
  Real force_over_r(Real r2) const {
    const Real s = sigma / std::sqrt(r2);
    return four_eps * (2 * s * s - s) / r2;
  }
};

template <class Fn>
auto with_kernel(const PairPotential& p, Fn&& fn) {
  const Real rc2 = p.cutoff * p.cutoff;
  if (p.kind == Potential::kLennardJones12_6) {
    Kernel12_6 k{p.sigma * p.sigma, 4 * p.epsilon, 24 * p.epsilon, rc2, 0};
    if (p.shift) k.shift = k.energy(rc2);
    return fn(k);
  }
  Kernel2_1 k{p.sigma, 4 * p.epsilon, rc2, 0};
  if (p.shift) k.shift = k.energy(rc2);
  return fn(k);
}

}  // namespace

Real PairPotential::energy(Real r2) const {
  return with_kernel(*this, [r2](const auto& k) { return k.energy(r2); });
}

Real PairPotential::force_over_r(Real r2) const {
  // No shift needed for forces: evaluate directly rather than through with_kernel.
  if (kind == Potential::kLennardJones12_6) {
    const Real s2 = sigma * sigma / r2;
    const Real s6 = s2 * s2 * s2;
    return 24 * epsilon * (2 * s6 * s6 - s6) / r2;
  }
  const Real s = sigma / std::sqrt(r2);
  return 4 * epsilon * (2 * s * s - s) / r2;
}

void CellList::build(const Particles& particles, const Domain& domain, Real cutoff) {
  ncx_ = std::max(1, static_cast<int>(std::floor(domain.length / cutoff)));
  ncy_ = std::max(1, static_cast<int>(std::floor(domain.width / cutoff)));
  cell_x_ = domain.length / ncx_;
  cell_y_ = domain.width / ncy_;
  const int n = particles.size();
  const int ncell = ncx_ * ncy_;
  cell_start_.assign(static_cast<std::size_t>(ncell) + 1, 0);
  cell_of_.resize(static_cast<std::size_t>(n));
  const Real inv_x = 1 / cell_x_, inv_y = 1 / cell_y_;
  int active = 0;
  for (int i = 0; i < n; ++i) {
    if (particles.status[i] == ParticleStatus::kLeft) {
      cell_of_[i] = -1;
      continue;
    }
    const int cx = std::clamp(static_cast<int>(std::floor(particles.x[i] * inv_x)), 0, ncx_ - 1);
    const int cy = std::clamp(static_cast<int>(std::floor(particles.y[i] * inv_y)), 0, ncy_ - 1);
    const int c = cx * ncy_ + cy;
    cell_of_[i] = c;
    ++cell_start_[c + 1];
    ++active;
  }
  for (int c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
  order_.resize(static_cast<std::size_t>(active));
  px_.resize(order_.size());
  py_.resize(order_.size());
  fx_.assign(order_.size(), 0);
  fy_.assign(order_.size(), 0);
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (int i = 0; i < n; ++i) {
    const int c = cell_of_[i];
    if (c < 0) continue;
    const int k = fill[c]++;
    order_[k] = i;
    px_[k] = particles.x[i];
    py_[k] = particles.y[i];
  }
}

template <class Kernel>
Real CellList::pair_loop(const Kernel& kernel, const Domain& domain, bool want_energy) {
  // Half shell (Fig. 2b): the cell itself plus four of its eight neighbours.
  constexpr int kShell[4][2] = {{1, -1}, {1, 0}, {1, 1}, {0, 1}};
  const Real rc2 = kernel.rc2;
  Real energy = 0;
  auto interact = [&](int a, int b, Real shift_x, Real shift_y) {
    const Real dx = px_[b] + shift_x - px_[a];
    const Real dy = py_[b] + shift_y - py_[a];
    const Real r2 = dx * dx + dy * dy;
    if (r2 >= rc2) return;
    const Real f = kernel.force_over_r(r2);
    fx_[a] -= f * dx;
    fy_[a] -= f * dy;
    fx_[b] += f * dx;
    fy_[b] += f * dy;
    if (want_energy) energy += kernel.energy(r2);
  };
  for (int cx = 0; cx < ncx_; ++cx) {
    for (int cy = 0; cy < ncy_; ++cy) {
      const int c = cx * ncy_ + cy;
      const int begin = cell_start_[c], end = cell_start_[c + 1];
      if (begin == end) continue;
      for (int a = begin; a < end; ++a)
        for (int b = a + 1; b < end; ++b) interact(a, b, 0, 0);
      for (const auto& offset : kShell) {
        int nx = cx + offset[0], ny = cy + offset[1];
        Real shift_x = 0, shift_y = 0;
        if (nx >= ncx_) {
          if (!domain.periodic_x) continue;
          nx -= ncx_;
          shift_x = domain.length;
        }
        if (ny < 0 || ny >= ncy_) {
          if (!domain.periodic_y) continue;
          shift_y = ny < 0 ? -domain.width : domain.width;
          ny = ny < 0 ? ny + ncy_ : ny - ncy_;
        }
        const int d = nx * ncy_ + ny;
        const int nbegin = cell_start_[d], nend = cell_start_[d + 1];
        for (int a = begin; a < end; ++a)
          for (int b = nbegin; b < nend; ++b) interact(a, b, shift_x, shift_y);
      }
    }
  }
  return energy;
}

Real CellList::compute_forces(Particles& particles, const PairPotential& potential,
                              const Domain& domain, bool want_energy) {
  build(particles, domain, potential.cutoff);
  const Real energy = with_kernel(potential, [&](const auto& k) {
    return pair_loop(k, domain, want_energy);
  });
  particles.fx.setZero();
  particles.fy.setZero();
  for (std::size_t k = 0; k < order_.size(); ++k) {
    particles.fx[order_[k]] = fx_[k];
    particles.fy[order_[k]] = fy_[k];
  }
  return energy;
}

Real brute_force_forces(Particles& particles, const PairPotential& potential, const Domain& domain,
                        bool want_energy) {
  const int n = particles.size();
  const Real rc2 = potential.cutoff * potential.cutoff;
  particles.fx.setZero();
  particles.fy.setZero();
  Real energy = 0;
  for (int i = 0; i < n; ++i) {
    if (particles.status[i] == ParticleStatus::kLeft) continue;
    for (int j = i + 1; j < n; ++j) {
      if (particles.status[j] == ParticleStatus::kLeft) continue;
      Real dx = particles.x[j] - particles.x[i];
      Real dy = particles.y[j] - particles.y[i];
      if (domain.periodic_x) dx -= domain.length * std::round(dx / domain.length);
      if (domain.periodic_y) dy -= domain.width * std::round(dy / domain.width);
      const Real r2 = dx * dx + dy * dy;
      if (r2 >= rc2) continue;
      const Real f = potential.force_over_r(r2);
      particles.fx[i] -= f * dx;
      particles.fy[i] -= f * dy;
      particles.fx[j] += f * dx;
      particles.fy[j] += f * dy;
      if (want_energy) energy += potential.energy(r2);
    }
  }
  return energy;
}

}  // namespace rainslide::engine
