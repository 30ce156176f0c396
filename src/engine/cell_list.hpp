// Cell list of side >= cutoff with the half-shell of Fig. 2b: each pair is visited once.
#pragma once

#include <vector>

#include "engine/heap_bytes.hpp"
#include "engine/pair_loop.hpp"
#include "engine/pair_potential.hpp"
#include "engine/params.hpp"
#include "engine/particles.hpp"
#include "engine/workers.hpp"

namespace rainslide::engine {

// Particles that have left the slope are not in the list. The particles are kept in cell order
// in contiguous scratch arrays, and the pairs within cutoff + skin in a Verlet list that is
// rebuilt only when a particle has moved half a skin or left.
//
// Threads (workers.hpp): the columns of cells are cut into strips, one task each. A strip's
// task adds the forces of its own particles only: the pairs inside it, then the pairs reaching
// into the next strip on their a side, and the previous strip's such pairs on their b side
// (computed twice, once per side, with the same bits). Each particle then receives its pair
// forces in the order of the one-strip list, so the forces are the same bits for any number of
// strips and threads. Pairs across a periodic edge are added after all strips, by one thread.
class CellList {
 public:
  // Rebuilds for the current positions and computes interaction forces into particles.fx/fy,
  // on workers' threads when given. Returns the potential energy when want_energy (else 0;
  // the energy is summed by one thread, in the one-strip list's order).
  // With scatter false the forces stay in cell order until scatter_forces() has been called for
  // every id (before the next compute_forces).
  Real compute_forces(Particles& particles, const PairPotential& potential, const Domain& domain,
                      bool want_energy, Workers* workers = nullptr, bool scatter = true);
  // The last compute_forces' forces of ids [begin, end) into particles.fx/fy (0 for those off
  // the list).
  void scatter_forces(Particles& particles, int begin, int end) const;
  // [length^2] The smallest squared separation of a pair in the last compute_forces.
  [[nodiscard]] Real closest2() const { return closest2_; }
  // Which vector instructions the pair loop uses (all give the same bits; for tests).
  void set_simd_path(SimdPath path) { simd_path_ = path; }
  // Strips the pairs are cut into (1 without workers; for tests).
  [[nodiscard]] int strips() const { return static_cast<int>(strips_.size()); }
  // What a copy allocates (the Verlet list and its gathered arrays).
  [[nodiscard]] std::size_t heap_bytes() const;

 private:
  // Verlet list pairs, grouped by a, padded to whole blocks (offsets 2k into position_, see
  // PairList).
  struct PairBuffer {
    std::vector<int> a, b;
    std::size_t count = 0;  // pairs in use, a multiple of kPairBlock
    void make_room(std::size_t size);  // at least size slots, growing geometrically
    void finish(std::size_t pairs, int sentinel);  // pads with the pair (sentinel, sentinel + 1)
    [[nodiscard]] PairList list() const { return {a.data(), b.data(), count}; }
  };
  struct Strip {
    int first_column = 0, end_column = 0;  // cell columns [first, end) (x index)
    int begin = 0, end = 0;                // its particles: gathered indices [begin, end)
    PairBuffer inner;     // both particles in the strip
    PairBuffer outgoing;  // a in its last column, b in the next strip's first column
    PairBuffer wrapped;   // seen across a periodic edge (minimum image)
    Real closest2 = 0;    // of its pairs, in the last force pass
  };

  void build(const Particles& particles, const Domain& domain, Real reach, int strips,
             Workers* workers);
  void cut_strips(int strips);
  void make_pairs(Strip& strip, int index, const Domain& domain, Real reach);
  bool gather_if_valid(const Particles& particles, const Domain& domain, Real cutoff,
                       Workers* workers);
  bool gather_range(const Particles& particles, const Domain& domain, std::size_t from,
                    std::size_t to);
  Real add_strip_forces(int index, const PairPotential& potential, const Domain& open);

  int ncx_ = 0, ncy_ = 0;
  Real cell_x_ = 1, cell_y_ = 1;
  std::vector<int> cell_start_;    // ncx*ncy + 1 offsets into order_
  std::vector<int> order_;         // particle ids in cell order
  // Gathered positions and forces in cell order, (x, y) interleaved, then four sentinels per
  // strip (the padding pairs' ends). Positions of a kept list are unwrapped (see
  // gather_if_valid).
  std::vector<Real> position_, force_;
  std::vector<int> slot_of_;       // per particle id, its index in order_ (-1 if off the list)
  std::vector<int> fill_;          // scratch of build(): per cell and range of ids
  std::vector<Strip> strips_;
  int requested_strips_ = 0;       // what the last build was asked for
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
