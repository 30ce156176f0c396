// Invariants of the model checked after every step of busy runs, against the state itself:
// no resting particle is over its Mohr-Coulomb threshold (Eq. 2), and the observables equal a
// recomputation from the particles.
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/simulation.hpp"
#include "engine_test_support.hpp"

using namespace rainslide;
using engine::Real;

namespace {

void check_invariants_over(engine::Params p, int steps) {
  engine::Simulation sim(p);
  int over_threshold = 0, observables_off = 0, busy_steps = 0;
  for (int step = 0; step < steps; ++step) {
    sim.step();
    const auto& particles = sim.particles();
    Real kinetic = 0, speed_sum = 0;
    int moving = 0;
    for (int i = 0; i < particles.size(); ++i) {
      if (particles.status[i] == engine::ParticleStatus::kResting) {
        // Eq. 2: a particle at rest is held, |F^(a)| <= F^(s) + c' (factor of safety >= 1).
        over_threshold += sim.factor_of_safety(i) < 1;
      } else if (particles.status[i] == engine::ParticleStatus::kMoving) {
        const Real v2 = particles.vx[i] * particles.vx[i] + particles.vy[i] * particles.vy[i];
        kinetic += 0.5 * (particles.dry_mass[i] + particles.water[i]) * v2;
        speed_sum += std::sqrt(v2);
        ++moving;
      }
    }
    const auto& o = sim.observables();
    busy_steps += moving > 0;
    observables_off += o.moving != moving ||
                       std::abs(o.kinetic_energy - kinetic) > 1e-12 * (kinetic + 1e-300) ||
                       std::abs(o.mean_speed_moving * moving - speed_sum) > 1e-12 * (speed_sum + 1e-300);
  }
  CHECK(busy_steps > steps / 10);  // the run really had avalanches
  CHECK(over_threshold == 0);
  CHECK(observables_off == 0);
}

}  // namespace

TEST_CASE("after every step no resting particle is over its threshold and the observables add up") {
  SECTION("few movers: the incremental force path") {
    check_invariants_over(test::active_slope(20, 60), 1500);
  }
  SECTION("everyone moves at times: the bulk path") {
    engine::Params p = test::active_slope(16, 40);
    p.slope_angle = 60;
    p.velocity_threshold = 0.05;  // sliders stop and restart often
    check_invariants_over(p, 800);
  }
}
