// Blocks that hold their load: contacts scaled to the weight keep every pair at >= 0.8 x 2r in
// the shipped Table 1 runs, the step's closest approach is what a brute force finds, and a block
// jammed against a strong one comes to rest as statics says.
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/cell_list.hpp"
#include "engine/simulation.hpp"
#include "engine_test_support.hpp"

using namespace rainslide;
using engine::Real;

namespace {

// Release builds run the paper's whole horizon; the sanitizer build (ASan + UBSan, the engine at
// -O1, with assertions: several times slower) a horizon past the first avalanches (Sim 1's start
// at t = 977), with fewer busy steps.
#ifdef NDEBUG
constexpr double kHorizon = 3000;
constexpr int kBusySteps = 1000;
#else
constexpr double kHorizon = 1700;
constexpr int kBusySteps = 200;
#endif

struct Approach {
  Real closest = std::numeric_limits<Real>::infinity();
  double at = -1;
  int busy_steps = 0;
};

Approach closest_over_run(const engine::Params& p, double until) {
  engine::Simulation sim(p);
  Approach a;
  while (sim.observables().rain_time < until - 1e-9) {
    sim.step();
    const Real d = sim.observables().closest_approach;
    a.busy_steps += std::isfinite(d);
    if (d < a.closest) {
      a.closest = d;
      a.at = sim.observables().dynamics_time;
    }
  }
  return a;
}

}  // namespace

TEST_CASE("no two blocks come closer than 0.8 x 2r in Sim 1 and Sim 3 (the default reading)") {
  for (const char* name : {"sim1", "sim3"}) {
    const engine::Params p = engine::preset(name);
    const Approach a = closest_over_run(p, kHorizon);
    CAPTURE(name, kHorizon, a.closest, a.at, a.busy_steps);
    CHECK(a.busy_steps > kBusySteps);  // avalanches happened
    CHECK(a.closest >= 0.8 * 2 * p.radius);
  }
}

TEST_CASE("the paper's literal reading lets blocks into each other (eps fixed, weights growing)") {
  // Why contacts scale with the weight: with eps = 1e-3 and masses multiplied by the unbounded
  // rain, the first avalanches already squeeze pairs far inside 0.8 x 2r.
  const engine::Params p = engine::preset("sim1", "paper");
  const Approach a = closest_over_run(p, 1300);
  CAPTURE(a.closest, a.at);
  CHECK(a.closest < 0.8 * 2 * p.radius);
}

TEST_CASE("the step's closest approach is the closest pair a brute force finds among movers") {
  const engine::Params p = test::active_slope(16, 40);
  engine::Simulation sim(p);
  int compared = 0;
  for (int step = 0; step < 3000 && compared < 30; ++step) {
    sim.step();
    if (sim.observables().moving == 0 || step % 5 != 0) continue;
    // The step's closest approach covers every sub-step; at its end the closest pair with a mover
    // can only be as close or farther.
    const auto& particles = sim.particles();
    Real brute = std::numeric_limits<Real>::infinity();
    for (int i = 0; i < particles.size(); ++i) {
      if (particles.status[i] != engine::ParticleStatus::kMoving) continue;
      for (int j = 0; j < particles.size(); ++j) {
        if (j == i || particles.status[j] == engine::ParticleStatus::kLeft) continue;
        brute = std::min(brute, std::hypot(particles.x[j] - particles.x[i],
                                           particles.y[j] - particles.y[i]));
      }
    }
    if (brute >= p.cutoff) continue;  // no mover had a neighbour within the cutoff
    CHECK(sim.observables().closest_approach <= brute * (1 + 1e-12));
    // And the O(N) cell search finds the overall closest pair as the O(N^2) loop does.
    const engine::ClosestPair cells = engine::closest_pair(particles, sim.domain(), p.cutoff);
    Real all = std::numeric_limits<Real>::infinity();
    for (int i = 0; i < particles.size(); ++i)
      for (int j = i + 1; j < particles.size(); ++j)
        if (particles.status[i] != engine::ParticleStatus::kLeft &&
            particles.status[j] != engine::ParticleStatus::kLeft)
          all = std::min(all, std::hypot(particles.x[j] - particles.x[i],
                                         particles.y[j] - particles.y[i]));
    CHECK(cells.distance == Approx(all).epsilon(1e-14));
    ++compared;
  }
  CHECK(compared >= 10);
}

TEST_CASE("a block jammed against a strong one comes to rest where statics puts it") {
  // Two blocks in a column on 22 degrees: the upper one on a slippery cell (mu = 0.2, it cannot
  // hold its weight), the lower one on a rough cell. The upper one leans on the lower: at rest,
  // the contact carries W (sin a - mu_s cos a) <= F <= W (sin a + mu_s cos a). With stiff
  // contacts and sub-steps too long for them, Verlet rattled it forever and the event never
  // ended.
  engine::Params p = engine::preset("sim1");
  p.grid_nx = 2;
  p.grid_ny = 1;
  p.slope_length = 30;
  p.slope_width = 3;
  p.toe = -1;
  p.cohesion = p.cohesion_noise = 0;
  p.rain_intensity = 0;
  engine::Simulation sim(p);
  Eigen::ArrayXXd factor = sim.surface().friction_factor;
  factor.setConstant(1.5);                         // mu_s = 1.725: the lower block holds
  factor(0, 0) = 0.2 / p.static_friction_dry;      // the upper block's cell: mu_s = 0.2
  sim.apply(engine::PaintSurface{engine::SurfaceField::kFrictionFactor, factor});
  sim.step();
  REQUIRE(sim.events().size() == 1);
  for (int step = 0; step < 2000 && sim.observables().moving > 0; ++step) sim.step();
  CHECK(sim.observables().moving == 0);
  CHECK(sim.events().front().particles == 1);  // the lower block held
  const auto& q = sim.particles();
  const Real distance = std::hypot(q.x[1] - q.x[0], q.y[1] - q.y[0]);
  const Real contact = sim.pair_potential().force_over_r(distance * distance) * distance;
  const Real weight = p.mass * p.gravity, alpha = 22 * std::acos(-1.0) / 180;
  CAPTURE(distance, contact);
  CHECK(distance >= 0.8 * 2 * p.radius);
  CHECK(contact >= weight * (std::sin(alpha) - 0.2 * std::cos(alpha)) * (1 - 1e-9));
  CHECK(contact <= weight * (std::sin(alpha) + 0.2 * std::cos(alpha)) * (1 + 1e-9));
}
