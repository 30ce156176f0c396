// Same parameters and seed: bit-identical events and final state; another seed: different.
#include <catch2/catch.hpp>
#include <cstring>

#include "engine/simulation.hpp"
#include "engine_test_support.hpp"

using namespace rainslide;
using test::same_bits;

namespace {

engine::Simulation run(std::uint64_t seed) {
  engine::Params p = test::active_slope(16, 40);
  p.seed = seed;
  engine::Simulation sim(p);
  for (int s = 0; s < 3000; ++s) sim.step();
  return sim;
}

}  // namespace

TEST_CASE("the same seed gives bit-identical catalogs and final states") {
  const engine::Simulation a = run(11), b = run(11);
  REQUIRE(a.events().size() > 0);
  REQUIRE(a.events().size() == b.events().size());
  for (std::size_t k = 0; k < a.events().size(); ++k) {
    const auto& e = a.events()[k];
    const auto& f = b.events()[k];
    CHECK(std::memcmp(&e.trigger_time, &f.trigger_time, sizeof(double)) == 0);
    CHECK(std::memcmp(&e.peak_kinetic_energy, &f.peak_kinetic_energy, sizeof(double)) == 0);
    CHECK(e.particles == f.particles);
    CHECK(e.first_particle == f.first_particle);
  }
  CHECK(a.triggers().size() == b.triggers().size());
  for (auto member : {&engine::Particles::x, &engine::Particles::y, &engine::Particles::vx,
                      &engine::Particles::vy, &engine::Particles::water})
    CHECK(same_bits(a.particles().*member, b.particles().*member));
}

TEST_CASE("another seed gives another run") {
  const engine::Simulation a = run(11), b = run(12);
  CHECK_FALSE(same_bits(a.particles().water, b.particles().water));
  CHECK_FALSE(same_bits(a.particles().x, b.particles().x));
}
