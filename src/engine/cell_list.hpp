// Cell list of side >= cutoff with the half-shell of Fig. 2b: each pair is visited once.
#pragma once

#include <vector>

#include "engine/params.hpp"
#include "engine/particles.hpp"

namespace rainslide::engine {

struct PairPotential {
  Potential kind = Potential::kLennardJones12_6;
  Real epsilon = 1.0;   // [force*length]
  Real sigma = 1.0;     // [length]
  Real cutoff = 1.0;    // [length]
  bool shift = false;   // subtract V(cutoff) from the energy (forces unchanged)

  // V(R) (Eq. 6) and f(R)/R with f = -dV/dR, at squared distance r2 < cutoff^2.
  [[nodiscard]] Real energy(Real r2) const;
  [[nodiscard]] Real force_over_r(Real r2) const;
};

struct Domain {
  Real length = 0, width = 0;          // [length]
  bool periodic_x = false, periodic_y = false;
};

// Particles that have left the slope are not in the list. The particles are kept in cell order
// in contiguous scratch arrays, and the pairs within cutoff + skin in a Verlet list that is
// rebuilt only when a particle has moved half a skin or left.
class CellList {
 public:
  // Rebuilds for the current positions and computes interaction forces into particles.fx/fy.
  // Returns the potential energy when want_energy (else 0).
  Real compute_forces(Particles& particles, const PairPotential& potential, const Domain& domain,
                      bool want_energy);

 private:
  void build(const Particles& particles, const Domain& domain, Real reach);
  void make_pairs(const Domain& domain, Real reach);
  bool gather_if_valid(const Particles& particles, const Domain& domain, Real cutoff);
  template <bool kPeriodicX, bool kPeriodicY, class Kernel>
  Real pair_loop(const Kernel& kernel, const Domain& domain, bool want_energy);

  int ncx_ = 0, ncy_ = 0;
  Real cell_x_ = 1, cell_y_ = 1;
  std::vector<int> cell_start_;    // ncx*ncy + 1 offsets into order_
  std::vector<int> order_;         // particle ids in cell order
  std::vector<Real> px_, py_, fx_, fy_;  // gathered positions and forces, in cell order
  std::vector<int> cell_of_;       // per particle id, its cell (-1 if off the list)
  std::vector<int> pair_start_, pair_b_;  // Verlet list (CSR): partners b > a of each a within reach
  std::vector<Real> x_built_, y_built_;  // positions when the list was built
  Real skin_ = 0, cutoff_ = 0;
  Domain domain_;
};

// O(N^2) reference: same forces, every pair with the minimum image. For tests.
Real brute_force_forces(Particles& particles, const PairPotential& potential, const Domain& domain,
                        bool want_energy);

}  // namespace rainslide::engine
