// Velocity Verlet (Eqs. 13-14): energy conservation and second-order error in a frictionless gas.
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/rng.hpp"
#include "engine/simulation.hpp"
#include "engine_test_support.hpp"

using namespace rainslide;
using engine::Real;

namespace {

// A 2D Lennard-Jones liquid in a periodic box, everything moving, no gravity, no friction.
engine::Simulation make_gas(Real dt) {
  engine::Params p = test::frictionless_gravity_free();
  p.grid_nx = p.grid_ny = 12;
  p.slope_length = p.slope_width = 12;
  p.downslope = engine::DownslopeBoundary::kPeriodic;
  p.lateral = engine::LateralBoundary::kPeriodic;
  p.mass = 1;
  p.epsilon = 1;
  p.sigma = 0.95;            // slightly compressed lattice: forces from the first step on
  // WCA: cut at the minimum and shifted, so energy and force are continuous at the cutoff
  // (an unshifted cut makes the energy jump whenever a pair crosses it).
  p.cutoff = std::pow(2.0, 1.0 / 6) * p.sigma;
  p.shift_potential = true;
  p.dt = dt;
  p.max_displacement = 1e9;  // no sub-steps: test the integrator at exactly dt
  engine::Particles particles;
  const int n = p.grid_nx * p.grid_ny;
  particles.resize(n);
  engine::Rng rng(7);
  for (int i = 0; i < n; ++i) {
    particles.x[i] = (i / p.grid_ny + 0.5) + 0.05 * (rng.uniform() - 0.5);
    particles.y[i] = (i % p.grid_ny + 0.5) + 0.05 * (rng.uniform() - 0.5);
    particles.vx[i] = rng.uniform() - 0.5;
    particles.vy[i] = rng.uniform() - 0.5;
    particles.dry_mass[i] = 1;
    particles.status[i] = engine::ParticleStatus::kMoving;
  }
  return engine::Simulation(p, particles);
}

Real total_energy(const engine::Simulation& sim) {
  return sim.observables().kinetic_energy + sim.potential_energy();
}

// Largest |E(t) - E(0)| over a run to t = 2.
Real energy_error(Real dt) {
  engine::Simulation sim = make_gas(dt);
  const Real e0 = total_energy(sim);
  Real worst = 0;
  const int steps = static_cast<int>(std::lround(2.0 / dt));
  for (int k = 0; k < steps; ++k) {
    sim.step();
    worst = std::max(worst, std::abs(total_energy(sim) - e0));
  }
  REQUIRE(sim.observables().moving == sim.particles().size());
  return worst;
}

}  // namespace

TEST_CASE("frictionless gravity-free gas conserves energy - Verlet error falls ~4x when dt halves") {
  const Real coarse = energy_error(0.004);
  const Real fine = energy_error(0.002);
  const Real e0 = total_energy(make_gas(0.002));
  INFO("energy " << e0 << ", error at dt 0.004: " << coarse << ", at 0.002: " << fine);
  CHECK(coarse < 1e-3 * std::abs(e0));
  CHECK(coarse / fine > 3.0);
  CHECK(coarse / fine < 5.0);
}

TEST_CASE("the gas keeps its momentum (Newton's third law inside the integrator)") {
  engine::Simulation sim = make_gas(0.002);
  auto momentum = [&] {
    return std::pair{sim.particles().vx.sum(), sim.particles().vy.sum()};
  };
  const auto [px0, py0] = momentum();
  for (int k = 0; k < 500; ++k) sim.step();
  const auto [px, py] = momentum();
  CHECK(px == Approx(px0).margin(1e-10));
  CHECK(py == Approx(py0).margin(1e-10));
}
