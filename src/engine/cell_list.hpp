// Cell list of side >= cutoff with the half-shell of Fig. 2b: each pair is visited once.
#pragma once

#include <vector>

#include "engine/heap_bytes.hpp"
#include "engine/pair_loop.hpp"
#include "engine/pair_potential.hpp"
#include "engine/params.hpp"
#include "engine/particles.hpp"

namespace rainslide::engine {

// Particles that have left the slope are not in the list. The particles are kept in cell order
// in contiguous scratch arrays, and the pairs within cutoff + skin in a Verlet list that is
// rebuilt only when a particle has moved half a skin or left.
class CellList {
 public:
  // Rebuilds for the current positions and computes interaction forces into particles.fx/fy.
  // Returns the potential energy when want_energy (else 0).
  Real compute_forces(Particles& particles, const PairPotential& potential, const Domain& domain,
                      bool want_energy);
  // [length^2] The smallest squared separation of a pair in the last compute_forces.
  [[nodiscard]] Real closest2() const { return closest2_; }
  // Which vector instructions the pair loop uses (all give the same bits; for tests).
  void set_simd_path(SimdPath path) { simd_path_ = path; }
  // What a copy allocates (the Verlet list and its gathered arrays).
  [[nodiscard]] std::size_t heap_bytes() const {
    return engine::heap_bytes_of(cell_start_, order_, position_, force_, cell_of_, fill_, direct_.a,
                                 direct_.b, wrapped_.a, wrapped_.b, position_built_);
  }

 private:
  void build(const Particles& particles, const Domain& domain, Real reach);
  void make_pairs(const Domain& domain, Real reach);
  bool gather_if_valid(const Particles& particles, const Domain& domain, Real cutoff);

  int ncx_ = 0, ncy_ = 0;
  Real cell_x_ = 1, cell_y_ = 1;
  std::vector<int> cell_start_;    // ncx*ncy + 1 offsets into order_
  std::vector<int> order_;         // particle ids in cell order
  // Gathered positions and forces in cell order, (x, y) interleaved, then two sentinels (the
  // padding pairs' ends). Positions of a kept list are unwrapped (see gather_if_valid).
  std::vector<Real> position_, force_;
  std::vector<int> cell_of_;       // per particle id, its cell (-1 if off the list)
  std::vector<int> fill_;          // scratch of build()
  // Verlet list: pairs within reach, grouped by a, padded to whole blocks (offsets 2k into
  // position_, see PairList); those found across a periodic edge apart.
  struct PairBuffer {
    std::vector<int> a, b;
    std::size_t count = 0;  // pairs in use, a multiple of kPairBlock
    void make_room(std::size_t size);  // at least size slots, growing geometrically
    void finish(std::size_t pairs, int n);
  };
  PairBuffer direct_, wrapped_;
  SimdPath simd_path_ = SimdPath::kAuto;
  std::vector<Real> position_built_;  // positions when the list was built
  Real skin_ = 0, cutoff_ = 0;
  Real closest2_ = 0;
  Domain domain_;
};

// The closest pair of particles on the slope (minimum image on periodic edges), found on cells of
// side `reach`: pairs farther apart than reach are not looked at. distance = +inf and ids -1 when
// no pair is within reach. O(N); for invariant checks (tests, diagnostics).
struct ClosestPair {
  Real distance;  // [length]
  int a, b;
};
ClosestPair closest_pair(const Particles& particles, const Domain& domain, Real reach);

// O(N^2) reference: same forces, every pair with the minimum image. For tests.
Real brute_force_forces(Particles& particles, const PairPotential& potential, const Domain& domain,
                        bool want_energy);

}  // namespace rainslide::engine
