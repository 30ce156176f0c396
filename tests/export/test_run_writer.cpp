// The run writer's files read back and compared with the simulation they were written from:
// particles.csv's water state, run.json's reading and units, the extended-XYZ properties.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/params.hpp"
#include "engine/simulation.hpp"
#include "export/csv_table.hpp"
#include "export/run_folder.hpp"
#include "export/run_writer.hpp"
#include "export/xyz.hpp"
#include "run_fixture.hpp"

using namespace rainslide;
namespace fs = std::filesystem;

namespace {

// Sim 1 under a reading on a small slope, rained on for `steps` steps so the soil holds water
// and the pore pressure has begun to rise.
engine::Params small_slope(const char* reading) {
  engine::Params p = engine::preset("sim1", reading);
  p.grid_nx = 10;
  p.grid_ny = 6;
  p.slope_length = 20;
  p.slope_width = 8;
  p.toe = 15;
  return p;
}

void run_steps(engine::Simulation& sim, exporter::RunWriter* writer, int steps) {
  for (int k = 0; k < steps; ++k) {
    sim.step();
    if (writer) writer->write_step(sim);
  }
}

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

// An extended-XYZ frame parsed by the test itself: the comment line's Properties as
// name -> (first field, count), and the particle lines split into fields.
struct XyzFrame {
  std::string comment;
  std::map<std::string, std::pair<std::size_t, std::size_t>> properties;
  std::vector<std::vector<std::string>> lines;
  [[nodiscard]] double real(std::size_t line, const std::string& name, std::size_t k = 0) const {
    return std::stod(lines[line][properties.at(name).first + k]);
  }
};

XyzFrame parse_frame(const std::string& text) {
  XyzFrame f;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  const int count = std::stoi(line);
  std::getline(in, f.comment);
  const auto at = f.comment.find("Properties=");
  REQUIRE(at != std::string::npos);
  const auto end = f.comment.find(' ', at);
  std::istringstream spec(f.comment.substr(at + 11, end - at - 11));
  std::string name, type, n;
  std::size_t field = 0;
  while (std::getline(spec, name, ':') && std::getline(spec, type, ':') &&
         std::getline(spec, n, ':')) {
    f.properties[name] = {field, std::stoul(n)};
    field += std::stoul(n);
  }
  for (int k = 0; k < count; ++k) {
    REQUIRE(std::getline(in, line));
    std::istringstream words(line);
    std::vector<std::string> fields;
    for (std::string w; words >> w;) fields.push_back(w);
    REQUIRE(fields.size() == field);
    f.lines.push_back(fields);
  }
  return f;
}

}  // namespace

TEST_CASE("particles.csv carries each particle's saturation and pore pressure ratio",
          "[export][writer]") {
  const auto dir = test::scratch_dir("writer-particles");
  engine::Simulation sim(small_slope("effective"));
  exporter::RunWriterConfig config;
  config.scenario = "sim1";
  config.version = "test";
  config.until = 5;
  config.reading = "effective";
  exporter::RunWriter writer(dir, config, sim);
  run_steps(sim, &writer, 500);
  writer.finish(sim, "completed", "", 0.1);

  const auto table = exporter::CsvTable::read(dir / "particles.csv");
  CHECK(table.has_column("saturation"));
  CHECK(table.has_column("pore_pressure_ratio"));
  const auto run = exporter::read_run_folder(dir);
  const auto& p = sim.particles();
  REQUIRE(run.particles.size() == static_cast<std::size_t>(p.size()));
  const double capacity = sim.params().water_capacity;
  bool some_pressure = false;
  for (int i = 0; i < p.size(); ++i) {
    INFO("particle " << i);
    const auto& row = run.particles[static_cast<std::size_t>(i)];
    // What was written reads back bit for bit ...
    CHECK(row.saturation == sim.saturation_at(i));
    CHECK(row.pore_pressure_ratio == p.pore_pressure_ratio[i]);
    CHECK(row.water == p.water[i]);
    // ... and is the saturation of the water model: water over what the particle can hold.
    CHECK(row.saturation == Approx(p.water[i] / (capacity * p.dry_mass[i])).epsilon(1e-12));
    CHECK(row.saturation > 0);
    CHECK(row.saturation <= 1);
    CHECK(row.pore_pressure_ratio >= 0);
    CHECK(row.pore_pressure_ratio < sim.params().saturated_pore_pressure_ratio);
    some_pressure = some_pressure || row.pore_pressure_ratio > 0;
  }
  CHECK(some_pressure);
}

TEST_CASE("timeseries.csv reads back bit for bit: the clocks, energy and water of each step",
          "[export][writer]") {
  const auto dir = test::scratch_dir("writer-timeseries");
  engine::Simulation sim(small_slope("effective"));
  exporter::RunWriterConfig config;
  config.scenario = "sim1";
  config.quiet_stride = 1;  // a row every step
  exporter::RunWriter writer(dir, config, sim);
  std::vector<engine::Observables> seen;
  for (int k = 0; k < 150; ++k) {
    sim.step();
    writer.write_step(sim);
    seen.push_back(sim.observables());
  }
  writer.finish(sim, "completed", "", 0);
  const auto run = exporter::read_run_folder(dir);
  REQUIRE(run.timeseries.size() >= seen.size());
  for (const auto& o : seen) {
    const auto row = std::find_if(run.timeseries.begin(), run.timeseries.end(),
                                  [&](const auto& r) { return r.step == o.step; });
    REQUIRE(row != run.timeseries.end());
    INFO("step " << o.step);
    CHECK(row->rain_time == o.rain_time);
    CHECK(row->dynamics_time == o.dynamics_time);
    CHECK(row->kinetic_energy == o.kinetic_energy);
    CHECK(row->total_water == o.total_water);
  }
}

TEST_CASE("run.json names the reading and the units, and reads back", "[export][writer]") {
  SECTION("cgs: the effective reading") {
    const auto dir = test::scratch_dir("writer-json-cgs");
    engine::Simulation sim(small_slope("effective"));
    exporter::RunWriterConfig config;
    config.scenario = "sim1";
    config.reading = "effective";
    exporter::RunWriter writer(dir, config, sim);
    writer.finish(sim, "completed", "", 0);
    const auto json = read_json(dir / "run.json");
    CHECK(json.at("reading") == "effective");
    CHECK(json.at("units_name") == "cgs (cm, g, s)");
    CHECK(json.at("params").at("units") == "cgs");
    const auto run = exporter::read_run_folder(dir);
    REQUIRE(run.info);
    CHECK(run.info->reading == "effective");
    CHECK(run.info->units_name == "cgs (cm, g, s)");
    CHECK(std::get<std::string>(run.info->params.at("units")) == "cgs");
  }
  SECTION("model units: the paper reading, no reading given") {
    const auto dir = test::scratch_dir("writer-json-model");
    engine::Simulation sim(small_slope("paper"));
    exporter::RunWriterConfig config;
    config.scenario = "sim1";
    exporter::RunWriter writer(dir, config, sim);
    writer.finish(sim, "completed", "", 0);
    const auto json = read_json(dir / "run.json");
    CHECK_FALSE(json.contains("reading"));  // nothing to say: left out
    CHECK(json.at("units_name") == "model units");
    CHECK(json.at("params").at("units") == "model");
    const auto run = exporter::read_run_folder(dir);
    REQUIRE(run.info);
    CHECK(run.info->reading.empty());
    CHECK(run.info->units_name == "model units");
  }
}

TEST_CASE("an extended-XYZ frame declares saturation and pore_pressure_ratio and holds them",
          "[export][xyz]") {
  engine::Simulation sim(small_slope("effective"));
  run_steps(sim, nullptr, 500);
  std::ostringstream out;
  exporter::write_xyz_frame(out, sim, "sim1");
  const XyzFrame frame = parse_frame(out.str());
  CHECK(frame.comment.find("units=\"cgs (cm, g, s)\"") != std::string::npos);
  REQUIRE(frame.properties.count("saturation") == 1);
  REQUIRE(frame.properties.count("pore_pressure_ratio") == 1);
  CHECK(frame.properties.at("saturation").second == 1);
  CHECK(frame.properties.at("pore_pressure_ratio").second == 1);
  const auto& p = sim.particles();
  REQUIRE(frame.lines.size() == static_cast<std::size_t>(sim.observables().on_slope));
  for (std::size_t k = 0; k < frame.lines.size(); ++k) {
    const int i = std::stoi(frame.lines[k][frame.properties.at("id").first]);
    INFO("particle " << i);
    CHECK(frame.real(k, "pos", 0) == p.x[i]);
    CHECK(frame.real(k, "water") == p.water[i]);
    CHECK(frame.real(k, "saturation") == sim.saturation_at(i));
    CHECK(frame.real(k, "pore_pressure_ratio") == p.pore_pressure_ratio[i]);
  }

  // Read back as the start of a new run: the pore pressure comes with the water.
  const auto dir = test::scratch_dir("xyz-roundtrip");
  test::write_text(dir / "frames.xyz", out.str());
  const engine::Particles back = exporter::read_last_xyz_frame(dir / "frames.xyz", 1.0);
  REQUIRE(back.size() == static_cast<int>(frame.lines.size()));
  for (int k = 0; k < back.size(); ++k) {
    const int i = std::stoi(frame.lines[static_cast<std::size_t>(k)][1]);
    CHECK(back.x[k] == p.x[i]);
    CHECK(back.dry_mass[k] == p.dry_mass[i]);
    CHECK(back.water[k] == p.water[i]);
    CHECK(back.pore_pressure_ratio[k] == p.pore_pressure_ratio[i]);
  }
  CHECK(back.pore_pressure_ratio.maxCoeff() > 0);
}

TEST_CASE("older and foreign XYZ frames still read: properties by name, defaults for the rest",
          "[export][xyz]") {
  const auto dir = test::scratch_dir("xyz-older");
  SECTION("a frame from before the water model") {
    test::write_text(dir / "old.xyz",
                     "2\nLattice=\"10 0 0 0 5 0 0 0 1\" Properties=species:S:1:id:I:1:pos:R:3:"
                     "velo:R:3:force:R:3:mass:R:1:water:R:1:moving:I:1 Time=1\n"
                     "P 0 1.5 2.5 0 0.1 0 0 0 0 0 0.0002 0.00003 1\n"
                     "P 1 3.5 1.5 0 0 0 0 0 0 0 0.0001 0 0\n");
    const auto back = exporter::read_last_xyz_frame(dir / "old.xyz", 1.0);
    REQUIRE(back.size() == 2);
    CHECK(back.x[0] == 1.5);
    CHECK(back.y[0] == 2.5);
    CHECK(back.vx[0] == 0.1);
    CHECK(back.dry_mass[0] == 0.0002);
    CHECK(back.water[0] == 0.00003);
    CHECK(back.status[0] == engine::ParticleStatus::kMoving);
    CHECK(back.status[1] == engine::ParticleStatus::kResting);
    CHECK(back.pore_pressure_ratio[0] == 0.0);
  }
  SECTION("another tool's order, without mass: the default mass") {
    test::write_text(dir / "other.xyz",
                     "1\nProperties=pos:R:3:species:S:1 Time=0\n4.25 0.75 0 Si\n");
    const auto back = exporter::read_last_xyz_frame(dir / "other.xyz", 0.5);
    REQUIRE(back.size() == 1);
    CHECK(back.x[0] == 4.25);
    CHECK(back.y[0] == 0.75);
    CHECK(back.dry_mass[0] == 0.5);
    CHECK(back.water[0] == 0.0);
  }
  SECTION("a short particle line names the file and the line") {
    test::write_text(dir / "short.xyz",
                     "1\nProperties=species:S:1:pos:R:3:pore_pressure_ratio:R:1\nP 1 2 0\n");
    CHECK_THROWS_WITH(exporter::read_last_xyz_frame(dir / "short.xyz", 1.0),
                      Catch::Contains("short.xyz:3:") && Catch::Contains("4 fields"));
  }
  SECTION("a field that is not a number") {
    test::write_text(dir / "bad.xyz", "1\nProperties=species:S:1:pos:R:3\nP 1 x 0\n");
    CHECK_THROWS_WITH(exporter::read_last_xyz_frame(dir / "bad.xyz", 1.0),
                      Catch::Contains("bad.xyz:3:") && Catch::Contains("'x'"));
  }
}
