// VTK frames for ParaView: frames.pvd lists every .vtp with increasing times, and each .vtp holds
// the particles of the frames.xyz frame written at the same step (count, ids, positions, status).
// The files are read with the test's own small XML scanning; tests/app/animate.sh reads them
// again with Python's xml.etree.
#include <catch2/catch.hpp>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "engine/param_table.hpp"
#include "engine/params.hpp"
#include "engine/simulation.hpp"
#include "export/run_writer.hpp"
#include "failing_slope.hpp"
#include "run_fixture.hpp"

using namespace rainslide;
namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  REQUIRE(in);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The whitespace-separated values of the DataArray named `name`.
std::vector<double> data_array(const std::string& xml, const std::string& name) {
  const std::regex open("<DataArray[^>]*Name=\"" + name + "\"[^>]*>");
  std::smatch m;
  REQUIRE(std::regex_search(xml, m, open));
  const auto begin = static_cast<std::size_t>(m.position(0) + m.length(0));
  const auto end = xml.find("</DataArray>", begin);
  REQUIRE(end != std::string::npos);
  std::istringstream words(xml.substr(begin, end - begin));
  std::vector<double> values;
  for (std::string w; words >> w;) values.push_back(std::stod(w));
  return values;
}

struct XyzFrame {
  std::vector<double> id, x, y, moving;
};

// frames.xyz as the test reads it: id (field 1), pos (2, 3), moving (field 13 in the writer's
// Properties order species id pos velo force mass water moving ...).
std::vector<XyzFrame> read_xyz(const fs::path& file) {
  std::ifstream in(file);
  std::vector<XyzFrame> frames;
  std::string line, comment;
  while (std::getline(in, line)) {
    const int n = std::stoi(line);
    std::getline(in, comment);
    REQUIRE(comment.find("Properties=species:S:1:id:I:1:pos:R:3:velo:R:3:force:R:3:mass:R:1:"
                         "water:R:1:moving:I:1") != std::string::npos);
    XyzFrame f;
    for (int k = 0; k < n; ++k) {
      std::getline(in, line);
      std::istringstream words(line);
      std::vector<std::string> fields;
      for (std::string w; words >> w;) fields.push_back(w);
      REQUIRE(fields.size() >= 14);
      f.id.push_back(std::stod(fields[1]));
      f.x.push_back(std::stod(fields[2]));
      f.y.push_back(std::stod(fields[3]));
      f.moving.push_back(std::stod(fields[13]));
    }
    frames.push_back(std::move(f));
  }
  return frames;
}

}  // namespace

TEST_CASE("VTK frames: frames.pvd lists every .vtp with increasing times; each holds its frame's "
          "particles",
          "[export][vtk]") {
  const auto dir = test::scratch_dir("vtk-frames");
  const engine::Params p = test::failing_slope();
  engine::Simulation sim(p);
  exporter::RunWriterConfig config;
  config.scenario = "small";
  config.version = "test";
  config.frame_interval = 1;
  config.event_frame_interval = 0.2;
  config.vtk = true;
  {
    exporter::RunWriter writer(dir, config, sim);
    for (int k = 0; k < 600; ++k) {
      sim.step();
      writer.write_step(sim);
    }
    writer.finish(sim, "completed", "", 0);
  }
  const auto xyz = read_xyz(dir / "frames.xyz");
  REQUIRE(xyz.size() >= 5);

  const std::string pvd = read_text(dir / "frames.pvd");
  CHECK(pvd.find("<VTKFile type=\"Collection\"") != std::string::npos);
  const std::regex dataset("<DataSet timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"");
  std::vector<double> times;
  std::vector<std::string> files;
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), dataset); it != std::sregex_iterator(); ++it) {
    times.push_back(std::stod((*it)[1]));
    files.push_back((*it)[2]);
  }
  REQUIRE(files.size() == xyz.size());
  for (std::size_t k = 1; k < times.size(); ++k) CHECK(times[k] > times[k - 1]);
  bool some_moving = false;
  for (std::size_t k = 0; k < files.size(); ++k) {
    INFO(files[k]);
    const std::string vtp = read_text(dir / files[k]);
    CHECK(vtp.find("<VTKFile type=\"PolyData\"") != std::string::npos);
    std::smatch m;
    REQUIRE(std::regex_search(vtp, m, std::regex("NumberOfPoints=\"([0-9]+)\"")));
    CHECK(std::stoul(m[1]) == xyz[k].id.size());
    CHECK(data_array(vtp, "id") == xyz[k].id);
    CHECK(data_array(vtp, "TIME") == std::vector<double>{times[k]});
    const auto position = data_array(vtp, "position");
    REQUIRE(position.size() == 3 * xyz[k].x.size());
    for (std::size_t i = 0; i < xyz[k].x.size(); ++i) {
      CHECK(position[3 * i] == xyz[k].x[i]);
      CHECK(position[3 * i + 1] == xyz[k].y[i]);
    }
    const auto status = data_array(vtp, "status");
    CHECK(status == xyz[k].moving);
    for (const double s : status) some_moving = some_moving || s == 1;
    for (const char* name : {"velocity", "mass", "water", "saturation", "pore_pressure_ratio",
                             "factor_of_safety", "connectivity", "offsets"})
      CHECK(data_array(vtp, name).size() == (std::string(name) == "velocity" ? 3 : 1) * xyz[k].id.size());
  }
  CHECK(some_moving);  // the frames during events caught particles in motion
}
