// Closed-form trigger time (Eq. 18) and sliding-block motion.
#include "engine/analytic.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace rainslide::engine {

Real degrees_to_radians(Real degrees) { return degrees * std::numbers::pi / 180; }

Real lubricated_friction(Real dry, Real wet, Real rate, Real wetting) {
  return wet + (dry - wet) * std::exp(-rate * wetting);  // Eq. 9
}

Real trigger_time(Real alpha_deg, Real m_hat, Real g, Real cohesion, Real mu_dry, Real mu_wet,
                  Real rate) {
  const Real a = degrees_to_radians(alpha_deg);
  // Eq. 17 with the sign of its first exponential corrected, solved for t (Eq. 18).
  const Real excess = std::tan(a) - cohesion / (m_hat * g * std::cos(a));
  if (excess > mu_dry) return 0;  // already above the dry threshold: triggers at once
  const Real argument = (excess - mu_wet) / (mu_dry - mu_wet);
  if (!(argument > 0) || rate <= 0) return std::numeric_limits<Real>::infinity();
  return -std::log(argument) / rate;
}

Real sliding_distance(Real alpha_deg, Real g, Real mu_d, Real t) {
  const Real a = degrees_to_radians(alpha_deg);
  const Real acceleration = g * (std::sin(a) - mu_d * std::cos(a));
  return acceleration > 0 ? acceleration * t * t / 2 : 0;
}

}  // namespace rainslide::engine
