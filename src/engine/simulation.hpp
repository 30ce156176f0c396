// The particle model advanced in time: rain, lubrication, forces, Mohr-Coulomb trigger, Verlet.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "engine/cell_grid.hpp"
#include "engine/cell_list.hpp"
#include "engine/motion.hpp"
#include "engine/observables.hpp"
#include "engine/param_table.hpp"
#include "engine/params.hpp"
#include "engine/particles.hpp"
#include "engine/rng.hpp"
#include "engine/surface.hpp"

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
using Command = std::variant<SetParam, SetRainIntensity, PaintSurface>;

class Simulation {
 public:
  // Starts from the regular grid of Fig. 1 (params.grid_nx x grid_ny, spacing grid_spacing,
  // first particle at (spacing/2, spacing/2)). Validates params; throws std::invalid_argument.
  explicit Simulation(const Params& params);
  // Starts from given particles (e.g. read from a frames file); their arrays must have equal
  // sizes and positions inside the domain.
  Simulation(const Params& params, const Particles& initial);

  // Advances by params().dt. Throws NumericalError if it cannot.
  void step();

  // Applies a command; parameter changes are validated and only "runtime" parameters may change
  // (std::invalid_argument otherwise, state unchanged).
  void apply(const Command& command);

  [[nodiscard]] const Params& params() const { return params_; }
  [[nodiscard]] const Particles& particles() const { return particles_; }
  [[nodiscard]] const Surface& surface() const { return surface_; }
  [[nodiscard]] const Observables& observables() const { return observables_; }
  [[nodiscard]] const std::vector<EventRecord>& events() const { return events_; }
  [[nodiscard]] const std::vector<TriggerRecord>& triggers() const { return triggers_; }

  // Eq. 9 coefficients at the current wetting, before the local friction factor.
  [[nodiscard]] Real static_friction() const;
  [[nodiscard]] Real dynamic_friction() const;
  // Local values under particle i (Eq. 9 times the quenched factor; the cohesion field).
  [[nodiscard]] Real static_friction_at(int i) const;
  [[nodiscard]] Real dynamic_friction_at(int i) const;
  [[nodiscard]] Real cohesion_at(int i) const;
  // Resisting over active force, (F^(s) + c') / |F^(a)| (Eqs. 2, 3, 8); > 1 holds, < 1 slides.
  // +inf when no active force acts.
  [[nodiscard]] Real factor_of_safety(int i) const;
  // Total pair potential energy of the particles on the slope (Eq. 6, truncated as configured).
  [[nodiscard]] Real potential_energy() const;
  [[nodiscard]] PairPotential pair_potential() const;
  [[nodiscard]] Domain domain() const;

 private:
  void initialise();
  void derive();
  void refresh_local(int i);
  void refresh_local_if_moved(int i);
  void refresh_mass(int i);
  void rebuild_forces();
  void ensure_grid();
  [[nodiscard]] bool bulk_motion() const;
  void rain_and_check(bool rain, bool check);
  void integrate(Real duration);
  [[nodiscard]] Real substep_limit();
  [[nodiscard]] MotionArrays motion_arrays();
  [[nodiscard]] MoverSet mover_set() const;
  [[nodiscard]] Real velocity_threshold2() const {
    return params_.velocity_threshold * params_.velocity_threshold;
  }
  void kick_and_drift(Real h);
  void compute_forces();
  void compute_forces_sparse();
  void recompute_rest_force(int i);
  void mark_perturbed(int i);
  void restore_perturbed();
  void update_status(bool all_resting);
  [[nodiscard]] Real static_threshold(int i, Real total_mass) const;
  [[nodiscard]] Real active_force_squared(int i, Real total_mass) const;
  bool try_trigger(int i);
  void record_trigger(int i);
  void leave(int i);
  void apply_boundaries(int i);
  void finish_step();

  Params params_;
  Particles particles_;
  Surface surface_;
  CellList cells_;      // full half-shell pair loop, when many particles move
  CellGrid grid_;       // linked cells, for the neighbourhoods of the few that move
  std::uint64_t rain_key_ = 0;       // counter_uniform key of the rain stream
  std::int64_t rain_steps_ = 0;      // rain steps so far: the rain draws' counter
  std::int64_t rain_clock_steps_ = 0;  // steps in which the rain clock advanced
  Real total_water_ = 0;             // [mass] water of the particles on the slope
  Observables observables_;
  std::vector<EventRecord> events_;
  std::vector<TriggerRecord> triggers_;
  // Derived from params_ and the wetting clock (the hot loops read these).
  struct Derived {
    Real sigma = 0, g_sin = 0, g_cos = 0, static_friction = 0, dynamic_friction = 0;
  } derived_;
  PairPotential potential_;
  // Per particle, what the surface and the slope give where it stands.
  RealArray factor_, cohesion_, g_sin_, g_cos_;
  RealArray box_x_lo_, box_x_hi_, box_y_lo_, box_y_hi_;  // [length] where those stay the same
  // m + w and 1 / (m + w), current for every moving particle (the passes of motion.hpp read
  // them); renewed when a particle triggers and when rain falls on a moving one.
  RealArray total_mass_, inverse_mass_;
  // Interaction force from resting neighbours only: constant while they rest, so a step where
  // few particles move recomputes only the pairs that involve a moving one.
  RealArray rest_fx_, rest_fy_;
  std::vector<int> movers_;           // ids of moving particles, ascending
  std::vector<int> perturbed_;        // resting particles whose force differs from rest force
  std::vector<char> perturbed_flag_;
  bool all_perturbed_ = false;
  bool grid_stale_ = true;            // grid_ needs a rebuild before its next use
  std::vector<int> changed_;          // status changes in the current sub-step
  std::vector<int> look_;             // movers kick_and_drift says need apply_boundaries
  Real elapsed_in_step_ = 0;          // [time] sub-step time already integrated in this step
  Real mean_friction_factor_ = -1;    // over particles on the slope; < 0: to refresh
  int left_count_ = 0;
  bool forces_valid_ = false;
  // What the last second half kick read off (motion.hpp), while nothing has changed since:
  // no status change, no particle left, no rain, no command, no force rebuild.
  KickSummary summary_;
  bool summary_valid_ = false;
  bool failed_ = false;
};

}  // namespace rainslide::engine
