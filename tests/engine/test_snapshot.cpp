// A copy of a Simulation is an exact snapshot: copy and original step on bit for bit alike, and
// taking the copy leaves the original as a never-copied run.
#include <catch2/catch.hpp>
#include <cstring>
#include <type_traits>

#include "engine/simulation.hpp"
#include "engine_test_support.hpp"

using namespace rainslide;
using test::same_bits;

namespace {

template <class T>
bool same_value(const T& a, const T& b) {
  if constexpr (std::is_floating_point_v<T>) return std::memcmp(&a, &b, sizeof(T)) == 0;
  else return a == b;
}

// Every particle array, the surface fields, every observable, every event and trigger field.
void require_identical(const engine::Simulation& a, const engine::Simulation& b) {
  const auto &p = a.particles(), &q = b.particles();
  CHECK(same_bits(p.x, q.x));
  CHECK(same_bits(p.y, q.y));
  CHECK(same_bits(p.vx, q.vx));
  CHECK(same_bits(p.vy, q.vy));
  CHECK(same_bits(p.fx, q.fx));
  CHECK(same_bits(p.fy, q.fy));
  CHECK(same_bits(p.dry_mass, q.dry_mass));
  CHECK(same_bits(p.water, q.water));
  CHECK(same_bits(p.pore_pressure_ratio, q.pore_pressure_ratio));
  CHECK(same_bits(p.last_event, q.last_event));
  CHECK((p.status == q.status).all());
  CHECK(same_bits(a.surface().cohesion, b.surface().cohesion));
  CHECK(same_bits(a.surface().friction_factor, b.surface().friction_factor));
  const auto &o = a.observables(), &u = b.observables();
  CHECK(same_value(o.step, u.step));
  CHECK(same_value(o.rain_time, u.rain_time));
  CHECK(same_value(o.dynamics_time, u.dynamics_time));
  CHECK(same_value(o.kinetic_energy, u.kinetic_energy));
  CHECK(same_value(o.moving, u.moving));
  CHECK(same_value(o.triggered, u.triggered));
  CHECK(same_value(o.left, u.left));
  CHECK(same_value(o.on_slope, u.on_slope));
  CHECK(same_value(o.mean_speed_moving, u.mean_speed_moving));
  CHECK(same_value(o.total_water, u.total_water));
  CHECK(same_value(o.runoff, u.runoff));
  CHECK(same_value(o.rain_intensity, u.rain_intensity));
  CHECK(same_value(o.wetting, u.wetting));
  CHECK(same_value(o.substeps, u.substeps));
  CHECK(same_value(o.closest_approach, u.closest_approach));
  CHECK(same_value(o.events, u.events));
  REQUIRE(a.events().size() == b.events().size());
  for (std::size_t k = 0; k < a.events().size(); ++k) {
    const auto &e = a.events()[k], &f = b.events()[k];
    CHECK(same_value(e.id, f.id));
    CHECK(same_value(e.trigger_time, f.trigger_time));
    CHECK(same_value(e.start_dynamics_time, f.start_dynamics_time));
    CHECK(same_value(e.end_dynamics_time, f.end_dynamics_time));
    CHECK(same_value(e.duration, f.duration));
    CHECK(same_value(e.particles, f.particles));
    CHECK(same_value(e.left, f.left));
    CHECK(same_value(e.peak_kinetic_energy, f.peak_kinetic_energy));
    CHECK(same_value(e.kinetic_energy_integral, f.kinetic_energy_integral));
    CHECK(same_value(e.first_particle, f.first_particle));
    CHECK(same_value(e.first_x, f.first_x));
    CHECK(same_value(e.first_y, f.first_y));
  }
  REQUIRE(a.triggers().size() == b.triggers().size());
  for (std::size_t k = 0; k < a.triggers().size(); ++k) {
    const auto &t = a.triggers()[k], &v = b.triggers()[k];
    CHECK(same_value(t.rain_time, v.rain_time));
    CHECK(same_value(t.dynamics_time, v.dynamics_time));
    CHECK(same_value(t.particle, v.particle));
    CHECK(same_value(t.event, v.event));
    CHECK(same_value(t.x, v.x));
    CHECK(same_value(t.y, v.y));
  }
}

// Runs to a step where particles move (so the movers, the Verlet list and the rest forces are
// all in use), copies there, then steps original, copy and a never-copied run in lockstep.
void check_copy(const engine::Params& params, int max_steps, int after) {
  engine::Simulation original(params), untouched(params);
  int k = 0;
  while (k < max_steps && original.observables().moving == 0) {
    original.step();
    untouched.step();
    ++k;
  }
  for (int s = 0; s < 5; ++s, ++k) {  // a few steps into the motion
    original.step();
    untouched.step();
  }
  INFO("copied at step " << k << " with " << original.observables().moving << " moving");
  engine::Simulation copy = original;  // NOLINT(performance-unnecessary-copy-initialization)
  require_identical(copy, original);
  std::int64_t triggers_before = static_cast<std::int64_t>(original.triggers().size());
  for (int s = 0; s < after; ++s) {
    original.step();
    copy.step();
    untouched.step();
  }
  require_identical(copy, original);
  require_identical(original, untouched);
  // Something happened after the copy, or the lockstep proves little.
  CHECK(static_cast<std::int64_t>(original.triggers().size()) > triggers_before);
}

}  // namespace

TEST_CASE("a copy steps on bit for bit as the original, which the copy leaves unchanged") {
  SECTION("an active slope, copied mid-avalanche") { check_copy(test::active_slope(16, 40), 3000, 800); }
  SECTION("the default preset, small") {
    engine::Params p = engine::preset("default");
    p.grid_nx = p.grid_ny = 12;
    p.slope_length = 30;
    p.slope_width = 12;
    p.slope_angle = 40;
    p.rain_rate = 0.3;
    check_copy(p, 6000, 800);
  }
  SECTION("sim3 (the 2-1 potential), small") {
    engine::Params p = engine::preset("sim3");
    p.grid_nx = p.grid_ny = 12;
    p.slope_length = 30;
    p.slope_width = 12;
    p.slope_angle = 40;
    p.rain_rate = 0.3;
    check_copy(p, 6000, 800);
  }
}

TEST_CASE("snapshot_bytes counts the particle arrays and grows with N") {
  engine::Params small = test::active_slope(10, 20), large = test::active_slope(20, 40);
  const engine::Simulation a(small), b(large);
  // 11 per-particle arrays of 8 bytes (status is smaller: at least 8 * 10 of them), and more.
  CHECK(a.snapshot_bytes() >= 100u * (10 * 8));
  CHECK(b.snapshot_bytes() > 3 * a.snapshot_bytes());
  CHECK(b.snapshot_bytes() < 5 * a.snapshot_bytes() + sizeof(engine::Simulation));
}
