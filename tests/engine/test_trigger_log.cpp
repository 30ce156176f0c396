// The trigger log reads as the vector it replaces, and copies of it are values that share only
// what none of them can change.
#include <catch2/catch.hpp>
#include <cstddef>
#include <vector>

#include "engine/simulation.hpp"
#include "engine/trigger_log.hpp"
#include "engine_test_support.hpp"

using namespace rainslide;
using engine::TriggerLog;
using engine::TriggerRecord;

namespace {

// Record k, distinct in every field.
TriggerRecord record(std::size_t k) {
  const double t = static_cast<double>(k);
  return {0.5 * t, 0.25 * t, static_cast<int>(k % 100000), static_cast<std::int64_t>(k / 7),
          t + 0.125, -t};
}

bool same(const TriggerRecord& a, const TriggerRecord& b) {
  return test::same_bits(a.rain_time, b.rain_time) &&
         test::same_bits(a.dynamics_time, b.dynamics_time) && a.particle == b.particle &&
         a.event == b.event && test::same_bits(a.x, b.x) && test::same_bits(a.y, b.y);
}

// Every record of the log against the vector that got the same appends.
void require_reads_as(const TriggerLog& log, const std::vector<TriggerRecord>& vector) {
  REQUIRE(log.size() == vector.size());
  REQUIRE(log.empty() == vector.empty());
  std::size_t differ = 0;
  for (std::size_t k = 0; k < vector.size(); ++k) differ += same(log[k], vector[k]) ? 0 : 1;
  CHECK(differ == 0);
  if (!vector.empty()) {
    CHECK(same(log.front(), vector.front()));
    CHECK(same(log.back(), vector.back()));
  }
}

}  // namespace

TEST_CASE("the trigger log reads as a vector across its chunks", "[engine][triggers]") {
  TriggerLog log;
  std::vector<TriggerRecord> vector;
  require_reads_as(log, vector);
  // Up to three full chunks and a partial fourth, checked at and around every chunk boundary.
  for (std::size_t k = 0; k < 3 * TriggerLog::kChunk + 5; ++k) {
    log.push_back(record(k));
    vector.push_back(record(k));
    const std::size_t in_chunk = vector.size() % TriggerLog::kChunk;
    if (in_chunk <= 1 || in_chunk == TriggerLog::kChunk - 1) require_reads_as(log, vector);
  }
  require_reads_as(log, vector);
  CHECK(log.held_bytes() == vector.size() * sizeof(TriggerRecord));
}

TEST_CASE("copies of the trigger log share only full chunks and stay values",
          "[engine][triggers]") {
  TriggerLog original;
  std::vector<TriggerRecord> expected;
  for (std::size_t k = 0; k < 2 * TriggerLog::kChunk + 100; ++k) {
    original.push_back(record(k));
    expected.push_back(record(k));
  }
  TriggerLog copy = original;  // NOLINT(performance-unnecessary-copy-initialization)
  // What a copy allocates: the 100 records of the last chunk and two pointers, not 16 484
  // records (the vector it replaces allocated all of them).
  CHECK(copy.heap_bytes() < 101 * sizeof(TriggerRecord) + 2 * 16);
  CHECK(original.held_bytes() == expected.size() * sizeof(TriggerRecord));
  // Each appends its own records past the shared part, through the next chunk boundary.
  std::vector<TriggerRecord> expected_copy = expected;
  for (std::size_t k = 0; k < TriggerLog::kChunk; ++k) {
    original.push_back(record(1000000 + k));
    expected.push_back(record(1000000 + k));
    copy.push_back(record(2000000 + k));
    expected_copy.push_back(record(2000000 + k));
  }
  require_reads_as(original, expected);
  require_reads_as(copy, expected_copy);
  // A copy of a copy, then the original dropped: the shared chunks outlive it.
  TriggerLog second = copy;
  original = TriggerLog{};
  require_reads_as(second, expected_copy);
  CHECK(original.empty());
}

TEST_CASE("a copy of a run with many triggers shares their full chunks and steps on alike",
          "[engine][triggers]") {
  // Grains that stop at once (a threshold above any speed they reach in a step) on a slope
  // that cannot hold them trigger again and again: a chunk's worth within a few steps.
  engine::Params p = test::active_slope(40, 80);
  p.cohesion = p.cohesion_noise = 0;
  p.slope_angle = 60;
  p.velocity_threshold = 1e3;
  engine::Simulation sim(p);
  for (int s = 0; s < 20000 && sim.triggers().size() <= TriggerLog::kChunk; ++s) sim.step();
  INFO("step " << sim.observables().step);
  REQUIRE(sim.triggers().size() > TriggerLog::kChunk);
  engine::Simulation copy = sim;  // NOLINT(performance-unnecessary-copy-initialization)
  // The first chunk is the original's own records, not a copy of them; the last is a copy.
  CHECK(&copy.triggers()[0] == &sim.triggers()[0]);
  CHECK(&copy.triggers().back() != &sim.triggers().back());
  CHECK(copy.snapshot_bytes() == sim.snapshot_bytes());
  // Both step on, appending past the shared chunk, to the same records.
  const std::size_t before = sim.triggers().size();
  for (int s = 0; s < 300; ++s) {
    sim.step();
    copy.step();
  }
  REQUIRE(sim.triggers().size() > before);
  REQUIRE(copy.triggers().size() == sim.triggers().size());
  std::size_t differ = 0;
  for (std::size_t k = 0; k < sim.triggers().size(); ++k)
    differ += same(copy.triggers()[k], sim.triggers()[k]) ? 0 : 1;
  CHECK(differ == 0);
}
