// Reading run folders: values, optional files, and errors that name the file and line.
#include <catch2/catch.hpp>

#include "export/csv_table.hpp"
#include "export/run_folder.hpp"
#include "run_fixture.hpp"

using namespace rainslide;
using rainslide::test::write_text;

TEST_CASE("a hand-made run folder reads back field by field", "[export][reader]") {
  const auto dir = test::scratch_dir("reader-basic");
  const auto counts = test::write_run_folder(dir);
  const auto run = exporter::read_run_folder(dir);

  REQUIRE(run.info.has_value());
  CHECK(run.scenario() == "fixture");
  CHECK(run.seed() == 7);
  CHECK(run.version() == "0.1.0-test");
  CHECK(run.info->until == 300.0);
  CHECK(run.info->steps == 30000);
  CHECK(std::get<double>(run.info->params.at("slope_angle")) == 45.0);
  CHECK(std::get<bool>(run.info->params.at("time_scale_separation")) == true);
  CHECK(std::get<std::string>(run.info->params.at("rain_mode")) == "multiplicative");

  CHECK(run.timeseries.size() == static_cast<std::size_t>(counts.timeseries_rows));
  CHECK(run.triggers.size() == static_cast<std::size_t>(counts.triggers));
  CHECK(run.events.size() == static_cast<std::size_t>(counts.events));
  CHECK(run.particles.size() == static_cast<std::size_t>(counts.particles));
  CHECK_FALSE(run.has_trigger_vs_slope);
  CHECK(run.notes.empty());

  // First timeseries row as written: step 1, rain 0.01, KE 0, 1e-6 water.
  CHECK(run.timeseries[0].step == 1);
  CHECK(run.timeseries[0].rain_time == Approx(0.01));
  CHECK(run.timeseries[0].kinetic_energy == 0.0);
  CHECK(run.timeseries[0].total_water == 1e-6);
  CHECK(run.timeseries[0].rain_intensity == 1.0);
  // Particle 0 left (id % 5 == 0), 3 is moving, 1 resting.
  CHECK(run.particles[0].status == engine::ParticleStatus::kLeft);
  CHECK(run.particles[3].status == engine::ParticleStatus::kMoving);
  CHECK(run.particles[1].status == engine::ParticleStatus::kResting);
  CHECK(run.particles[1].x0 == 0.5);
  CHECK(run.particles[1].y0 == 1.5);
  CHECK(run.particles[1].mass == 1e-4);
  // Event of size 40 is the last one.
  CHECK(run.events.back().particles == 40);
  CHECK(run.events.back().end_dynamics_time == Approx(10.0 * run.events.back().id + 1));
  CHECK(run.triggers[1].particle == 1);
}

TEST_CASE("missing files are notes - not errors - no known file at all is an error",
          "[export][reader]") {
  const auto dir = test::scratch_dir("reader-partial");
  write_text(dir / "particles.csv", "id,x0,y0,x,y,vx,vy,mass,water,status\n0,0.5,0.5,1,1,0,0,1e-4,0,resting\n");
  const auto run = exporter::read_run_folder(dir);
  CHECK(run.has_particles);
  CHECK_FALSE(run.has_timeseries);
  CHECK_FALSE(run.info.has_value());
  CHECK(run.scenario() == dir.filename().string());
  CHECK(run.notes.size() == 4);  // run.json, timeseries, events, triggers

  const auto empty = test::scratch_dir("reader-empty");
  CHECK_THROWS_WITH(exporter::read_run_folder(empty), Catch::Contains("not a run folder"));
  CHECK_THROWS_WITH(exporter::read_run_folder(empty / "nope"), Catch::Contains("not a directory"));
}

TEST_CASE("a malformed row names the file and the line", "[export][reader]") {
  const auto dir = test::scratch_dir("reader-malformed");
  test::write_run_folder(dir);
  const std::string header =
      "id,trigger_time,start_dynamics_time,end_dynamics_time,duration,particles,left,"
      "peak_kinetic_energy,kinetic_energy_integral,first_particle,first_x,first_y\n";
  const std::string good = "0,1,1,2,1,3,0,1e-4,1e-5,3,1,2\n";

  SECTION("a field that is not a number") {
    write_text(dir / "events.csv", header + good + "1,2,2,3,abc,3,0,1e-4,1e-5,3,1,2\n");
    CHECK_THROWS_WITH(exporter::read_run_folder(dir),
                      Catch::Contains("events.csv:3:") && Catch::Contains("'duration'") &&
                          Catch::Contains("'abc'"));
  }
  SECTION("a row with too few fields") {
    write_text(dir / "events.csv", header + good + good + "2,3,3\n");
    CHECK_THROWS_WITH(exporter::read_run_folder(dir),
                      Catch::Contains("events.csv:4:") && Catch::Contains("3 fields"));
  }
  SECTION("a non-integer where an integer belongs") {
    write_text(dir / "events.csv", header + "0,1,1,2,1,3.5,0,1e-4,1e-5,3,1,2\n");
    CHECK_THROWS_WITH(exporter::read_run_folder(dir),
                      Catch::Contains("events.csv:2:") && Catch::Contains("'particles'"));
  }
  SECTION("an unknown particle status") {
    write_text(dir / "particles.csv",
               "id,x0,y0,x,y,vx,vy,mass,water,status\n0,0,0,0,0,0,0,1,0,resting\n"
               "1,0,0,0,0,0,0,1,0,flying\n");
    CHECK_THROWS_WITH(exporter::read_run_folder(dir),
                      Catch::Contains("particles.csv:3:") && Catch::Contains("flying"));
  }
  SECTION("a missing column") {
    write_text(dir / "triggers.csv", "rain_time,dynamics_time,particle,event,x\n1,1,0,0,1\n");
    CHECK_THROWS_WITH(exporter::read_run_folder(dir),
                      Catch::Contains("triggers.csv:1:") && Catch::Contains("'y'"));
  }
  SECTION("broken JSON") {
    write_text(dir / "run.json", "{\"scenario\": \"x\",\n \"seed\": }\n");
    CHECK_THROWS_WITH(exporter::read_run_folder(dir),
                      Catch::Contains("run.json") && Catch::Contains("line 2"));
  }
}

TEST_CASE("CSV details: CRLF - blank lines - extra columns - nan - leading plus", "[export][reader]") {
  const auto t = exporter::CsvTable::parse("a,b,extra\r\n1,+2.5,x\r\n\r\n-3, nan ,y\r\n", "t.csv");
  REQUIRE(t.rows() == 2);
  CHECK(t.real(0, t.column("b")) == 2.5);
  CHECK(t.integer(1, t.column("a")) == -3);
  CHECK(std::isnan(t.real(1, t.column("b"))));
  CHECK(t.line_of(1) == 4);
  CHECK_THROWS_WITH(t.column("c"), Catch::Contains("t.csv:1: missing column 'c'"));
  CHECK_THROWS_WITH(exporter::CsvTable::parse("", "e.csv"), Catch::Contains("e.csv:1:"));
  CHECK_THROWS_WITH(exporter::CsvTable::parse("a,a\n1,2\n", "d.csv"), Catch::Contains("duplicated"));
}

TEST_CASE("trigger_vs_slope.csv is read when present", "[export][reader]") {
  const auto dir = test::scratch_dir("reader-tvs");
  test::FixtureSpec spec;
  spec.trigger_vs_slope = true;
  test::write_run_folder(dir, spec);
  const auto run = exporter::read_run_folder(dir);
  REQUIRE(run.has_trigger_vs_slope);
  REQUIRE(run.trigger_vs_slope.size() == 5);
  CHECK(run.trigger_vs_slope[0].slope_angle == 50.0);
  CHECK(run.trigger_vs_slope[2].trigger_time == 20.25);
  CHECK(std::isnan(run.trigger_vs_slope[3].predicted));
}

TEST_CASE("the water model's columns read back; a folder without them reads as NaN",
          "[export][reader]") {
  const auto dir = test::scratch_dir("reader-water");
  test::FixtureSpec spec;
  spec.water_columns = true;
  spec.units = "cgs";
  spec.reading = "effective";
  const auto c = test::write_run_folder(dir, spec);
  const auto run = exporter::read_run_folder(dir);
  REQUIRE(run.info);
  CHECK(run.info->reading == "effective");
  CHECK(run.info->units_name.empty());  // the fixture's run.json has none
  REQUIRE(run.timeseries.size() == c.saturation.size());
  for (std::size_t r = 0; r < run.timeseries.size(); ++r) {
    INFO("row " << r);
    CHECK(run.timeseries[r].mean_saturation == c.saturation[r]);
    CHECK(run.timeseries[r].max_pore_pressure_ratio == c.max_ru[r]);
    CHECK(run.timeseries[r].min_factor_of_safety == c.min_fs[r]);
    CHECK(run.timeseries[r].below_one == c.below_one[r]);
    CHECK(run.timeseries[r].runoff == c.runoff[r]);
  }
  REQUIRE(run.particles.size() == c.particle_saturation.size());
  for (std::size_t i = 0; i < run.particles.size(); ++i) {
    CHECK(run.particles[i].saturation == c.particle_saturation[i]);
    CHECK(run.particles[i].pore_pressure_ratio == c.particle_ru[i]);
  }

  const auto old_dir = test::scratch_dir("reader-water-old");
  test::write_run_folder(old_dir);  // the columns of a folder from before the water model
  const auto old = exporter::read_run_folder(old_dir);
  REQUIRE_FALSE(old.particles.empty());
  CHECK(std::isnan(old.particles[0].saturation));
  CHECK(std::isnan(old.particles[0].pore_pressure_ratio));
  CHECK(std::isnan(old.timeseries[0].mean_saturation));
  CHECK(old.timeseries[0].below_one == -1);
  CHECK(old.info->reading.empty());
}

TEST_CASE("a run.json number past a double is an error naming the file, not a crash",
          "[export][reader]") {
  // Found by fuzzing (fuzz/corpus/run_folder/finding-json-number-overflow.txt): the JSON
  // library throws out_of_range, not parse_error, for 1e502, and it escaped unnamed.
  const auto dir = test::scratch_dir("reader-json-overflow");
  test::write_run_folder(dir);
  test::write_text(dir / "run.json", "{\"until\": 790331013e50280421832}\n");
  CHECK_THROWS_WITH(exporter::read_run_folder(dir),
                    Catch::Contains("run.json: ") && Catch::Contains("number overflow"));
}

TEST_CASE("a run.json integer field holding a float, a negative or a huge number is refused by name",
          "[export][reader]") {
  // Found by fuzzing: "seed": 7.77778e+117 reached nlohmann's get<unsigned long>(), a float to
  // integer conversion out of range (undefined behaviour, caught by UBSan).
  const auto dir = test::scratch_dir("reader-json-integer");
  test::write_run_folder(dir);
  const std::pair<const char*, const char*> cases[] = {
      {"{\"seed\": 7.77778e+117}", "field 'seed': expected an integer in [0, 18446744073709551615], not 7.77778e+117"},
      {"{\"seed\": -1}", "field 'seed': expected an integer"},
      {"{\"seed\": 2.5}", "field 'seed': expected an integer"},
      {"{\"steps\": 1e300}", "field 'steps': expected an integer in [-9223372036854775808, 9223372036854775807]"},
      {"{\"steps\": 18446744073709551615}", "field 'steps': expected an integer"},
  };
  for (const auto& [json, message] : cases) {
    INFO(json);
    test::write_text(dir / "run.json", std::string(json) + "\n");
    CHECK_THROWS_WITH(exporter::read_run_folder(dir),
                      Catch::Contains("run.json: ") && Catch::Contains(message));
  }
  // The largest seed there is still reads.
  test::write_text(dir / "run.json", "{\"seed\": 18446744073709551615, \"steps\": -3}\n");
  const auto run = exporter::read_run_folder(dir);
  REQUIRE(run.info);
  CHECK(run.info->seed == 18446744073709551615ULL);
  CHECK(run.info->steps == -3);
}
