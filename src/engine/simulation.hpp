// The particle model advanced in time: rain and the water in the soil, strength, forces, the
// Mohr-Coulomb trigger, Verlet. The order of the step lives here; each job in a file of its own.
#pragma once

#include <atomic>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "engine/catalog.hpp"
#include "engine/cell_grid.hpp"
#include "engine/cell_list.hpp"
#include "engine/interventions.hpp"
#include "engine/motion.hpp"
#include "engine/observables.hpp"
#include "engine/param_table.hpp"
#include "engine/params.hpp"
#include "engine/particles.hpp"
#include "engine/rest_forces.hpp"
#include "engine/rng.hpp"
#include "engine/strength.hpp"
#include "engine/surface.hpp"
#include "engine/workers.hpp"

namespace rainslide::engine {

// The step could not be integrated (a particle would need more than max_substeps sub-steps, or
// a value became non-finite). Observables, events and triggers of the steps before stay valid;
// the particle state is that of the failure point, and further step() calls throw again.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The commands a script or the UI may send between steps.
struct SetParam {
  std::string name;
  ParamValue value;
};
struct SetRainIntensity {
  Real intensity;
};
struct PaintSurface {
  SurfaceField field;
  Eigen::Array<Real, Eigen::Dynamic, Eigen::Dynamic> values;  // same shape as the field
};
// Interventions and assets (interventions.hpp) are commands too, so a session replays them.
using Command = std::variant<SetParam, SetRainIntensity, PaintSurface, Intervene,
                             UndoIntervention, PlaceAsset>;

class Simulation {
 public:
  // Starts from the regular grid of Fig. 1 (params.grid_nx x grid_ny, spacing grid_spacing,
  // first particle at (spacing/2, spacing/2)), holding params.initial_saturation of its water
  // capacity with the pore pressure in equilibrium. Validates params; throws
  // std::invalid_argument.
  explicit Simulation(const Params& params);
  // Starts from given particles (e.g. read from a frames file); their arrays must have equal
  // sizes and positions inside the domain.
  Simulation(const Params& params, const Particles& initial);

  // Advances by params().dt. Throws NumericalError if it cannot.
  void step() { step(BetweenSubsteps{}); }
  // What a viewer is called with between the sub-steps of a step that integrates motion (after
  // each but the last): positions, velocities, forces and statuses are those of that sub-step,
  // the observables and the catalog still the last whole step's (and the slope state, if it
  // was asked for after that step). It reads through the const accessors and changes nothing,
  // so a step with a viewer has the bits of one without.
  using BetweenSubsteps = std::function<void(const Simulation&)>;
  void step(const BetweenSubsteps& between_substeps);

  // Applies a command; parameter changes are validated and only "runtime" parameters may change
  // (std::invalid_argument otherwise, state unchanged).
  void apply(const Command& command);

  [[nodiscard]] const Params& params() const { return params_; }
  // Threads the step runs on (params.threads, or what 0 chose for this many particles).
  [[nodiscard]] int threads() const { return workers_ ? workers_->threads() : 1; }
  [[nodiscard]] const Particles& particles() const { return particles_; }
  [[nodiscard]] const Surface& surface() const { return surface_; }
  [[nodiscard]] const Observables& observables() const { return observables_; }
  [[nodiscard]] const std::vector<EventRecord>& events() const { return catalog_.events(); }
  [[nodiscard]] const TriggerLog& triggers() const { return catalog_.triggers(); }
  [[nodiscard]] const std::vector<HitRecord>& hits() const { return catalog_.hits(); }
  // The interventions in force, the assets, and their totals (interventions.hpp).
  [[nodiscard]] const Interventions& interventions() const { return interventions_; }
  // Is particle i held against a wall's upslope face? (Eq. 2 then sees no downslope push: the
  // wall takes what static friction cannot, wall_reaction().)
  [[nodiscard]] bool held_by_wall(int i) const { return spatial_ && held_[i] != 0; }
  // The force the walls take now: the sum of wall_reaction() over the resting particles held
  // against them. [force]
  [[nodiscard]] Real wall_force() const;
  // Eq. 2 at particle i, as the trigger sees it: the active force F^(a) (the downslope push a
  // wall takes left out), the static resistance F^(s) + c', and their ratio.
  struct ForceBalance {
    Real active_x = 0, active_y = 0;  // [force]
    Real driving = 0;                 // [force] |F^(a)|
    Real resisting = 0;               // [force] F^(s) + c'
    Real factor_of_safety = 0;        // resisting / driving (+inf when nothing drives)
  };
  [[nodiscard]] ForceBalance force_balance(int i) const;
  // Means, extremes and factors of safety over the slope now (computed on the first call after
  // a step or a command, then kept; a viewer between sub-steps gets the last whole step's if it
  // was computed, that sub-step's if not).
  [[nodiscard]] const SlopeState& slope_state() const;
  // What a view shows of particle i, each value as its accessor below gives it (saturation_at,
  // factor_of_safety, infinite_slope_factor_of_safety, static_friction_at, cohesion_at,
  // force_balance, held_by_wall), computed together. Factors of safety are NaN for a particle
  // that left (its balance then 0).
  struct LocalState {
    Real saturation = 0, factor_of_safety = 0, infinite_slope_factor_of_safety = 0;
    Real static_friction = 0, cohesion = 0;  // [force] cohesion
    ForceBalance balance;
    bool held = false;
  };
  [[nodiscard]] LocalState local_state(int i) const;
  // Calls fn(from, to) for consecutive blocks of [0, count) on the step's threads, returning
  // when all are done; fn may only read the simulation (a viewer between steps or sub-steps
  // reads it in parallel this way).
  void parallel_for(int count, const std::function<void(int, int)>& fn) const;

  // Friction coefficients before the local factor: Eq. 9 at the current wetting, or the dry
  // values under effective stress.
  [[nodiscard]] Real static_friction() const;
  [[nodiscard]] Real dynamic_friction() const;
  // The coefficients under particle i: the quenched factor times the above, times 1 - r_u
  // under effective stress (what its normal weight is multiplied by); the cohesion c' there
  // (the surface field plus what suction adds).
  [[nodiscard]] Real static_friction_at(int i) const;
  [[nodiscard]] Real dynamic_friction_at(int i) const;
  [[nodiscard]] Real cohesion_at(int i) const;
  // water / capacity of particle i (0 for unbounded water).
  [[nodiscard]] Real saturation_at(int i) const;
  // Resisting over active force, (F^(s) + c') / |F^(a)| (Eqs. 2, 3, 8); > 1 holds, < 1 slides.
  // +inf when no active force acts.
  [[nodiscard]] Real factor_of_safety(int i) const;
  // The infinite-slope factor of safety [c' + (N - u) tan phi] / T of the ground under i, with
  // its weight and water and without interaction forces (TRIGRS-style); +inf on flat ground.
  [[nodiscard]] Real infinite_slope_factor_of_safety(int i) const;
  // Total pair potential energy of the particles on the slope (Eq. 6, truncated as configured).
  [[nodiscard]] Real potential_energy() const;
  [[nodiscard]] PairPotential pair_potential() const;
  [[nodiscard]] Domain domain() const;

  // A Simulation holds only values (arrays, vectors, plain structs; no pointer into itself, no
  // cache keyed by an address), so a copy is an exact snapshot: the copy and the original step
  // on bit for bit alike. (Two exceptions hold no state of their own: the threads of the step,
  // which a copy shares, and copies stepped at once take turns with; and the full chunks of the
  // trigger log, which copies share read-only, see trigger_log.hpp.)
  // [bytes] What such a copy allocates: the object, the particle arrays, surface fields,
  // neighbour lists, rest forces and the catalog, but not the shared chunks of the trigger log.
  [[nodiscard]] std::size_t snapshot_bytes() const;

 private:
  void initialise();
  void derive();
  void refresh_local(int i);
  void refresh_local_if_moved(int i);
  void refresh_mover(int i);
  void rebuild_forces();
  void ensure_grid();
  [[nodiscard]] bool bulk_motion() const;
  template <class Water, bool kSpatial>
  void rain_and_check(const Water& water, bool raining);
  void integrate(Real duration, const BetweenSubsteps& between_substeps);
  [[nodiscard]] Real substep_limit();
  [[nodiscard]] MotionArrays motion_arrays();
  [[nodiscard]] MoverSet mover_set() const;
  [[nodiscard]] Real velocity_threshold2() const {
    return params_.velocity_threshold * params_.velocity_threshold;
  }
  void kick_and_drift(Real h);
  // Returns true when the forces were left in cell order for the second half kick's blocks to
  // fetch (everyone moves: cells_.scatter_forces of each block of ids in its task).
  bool compute_forces();
  void compute_forces_sparse();
  template <class Kernel>
  void sparse_forces(const Kernel& kernel);
  void update_status();
  [[nodiscard]] Real static_resistance(int i) const;
  [[nodiscard]] Real infinite_slope_factor_of_safety(int i, Real saturation) const;
  [[nodiscard]] bool overcomes_resistance(int i) const;
  bool try_trigger(int i);
  void leave(int i);
  void apply_boundaries(int i);
  void finish_step();
  // Interventions (simulation_interventions.cpp).
  void intervene(const Intervene& command);
  void undo_intervention();
  void place_asset(const PlaceAsset& command);
  void refresh_spatial();
  void remove_particle(int i);
  void note_hit(int i);
  void drain_now();
  void hold_at_walls();
  [[nodiscard]] Real active_force_x(int i, Real total_mass) const;

  Params params_;
  Particles particles_;
  Surface surface_;
  CellList cells_;      // full half-shell pair loop, when many particles move
  std::shared_ptr<Workers> workers_;  // the step's threads beyond the caller's; null: one thread
  CellGrid grid_;       // linked cells, for the neighbourhoods of the few that move
  RestForces rest_;     // resting particles' forces from resting neighbours
  EventCatalog catalog_;
  std::uint64_t rain_key_ = 0;       // counter_uniform key of the rain stream
  std::int64_t rain_steps_ = 0;      // rain steps so far: the rain draws' counter
  std::int64_t rain_clock_steps_ = 0;  // steps in which the rain clock advanced
  Real total_water_ = 0;             // [mass] water of the particles on the slope
  Observables observables_;
  // Derived from params_ and the wetting clock (the hot loops read these).
  Real sigma_ = 0, g_sin_slope_ = 0, g_cos_slope_ = 0;
  Real lightest_ = 0;          // [mass] smallest dry mass (water only makes particles heavier)
  Real contact_substep_ = 0;   // [time] longest sub-step a contact at 2r allows (+inf: none)
  Strength strength_;
  PairPotential potential_;
  // Per particle, what the surface and the slope give where it stands.
  RealArray factor_, cohesion_, g_sin_, g_cos_;
  RealArray box_x_lo_, box_x_hi_, box_y_lo_, box_y_hi_;  // [length] where those stay the same
  // Current for every moving particle (the passes of motion.hpp read them); renewed when a
  // particle triggers, changes surface cell, and when rain or drainage changes a moving one:
  // m + w, 1 / (m + w), and the friction factor times 1 - r_u under effective stress.
  RealArray total_mass_, inverse_mass_, mover_friction_factor_;
  std::vector<int> movers_;           // ids of moving particles, ascending
  bool grid_stale_ = true;            // grid_ needs a rebuild before its next use
  std::vector<int> changed_;          // status changes in the current sub-step
  struct RainBlock {                  // what rain_and_check found in one block of particles
    Real water_sum = 0, runoff = 0;   // [mass]
    Real drained = 0;                 // [mass] what drains took (interventions.hpp)
    std::vector<int> overcome;        // resting particles past Eq. 2, ascending
  };
  std::vector<RainBlock> rain_blocks_;
  std::vector<int> look_;             // movers kick_and_drift says need apply_boundaries
  Real elapsed_in_step_ = 0;          // [time] sub-step time already integrated in this step
  Real closest2_ = std::numeric_limits<Real>::infinity();  // [length^2] smallest pair
                                                           // separation seen in this step
  int left_count_ = 0;
  bool forces_valid_ = false;
  // What the last second half kick read off (motion.hpp), while nothing has changed since:
  // no status change, no particle left, no rain, no command, no force rebuild.
  KickSummary summary_;
  bool summary_valid_ = false;
  bool failed_ = false;
  // Interventions: what is in force, and per particle what the spatial ones say where it stands
  // (sized when the first drain, wall or asset is placed; read only while spatial_).
  Interventions interventions_;
  bool spatial_ = false;
  std::vector<Wall> walls_;
  RealArray drain_level_;             // water at most this x capacity, r_u at most this x r_sat
  std::vector<std::uint8_t> held_;    // 1: against a wall's upslope face
  std::vector<int> asset_;            // the asset it stands in, -1 none
  std::vector<std::int64_t> hit_event_;  // the event and asset it was last counted in a hit for
  std::vector<int> hit_asset_;
  mutable SlopeState slope_state_;
  mutable bool slope_state_valid_ = false;
  // The slope state's sums per block of kMoverBlock particles by id, kept from one call to the
  // next: a block is summed again only if something it reads changed since (a particle's
  // surface look-up or its leaving marks its block; rain, a command or new parameters mark
  // all). Each block's sums are a function of its particles alone, so the kept ones have the
  // bits of a new pass.
  struct SlopeBlock {
    Real factor_sum = 0, saturation_sum = 0, pressure_sum = 0, fs_sum = 0;
    Real fs_min = std::numeric_limits<Real>::infinity();
    Real max_pressure = 0;
    int on_slope = 0, sloped = 0, below_one = 0, weakest = -1;
  };
  mutable std::vector<SlopeBlock> slope_blocks_;
  mutable std::vector<std::uint8_t> slope_block_stale_;  // 1: sum that block again
  mutable bool slope_blocks_stale_ = true;               // sum every block again
  // What each particle adds to those sums (its friction factor under effective stress, its
  // saturation, its infinite-slope FS), kept for the blocks marked 1 in slope_block_kept_: a
  // stale block computes again only its particles marked in slope_particle_stale_ (those whose
  // look-up changed or that left) and adds the kept values of the others, in the same order,
  // so its sums are the bits of a new pass. A pass over every block keeps none (the quiet
  // steps would only pay for the stores).
  mutable RealArray slope_factor_, slope_saturation_, slope_fs_;
  mutable std::vector<std::uint8_t> slope_block_kept_;
  mutable std::vector<std::uint8_t> slope_particle_stale_;
  void slope_changed_at(int i) {
    // Atomic: the looks of several blocks of movers may mark one block at once.
    if (!slope_blocks_stale_) {
      std::atomic_ref(slope_block_stale_[static_cast<std::size_t>(i / kMoverBlock)])
          .store(1, std::memory_order_relaxed);
      std::atomic_ref(slope_particle_stale_[static_cast<std::size_t>(i)])
          .store(1, std::memory_order_relaxed);
    }
  }
  void slope_changed() { slope_blocks_stale_ = true; }
};

}  // namespace rainslide::engine
