// One schema for the run folder: what RunWriter writes, read_run_folder reads back field by
// field (torn last lines included); the fixture's headers are the writer's; versions.
#include <algorithm>
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>
#include <string>

#include "engine/params.hpp"
#include "engine/simulation.hpp"
#include "export/run_folder.hpp"
#include "export/run_schema.hpp"
#include "export/run_writer.hpp"
#include "run_fixture.hpp"

using namespace rainslide;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// A 4 x 4 grid on a slope too steep to hold: particles trigger and move within a few steps.
engine::Params steep_slope() {
  engine::Params p;
  p.grid_nx = p.grid_ny = 4;
  p.slope_length = 8;
  p.slope_width = 6;
  p.slope_angle = 70;
  return p;
}

exporter::RunWriterConfig config() {
  exporter::RunWriterConfig c;
  c.scenario = "steep";
  c.version = "test";
  c.until = 1;
  c.quiet_stride = 1;  // a timeseries row every step
  return c;
}

std::string first_line(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line;
}

// Cuts the last `bytes` characters off a file: its last line loses its '\n' and some text.
void tear(const fs::path& file, std::size_t bytes) {
  const std::string text = test::read_all(file);
  REQUIRE(text.size() > bytes);
  test::write_text(file, text.substr(0, text.size() - bytes));
}

bool noted(const exporter::RunData& run, const std::string& what) {
  return std::any_of(run.notes.begin(), run.notes.end(), [&](const std::string& note) {
    return note.find(what) != std::string::npos && note.find("incomplete") != std::string::npos;
  });
}

}  // namespace

TEST_CASE("a folder written by RunWriter reads back field by field, torn last lines too",
          "[export][schema]") {
  const auto dir = test::scratch_dir("schema-round-trip");
  engine::Simulation sim(steep_slope());
  const engine::RealArray x0 = sim.particles().x, y0 = sim.particles().y;
  std::vector<engine::Observables> steps{sim.observables()};
  {
    exporter::RunWriter writer(dir, config(), sim);
    for (int k = 0; k < 30; ++k) {
      sim.step();
      writer.write_step(sim);
      steps.push_back(sim.observables());
    }
    writer.finish(sim, "completed", "", 0.5);
  }
  REQUIRE(!sim.triggers().empty());
  REQUIRE(!sim.events().empty());
  const auto run = exporter::read_run_folder(dir);
  REQUIRE(run.info);
  CHECK(run.info->schema == exporter::schema::kRunFolderVersion);
  CHECK(run.info->scenario == "steep");
  CHECK(run.info->steps == 30);
  CHECK(run.info->status == "completed");

  REQUIRE(run.timeseries.size() == steps.size());
  for (std::size_t k = 0; k < steps.size(); ++k) {
    CHECK(run.timeseries[k].step == steps[k].step);
    CHECK(run.timeseries[k].rain_time == steps[k].rain_time);
    CHECK(run.timeseries[k].kinetic_energy == steps[k].kinetic_energy);
    CHECK(run.timeseries[k].moving == steps[k].moving);
    CHECK(run.timeseries[k].triggered == steps[k].triggered);
    CHECK(run.timeseries[k].total_water == steps[k].total_water);
  }
  const auto& p = sim.particles();
  REQUIRE(run.particles.size() == static_cast<std::size_t>(p.size()));
  for (int i = 0; i < p.size(); ++i) {
    const auto& r = run.particles[static_cast<std::size_t>(i)];
    CHECK(r.id == i);
    CHECK(r.x0 == x0[i]);
    CHECK(r.y0 == y0[i]);
    CHECK(r.x == p.x[i]);
    CHECK(r.vy == p.vy[i]);
    CHECK(r.mass == p.dry_mass[i]);
    CHECK(r.water == p.water[i]);
    CHECK(r.status == p.status[i]);
    CHECK(r.saturation == sim.saturation_at(i));
    CHECK(r.pore_pressure_ratio == p.pore_pressure_ratio[i]);
  }
  REQUIRE(run.triggers.size() == sim.triggers().size());
  for (std::size_t k = 0; k < run.triggers.size(); ++k) {
    CHECK(run.triggers[k].particle == sim.triggers()[k].particle);
    CHECK(run.triggers[k].event == sim.triggers()[k].event);
    CHECK(run.triggers[k].x == sim.triggers()[k].x);
    CHECK(run.triggers[k].rain_time == sim.triggers()[k].rain_time);
  }
  REQUIRE(run.events.size() == sim.events().size());
  for (std::size_t k = 0; k < run.events.size(); ++k) {
    CHECK(run.events[k].id == sim.events()[k].id);
    CHECK(run.events[k].particles == sim.events()[k].particles);
    CHECK(run.events[k].first_particle == sim.events()[k].first_particle);
    CHECK(run.events[k].peak_kinetic_energy == sim.events()[k].peak_kinetic_energy);
  }

  // Each CSV torn as a kill mid-write leaves it: one row fewer, a note naming the file.
  for (const char* file : {"timeseries.csv", "triggers.csv", "events.csv", "particles.csv"})
    tear(dir / file, 3);
  const auto torn = exporter::read_run_folder(dir);
  CHECK(torn.timeseries.size() == run.timeseries.size() - 1);
  CHECK(torn.triggers.size() == run.triggers.size() - 1);
  CHECK(torn.events.size() == run.events.size() - 1);
  CHECK(torn.particles.size() == run.particles.size() - 1);
  CHECK(torn.timeseries.back().step == run.timeseries[run.timeseries.size() - 2].step);
  for (const char* file : {"timeseries.csv", "triggers.csv", "events.csv", "particles.csv"})
    CHECK(noted(torn, file));
}

TEST_CASE("the fixture's files have the writer's headers", "[export][schema]") {
  const auto written = test::scratch_dir("schema-writer");
  engine::Simulation sim(steep_slope());
  {
    exporter::RunWriter writer(written, config(), sim);
    writer.finish(sim, "completed", "", 0);
  }
  const auto fixture = test::scratch_dir("schema-fixture");
  test::FixtureSpec spec;
  spec.water_columns = true;
  test::write_run_folder(fixture, spec);
  for (const char* file : {"timeseries.csv", "triggers.csv", "events.csv", "particles.csv"}) {
    INFO(file);
    CHECK(first_line(fixture / file) == first_line(written / file));
  }
  // And the writer's are the columns docs/plots.md lists, in its order (spelled out here).
  CHECK(first_line(written / "triggers.csv") == "rain_time,dynamics_time,particle,event,x,y");
  CHECK(first_line(written / "particles.csv") ==
        "id,x0,y0,x,y,vx,vy,mass,water,status,saturation,pore_pressure_ratio");
}

TEST_CASE("a folder without a schema is version 1 and reads; a newer one is refused",
          "[export][schema]") {
  const auto dir = test::scratch_dir("schema-versions");
  test::FixtureSpec spec;
  spec.water_columns = false;  // as a folder from before the water model
  test::write_run_folder(dir / "old", spec);
  const auto old = exporter::read_run_folder(dir / "old");
  REQUIRE(old.info);
  CHECK(old.info->schema == 1);
  CHECK(old.timeseries.size() == 220);

  spec.schema = exporter::schema::kRunFolderVersion;
  test::write_run_folder(dir / "this", spec);
  CHECK(exporter::read_run_folder(dir / "this").info->schema ==
        exporter::schema::kRunFolderVersion);

  spec.schema = exporter::schema::kRunFolderVersion + 1;
  test::write_run_folder(dir / "newer", spec);
  const std::string newer = std::to_string(spec.schema);
  CHECK_THROWS_WITH(
      exporter::read_run_folder(dir / "newer"),
      Contains("run.json: run folder schema " + newer) &&
          Contains("reads schemas 1 to " + std::to_string(exporter::schema::kRunFolderVersion)));

  test::write_text(dir / "this" / "run.json", "{\"schema\": \"two\"}\n");
  CHECK_THROWS_WITH(exporter::read_run_folder(dir / "this"),
                    Contains("field 'schema': expected a version number >= 1, not \"two\""));
  test::write_text(dir / "this" / "run.json", "{\"schema\": 0}\n");
  CHECK_THROWS_WITH(exporter::read_run_folder(dir / "this"), Contains("field 'schema'"));
}
