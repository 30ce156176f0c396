// What the engine reports: one Observables row per step, the event catalog, the trigger log.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/params.hpp"

namespace rainslide::engine {

// Both clocks (docs/model.md "Time-scale separation (Sec. 3.1) and the two clocks"): rain_time
// advances only while rain acts (with time-scale separation it stands still while anything
// slides); dynamics_time always advances.
struct Observables {
  std::int64_t step = 0;          // steps taken
  Real rain_time = 0;             // [time] rain clock
  Real dynamics_time = 0;         // [time] dynamics clock
  Real kinetic_energy = 0;        // [mass*length^2/time^2] sum of (m_i + w_i) v_i^2 / 2
  int moving = 0;                 // particles sliding now
  std::int64_t triggered = 0;     // static -> dynamic transitions so far
  int left = 0;                   // particles that have left the slope
  int on_slope = 0;               // N - left
  Real mean_speed_moving = 0;     // [length/time] mean |v| over moving particles (0 if none)
  Real total_water = 0;           // [mass] sum of w_i over particles on the slope
  Real runoff = 0;                // [mass] water the soil could not hold, so far (reservoir)
  Real rain_intensity = 0;        // I in force during this step
  Real wetting = 0;               // [time] the clock that drives Eq. 9 (see FrictionDriver)
  int substeps = 0;               // integration sub-steps used in this step (0: quiet step)
  Real closest_approach = 0;      // [length] smallest distance between two particles that the
                                  // step's force computations saw (pairs with a mover, every
                                  // sub-step); +inf when nothing moved. Resting pairs keep the
                                  // distance they had when they came to rest.
  std::int64_t events = 0;        // events started so far
  int removed = 0;                // of those that left, the particles a cut took away
};

// The slope's strength and water, averaged over the particles on the slope; computed when asked
// (Simulation::slope_state), not every step.
struct SlopeState {
  // Mean of the coefficient each particle's friction acts with, mu f (1 - r_u) (r_u only under
  // effective stress): what holds a unit of normal weight now.
  Real mean_static_friction = 0;
  Real mean_dynamic_friction = 0;
  Real mean_saturation = 0;           // water / capacity (0 for unbounded water)
  Real mean_pore_pressure_ratio = 0;  // r_u at the sliding surface
  Real max_pore_pressure_ratio = 0;
  // Infinite-slope factor of safety [c' + (N - u) tan phi] / T of every particle on sloped
  // ground (not beyond the toe), interaction forces left out (TRIGRS-style): min, mean, and how
  // many are below 1. NaN / 0 when no particle stands on sloped ground.
  Real min_factor_of_safety = 0;
  Real mean_factor_of_safety = 0;
  int weakest_particle = -1;          // id with the smallest one
  int below_one = 0;
};

// One avalanche: starts when a particle triggers while all are at rest, ends when all are at
// rest again (particles that left do not count as moving).
struct EventRecord {
  std::int64_t id = 0;
  Real trigger_time = 0;          // [time] rain clock at the first trigger
  Real start_dynamics_time = 0;   // [time] dynamics clock at the first trigger
  Real end_dynamics_time = -1;    // [time] dynamics clock when all came to rest; < 0: ongoing
  Real duration = 0;              // [time] end - start on the dynamics clock
  int particles = 0;              // distinct particles that moved during the event
  int left = 0;                   // of those, how many left the slope
  Real peak_kinetic_energy = 0;   // [energy]
  Real kinetic_energy_integral = 0;  // [energy*time] integral of KE dt (dynamics clock)
  int first_particle = -1;        // id of the first particle to trigger
  Real first_x = 0, first_y = 0;  // [length] its position at the trigger
  [[nodiscard]] bool ongoing() const { return end_dynamics_time < 0; }
};

// An avalanche reaching an asset (interventions.hpp): one record per asset and event, from the
// first moving particle inside the asset's region.
struct HitRecord {
  int asset = -1;                 // index in the order the assets were placed
  std::int64_t event = -1;        // the event's id
  Real rain_time = 0;             // [time] rain clock at the first particle's arrival
  Real dynamics_time = 0;         // [time] dynamics clock then
  int particles = 0;              // distinct moving particles that entered it in this event
  Real kinetic_energy = 0;        // [energy] sum of (m + w) v^2 / 2 of those as they entered
};

// Every static -> dynamic transition.
struct TriggerRecord {
  Real rain_time = 0;
  Real dynamics_time = 0;
  int particle = -1;
  std::int64_t event = -1;
  Real x = 0, y = 0;
};

}  // namespace rainslide::engine
