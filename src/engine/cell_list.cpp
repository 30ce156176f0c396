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
    const Real inverse_r2 = 1 / r2;
    const Real s2 = sigma2 * inverse_r2;
    const Real s6 = s2 * s2 * s2;
    return twenty_four_eps * (2 * s6 * s6 - s6) * inverse_r2;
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

// Verlet list (Verlet 1967) over the cell list: every pair closer than cutoff + skin, found
// with the half shell of Fig. 2b, kept until some particle has moved half a skin.
void CellList::make_pairs(const Domain& domain, Real reach) {
  constexpr int kShell[4][2] = {{1, -1}, {1, 0}, {1, 1}, {0, 1}};
  const Real reach2 = reach * reach;
  const int n = static_cast<int>(order_.size());
  // Per particle a (gathered index) its partners b, as offsets pair_start_[a] .. [a + 1].
  pair_start_.assign(static_cast<std::size_t>(n) + 1, 0);
  if (pair_b_.size() < static_cast<std::size_t>(4 * n)) pair_b_.resize(static_cast<std::size_t>(4 * n));
  const Real* px = px_.data();
  const Real* py = py_.data();
  const int* cell_start = cell_start_.data();
  std::size_t count = 0;
  struct Neighbour {
    int begin, end;
    Real shift_x, shift_y;
  };
  for (int cx = 0; cx < ncx_; ++cx) {
    for (int cy = 0; cy < ncy_; ++cy) {
      const int c = cx * ncy_ + cy;
      const int begin = cell_start[c], end = cell_start[c + 1];
      if (begin == end) continue;
      Neighbour shell[4];
      int shells = 0;
      std::size_t candidates = static_cast<std::size_t>(end - begin);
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
        shell[shells++] = {cell_start[d], cell_start[d + 1], shift_x, shift_y};
        candidates += static_cast<std::size_t>(cell_start[d + 1] - cell_start[d]);
      }
      // Room for every candidate of this cell, so the loops below write without checks.
      const std::size_t need = count + static_cast<std::size_t>(end - begin) * candidates;
      if (pair_b_.size() < need) pair_b_.resize(std::max(need, 2 * pair_b_.size()));
      int* out = pair_b_.data();
      for (int a = begin; a < end; ++a) {
        const Real xa = px[a], ya = py[a];
        // Branch-free compaction: write every candidate, keep those within reach.
        for (int b = a + 1; b < end; ++b) {
          const Real dx = px[b] - xa, dy = py[b] - ya;
          out[count] = b;
          count += dx * dx + dy * dy < reach2;
        }
        for (int k = 0; k < shells; ++k) {
          const Neighbour& nb = shell[k];
          const Real sx = nb.shift_x - xa, sy = nb.shift_y - ya;
          for (int b = nb.begin; b < nb.end; ++b) {
            const Real dx = px[b] + sx, dy = py[b] + sy;
            out[count] = b;
            count += dx * dx + dy * dy < reach2;
          }
        }
        pair_start_[a + 1] = static_cast<int>(count);
      }
    }
  }
}

// Gathers the positions in list order and says whether the list still holds: same set of
// particles, same geometry, nobody moved more than half a skin since it was built.
bool CellList::gather_if_valid(const Particles& particles, const Domain& domain, Real cutoff) {
  if (order_.empty() || cutoff != cutoff_ || domain.length != domain_.length ||
      domain.width != domain_.width || domain.periodic_x != domain_.periodic_x ||
      domain.periodic_y != domain_.periodic_y)
    return false;
  const Real limit2 = 0.25 * skin_ * skin_;
  for (std::size_t k = 0; k < order_.size(); ++k) {
    const int i = order_[k];
    if (particles.status[i] == ParticleStatus::kLeft) return false;
    const Real x = particles.x[i], y = particles.y[i];
    px_[k] = x;
    py_[k] = y;
    Real dx = x - x_built_[k], dy = y - y_built_[k];
    if (domain.periodic_x) dx = std::min(std::abs(dx), domain.length - std::abs(dx));
    if (domain.periodic_y) dy = std::min(std::abs(dy), domain.width - std::abs(dy));
    if (dx * dx + dy * dy > limit2) return false;
  }
  return true;
}

template <bool kPeriodicX, bool kPeriodicY, class Kernel>
Real CellList::pair_loop(const Kernel& kernel, const Domain& domain, bool want_energy) {
  const Real rc2 = kernel.rc2;
  const Real length = domain.length, width = domain.width;
  const Real half_length = length / 2, half_width = width / 2;
  const int* start = pair_start_.data();
  const int* partner = pair_b_.data();
  const Real* px = px_.data();
  const Real* py = py_.data();
  Real* fx = fx_.data();
  Real* fy = fy_.data();
  Real energy = 0;
  const int n = static_cast<int>(order_.size());
  for (int a = 0; a < n; ++a) {
    const Real xa = px[a], ya = py[a];
    Real fxa = 0, fya = 0;  // in registers: no store-to-load chain through fx[a]
    for (int p = start[a]; p < start[a + 1]; ++p) {
      const int b = partner[p];
      Real dx = px[b] - xa;
      Real dy = py[b] - ya;
      // Minimum image by comparison: the box is at least three reaches wide.
      if constexpr (kPeriodicX) dx = dx > half_length ? dx - length : dx < -half_length ? dx + length : dx;
      if constexpr (kPeriodicY) dy = dy > half_width ? dy - width : dy < -half_width ? dy + width : dy;
      const Real r2 = dx * dx + dy * dy;
      // Masked, not branched: about 40 % of list pairs lie in the skin, unpredictably. Pairs in
      // the skin are at r >= cutoff > 0, so evaluating the kernel there is harmless.
      const Real inside = r2 < rc2 ? 1.0 : 0.0;
      const Real f = kernel.force_over_r(r2) * inside;
      fxa -= f * dx;
      fya -= f * dy;
      fx[b] += f * dx;
      fy[b] += f * dy;
      if (want_energy) energy += kernel.energy(r2) * inside;
    }
    fx[a] += fxa;
    fy[a] += fya;
  }
  return energy;
}

Real CellList::compute_forces(Particles& particles, const PairPotential& potential,
                              const Domain& domain, bool want_energy) {
  if (!gather_if_valid(particles, domain, potential.cutoff)) {
    // The skin must leave three cells per periodic direction for the half shell.
    skin_ = 0.3 * potential.cutoff;
    const Real reach = potential.cutoff + skin_;
    if ((domain.periodic_x && domain.length < 3 * reach) ||
        (domain.periodic_y && domain.width < 3 * reach))
      skin_ = 0;
    build(particles, domain, potential.cutoff + skin_);
    make_pairs(domain, potential.cutoff + skin_);
    x_built_ = px_;
    y_built_ = py_;
    cutoff_ = potential.cutoff;
    domain_ = domain;
  }
  std::fill(fx_.begin(), fx_.end(), 0);
  std::fill(fy_.begin(), fy_.end(), 0);
  const Real energy = with_kernel(potential, [&](const auto& k) {
    if (domain.periodic_x && domain.periodic_y) return pair_loop<true, true>(k, domain, want_energy);
    if (domain.periodic_x) return pair_loop<true, false>(k, domain, want_energy);
    if (domain.periodic_y) return pair_loop<false, true>(k, domain, want_energy);
    return pair_loop<false, false>(k, domain, want_energy);
  });
  if (order_.size() != static_cast<std::size_t>(particles.size())) {  // some are off the list
    particles.fx.setZero();
    particles.fy.setZero();
  }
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
