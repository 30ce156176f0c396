// Threads never change a bit: the step on 1, 2, 3 and 4 threads against the one-thread run,
// the strip-cut pair forces against the one-strip list, and the pool runs every task once.
#include <catch2/catch.hpp>
#include <atomic>
#include <cstring>
#include <vector>

#include "engine/cell_list.hpp"
#include "engine/rng.hpp"
#include "engine/simulation.hpp"
#include "engine/workers.hpp"
#include "engine_test_support.hpp"

using namespace rainslide;
using test::same_bits;

namespace {

// A gas of n x n particles at unit spacing with random velocities, periodic both ways.
engine::Simulation gas(int n, int threads) {
  engine::Params p = test::frictionless_gravity_free();
  p.grid_nx = p.grid_ny = n;
  p.grid_spacing = 1;
  p.slope_length = p.slope_width = n;
  p.downslope = engine::DownslopeBoundary::kPeriodic;
  p.lateral = engine::LateralBoundary::kPeriodic;
  p.epsilon = 1;
  p.mass = 1;
  p.sigma = 0.8909;
  p.cutoff = 1;
  p.max_displacement = 1e9;
  p.threads = threads;
  engine::Particles particles;
  particles.resize(n * n);
  engine::Rng rng(7, engine::kInitialStream);
  for (int i = 0; i < n * n; ++i) {
    particles.x[i] = i / n + 0.5;
    particles.y[i] = i % n + 0.5;
    particles.vx[i] = rng.uniform() - 0.5;
    particles.vy[i] = rng.uniform() - 0.5;
    particles.dry_mass[i] = 1;
    particles.status[i] = engine::ParticleStatus::kMoving;
  }
  return engine::Simulation(p, particles);
}

// An open slope where avalanches start, run out and leave (Eq. 2, dynamic friction, edges).
engine::Simulation avalanche(int threads) {
  engine::Params p = test::active_slope(40, 100);
  p.threads = threads;
  return engine::Simulation(p);
}

void require_same_run(const engine::Simulation& a, const engine::Simulation& b) {
  const auto& pa = a.particles();
  const auto& pb = b.particles();
  for (auto member : {&engine::Particles::x, &engine::Particles::y, &engine::Particles::vx,
                      &engine::Particles::vy, &engine::Particles::fx, &engine::Particles::fy,
                      &engine::Particles::water})
    CHECK(same_bits(pa.*member, pb.*member));
  CHECK((pa.status == pb.status).all());
  CHECK(same_bits(a.observables().kinetic_energy, b.observables().kinetic_energy));
  CHECK(same_bits(a.observables().closest_approach, b.observables().closest_approach));
  CHECK(a.observables().moving == b.observables().moving);
  REQUIRE(a.events().size() == b.events().size());
  for (std::size_t k = 0; k < a.events().size(); ++k) {
    CHECK(same_bits(a.events()[k].peak_kinetic_energy, b.events()[k].peak_kinetic_energy));
    CHECK(a.events()[k].particles == b.events()[k].particles);
  }
  REQUIRE(a.triggers().size() == b.triggers().size());
  for (std::size_t k = 0; k < a.triggers().size(); ++k)
    CHECK(a.triggers()[k].particle == b.triggers()[k].particle);
}

// make(threads) stepped `steps` times on 2, 3 and 4 threads against `one`, make(1) so stepped.
template <class Make>
void require_same_on_more_threads(const engine::Simulation& one, Make&& make, int steps) {
  for (int threads = 2; threads <= 4; ++threads) {
    INFO("threads " << threads);
    engine::Simulation many = make(threads);
    for (int s = 0; s < steps; ++s) many.step();
    require_same_run(one, many);
  }
}

}  // namespace

TEST_CASE("the pool runs every task exactly once, whatever the threads and task counts",
          "[engine][threads]") {
  for (int threads = 1; threads <= 4; ++threads) {
    engine::Workers workers(threads);
    CHECK(workers.threads() == threads);
    for (int tasks = 0; tasks <= 40; ++tasks) {
      for (int repeat = 0; repeat < 20; ++repeat) {
        std::vector<std::atomic<int>> runs(static_cast<std::size_t>(tasks));
        workers.run(tasks, [&](int t) { runs[static_cast<std::size_t>(t)].fetch_add(1); });
        for (const auto& r : runs) REQUIRE(r.load() == 1);
      }
    }
  }
}

TEST_CASE("pair forces cut into strips are the one-strip list's bits, open and periodic",
          "[engine][threads]") {
  for (const bool periodic : {false, true}) {
    INFO("periodic " << periodic);
    engine::Simulation sim = gas(48, 1);
    for (int s = 0; s < 20; ++s) sim.step();  // off the lattice
    engine::Particles reference = sim.particles();
    const engine::PairPotential potential = sim.pair_potential();
    const engine::Domain domain{48, 48, periodic, periodic};
    engine::CellList one;
    one.compute_forces(reference, potential, domain, false);
    REQUIRE(one.strips() == 1);
    for (int threads = 1; threads <= 4; ++threads) {
      INFO("threads " << threads);
      engine::Workers workers(threads);
      engine::CellList cut;
      engine::Particles p = sim.particles();
      cut.compute_forces(p, potential, domain, false, &workers);
      CHECK(cut.strips() == 4 * threads);
      CHECK(same_bits(p.fx, reference.fx));
      CHECK(same_bits(p.fy, reference.fy));
      CHECK(same_bits(cut.closest2(), one.closest2()));
    }
    // And they are the forces: the O(N^2) sum agrees to rounding.
    engine::Particles brute = sim.particles();
    engine::brute_force_forces(brute, potential, domain, false);
    CHECK((brute.fx - reference.fx).abs().maxCoeff() <= 1e-9 * brute.fx.abs().maxCoeff());
  }
}

TEST_CASE("a gas steps on 1, 2, 3 and 4 threads to the same bits", "[engine][threads]") {
  // 10 000 particles: more than one block of the kinetic-energy sums.
  engine::Simulation one = gas(100, 1);
  for (int s = 0; s < 30; ++s) one.step();
  for (int threads = 2; threads <= 4; ++threads) {
    INFO("threads " << threads);
    engine::Simulation many = gas(100, threads);
    CHECK(many.threads() == threads);
    for (int s = 0; s < 30; ++s) many.step();
    require_same_run(one, many);
  }
}

TEST_CASE("an avalanche on an open slope runs on 1, 2, 3 and 4 threads to the same bits",
          "[engine][threads]") {
  engine::Simulation one = avalanche(1);
  for (int s = 0; s < 2000; ++s) one.step();
  REQUIRE(one.events().size() > 0);  // the case is about threads during avalanches
  REQUIRE(one.observables().left > 0);
  require_same_on_more_threads(one, avalanche, 2000);
}

TEST_CASE("an avalanche of more than one block of movers runs out on 1, 2, 3 and 4 threads to "
          "the same bits",
          "[engine][threads]") {
  // 75 x 75 = 5 625 particles on a steep open slope: most of them slide at once, so the movers
  // are more than one block of the passes, and those that cross the lower edge leave while the
  // blocks' tasks look at the others.
  const auto slope = [](int threads) {
    engine::Params p = test::active_slope(75, 90);
    p.slope_angle = 60;
    p.cohesion = p.cohesion_noise = 0;
    p.threads = threads;
    return engine::Simulation(p);
  };
  engine::Simulation one = slope(1);
  int most_moving = 0, left_while_many = 0;
  for (int s = 0; s < 400; ++s) {
    const int left_before = one.observables().left;
    one.step();
    const int moving = one.observables().moving;
    most_moving = std::max(most_moving, moving);
    if (moving > engine::kMoverBlock && one.observables().left > left_before) ++left_while_many;
  }
  REQUIRE(most_moving > engine::kMoverBlock);
  REQUIRE(left_while_many > 0);
  require_same_on_more_threads(one, slope, 400);
}

TEST_CASE("a small avalanche on a large slope (the movers' neighbourhood path) runs on 1, 2, "
          "3 and 4 threads to the same bits",
          "[engine][threads]") {
  // 100 x 100 grains that cohesion holds, but for a band across the slope set sliding at the
  // start: about 1 000 movers, fewer than 1/8 of the grains, so the forces take the movers'
  // neighbourhoods (compute_forces_sparse) while the step has workers (N > kMoverBlock).
  const auto slope = [](int threads) {
    engine::Params p = test::active_slope(100, 150);
    p.slope_angle = 60;
    p.cohesion = 1e6;  // no grain outside the band can trigger
    p.threads = threads;
    engine::Particles start = engine::Simulation(p).particles();
    for (int i = 0; i < start.size(); ++i)
      if (start.x[i] >= 40 && start.x[i] < 50) start.status[i] = engine::ParticleStatus::kMoving;
    return engine::Simulation(p, start);
  };
  engine::Simulation one = slope(1);
  int sparse_steps = 0;
  for (int s = 0; s < 300; ++s) {
    one.step();
    const int moving = one.observables().moving;
    sparse_steps += moving > 0 && moving * 8 < one.observables().on_slope ? 1 : 0;
  }
  REQUIRE(sparse_steps > 50);
  require_same_on_more_threads(one, slope, 300);
}
