// Closed-form results of the model, used by tests, the trigger-vs-slope scenario and plots.
#pragma once

#include "engine/params.hpp"

namespace rainslide::engine {

// Eq. 9: mu(t) = mu_inf + (mu_0 - mu_inf) exp(-w0 t).
Real lubricated_friction(Real dry, Real wet, Real rate, Real wetting);

// Eq. 18: trigger time T of an isolated particle of constant total mass m_hat on a slope
// alpha_deg with cohesion c, gravity g and static friction of Eq. 9:
//   T = -(1/w0) ln[(tan a - c / (m_hat g cos a) - mu_inf) / (mu_0 - mu_inf)].
// Returns 0 when it triggers at once (the log argument >= 1), +inf when it never triggers
// (argument <= 0, i.e. even the wet friction holds it, or w0 = 0 and it is not already sliding).
Real trigger_time(Real alpha_deg, Real m_hat, Real g, Real cohesion, Real mu_dry, Real mu_wet,
                  Real rate);

// Distance slid by a block released at rest on a uniform slope with dynamic friction mu_d:
// x(t) = g (sin a - mu_d cos a) t^2 / 2 (0 when friction holds it).
Real sliding_distance(Real alpha_deg, Real g, Real mu_d, Real t);

Real degrees_to_radians(Real degrees);

}  // namespace rainslide::engine
