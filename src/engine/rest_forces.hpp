// The interaction force each resting particle gets from its resting neighbours. It is constant
// while they rest, so a step where few particles move recomputes only the pairs that involve a
// moving one, and puts back the rest force of those it disturbed. Stale when a particle changes
// status (renew_around) or when the potential or the particles' set changes (the owner rebuilds).
#pragma once

#include <vector>

#include "engine/cell_grid.hpp"
#include "engine/heap_bytes.hpp"
#include "engine/pair_potential.hpp"
#include "engine/particles.hpp"

namespace rainslide::engine {

class RestForces {
 public:
  void reset(int n);  // zero rest forces, nobody perturbed
  // i's rest force from its resting neighbours in grid (Eqs. 6-7).
  void recompute(int i, const CellGrid& grid, const Particles& particles,
                 const PairPotential& potential);
  // i's force now differs from its rest force (a mover touched it).
  void mark_perturbed(int i);
  // Every resting particle's force may differ (the full pair loop ran).
  void mark_all_perturbed();
  // Resting particles back to their rest force; afterwards nobody is perturbed.
  // Invariant between steps: an unperturbed resting particle's force is its rest force.
  void restore(Particles& particles);
  // The resting particles around each of `changed` (and those of them that now rest) have a new
  // rest force, and their force is marked to be put back.
  void renew_around(const std::vector<int>& changed, const CellGrid& grid,
                    const Particles& particles, const PairPotential& potential);

  [[nodiscard]] bool all_perturbed() const { return all_perturbed_; }
  [[nodiscard]] const std::vector<int>& perturbed() const { return perturbed_; }
  // Whose force the last restore() put back (everyone's when all were perturbed): their force
  // changed, so they are due a look at Eq. 2 as much as the newly perturbed.
  [[nodiscard]] const std::vector<int>& restored() const { return restored_; }
  [[nodiscard]] bool restored_all() const { return restored_all_; }
  // What a copy allocates.
  [[nodiscard]] std::size_t heap_bytes() const {
    return engine::heap_bytes_of(fx_, fy_, perturbed_, flag_, dirty_, restored_);
  }

 private:
  RealArray fx_, fy_;  // [force]
  std::vector<int> perturbed_;
  std::vector<char> flag_;
  std::vector<int> dirty_;  // scratch of renew_around
  std::vector<int> restored_;
  bool all_perturbed_ = false;
  bool restored_all_ = false;
};

}  // namespace rainslide::engine
