// What a run folder keeps through faults: a full disk, bytes that are not UTF-8, a torn last
// line (a crash or a kill mid-write). Folders are written by RunWriter and read back.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <memory>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/params.hpp"
#include "engine/simulation.hpp"
#include "export/csv_table.hpp"
#include "export/folder_lock.hpp"
#include "export/run_folder.hpp"
#include "export/run_writer.hpp"
#include "export/xyz.hpp"
#include "run_fixture.hpp"

using namespace rainslide;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

engine::Params tiny_slope() {
  engine::Params p;
  p.grid_nx = p.grid_ny = 4;
  return p;
}

exporter::RunWriterConfig config() {
  exporter::RunWriterConfig c;
  c.scenario = "sim1";
  c.version = "test";
  c.until = 1;
  c.quiet_stride = 1;
  return c;
}

std::string read_all(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Cuts `bytes` off the end of a file: the last line loses its '\n' and some characters.
void tear(const fs::path& file, std::size_t bytes) {
  const std::string text = read_all(file);
  REQUIRE(text.size() > bytes);
  test::write_text(file, text.substr(0, text.size() - bytes));
}

std::size_t count_lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

}  // namespace

TEST_CASE("a file of the folder on a full device is an OutputError naming it", "[export][faults]") {
  for (const char* name : {"timeseries.csv", "events.csv", "triggers.csv"}) {
    INFO(name);
    const auto dir = test::scratch_dir(std::string("full-") + name);
    fs::create_symlink("/dev/full", dir / name);
    engine::Simulation sim(tiny_slope());
    CHECK_THROWS_AS(exporter::RunWriter(dir, config(), sim), exporter::OutputError);
    CHECK_THROWS_WITH(exporter::RunWriter(dir, config(), sim),
                      Contains((dir / name).string()) && Contains("No space left on device"));
  }
}

TEST_CASE("run.json and particles.csv are replaced whole: a failed write keeps the old version",
          "[export][faults]") {
  const auto dir = test::scratch_dir("full-json");
  engine::Simulation sim(tiny_slope());
  exporter::RunWriter writer(dir, config(), sim);
  const std::string before = read_all(dir / "run.json");
  REQUIRE(nlohmann::json::parse(before)["status"] == "running");
  fs::create_symlink("/dev/full", dir / "run.json.tmp");
  sim.step();
  writer.write_step(sim);
  CHECK_THROWS_WITH(writer.finish(sim, "completed", "", 0),
                    Contains("run.json.tmp") && Contains("keeps its previous version"));
  CHECK(read_all(dir / "run.json") == before);  // still the whole old file
  CHECK_FALSE(fs::exists(fs::symlink_status(dir / "run.json.tmp")));
  // particles.csv was renamed into place before run.json failed: complete, one row a particle.
  const auto particles = exporter::CsvTable::read(dir / "particles.csv");
  CHECK(particles.rows() == 16);
  CHECK(particles.warnings().empty());
}

TEST_CASE("run.json holds valid UTF-8 whatever bytes a message carries", "[export][faults]") {
  const auto dir = test::scratch_dir("utf8-json");
  engine::Simulation sim(tiny_slope());
  exporter::RunWriterConfig c = config();
  c.scenario = "scen\xff" "ario.lua";
  exporter::RunWriter writer(dir, c, sim);
  writer.finish(sim, "script_error", "x.lua:1: bad bytes \xff\xfe here", 0);
  const auto json = nlohmann::json::parse(read_all(dir / "run.json"));  // throws if invalid
  CHECK(json["message"] == "x.lua:1: bad bytes \xef\xbf\xbd\xef\xbf\xbd here");  // U+FFFD each
  CHECK(json["scenario"] == "scen\xef\xbf\xbd" "ario.lua");
  CHECK(exporter::read_run_folder(dir).info->status == "script_error");
}

TEST_CASE("a torn last line is dropped with a warning, every row before it read",
          "[export][faults]") {
  const auto dir = test::scratch_dir("torn");
  engine::Simulation sim(tiny_slope());
  exporter::RunWriter writer(dir, config(), sim);
  for (int k = 0; k < 20; ++k) {
    sim.step();
    writer.write_step(sim);
  }
  writer.finish(sim, "completed", "", 0);
  const std::size_t rows = count_lines(read_all(dir / "timeseries.csv")) - 1;  // minus header
  REQUIRE(rows == 21);  // row 0 and one per step (quiet_stride 1)
  tear(dir / "timeseries.csv", 7);
  const auto run = exporter::read_run_folder(dir);
  CHECK(run.timeseries.size() == rows - 1);
  CHECK(run.timeseries.back().step == 19);
  bool warned = false;
  for (const auto& note : run.notes)
    warned = warned || (note.find("timeseries.csv:22:") != std::string::npos &&
                        note.find("incomplete") != std::string::npos);
  CHECK(warned);
  // A torn line in the middle is not a crash's trace: still an error naming the line.
  std::string text = read_all(dir / "timeseries.csv");
  text.insert(text.find('\n', text.find('\n') + 1), ",1");
  test::write_text(dir / "timeseries.csv", text);
  CHECK_THROWS_WITH(exporter::read_run_folder(dir), Contains("timeseries.csv:2:"));
}

TEST_CASE("a frames.xyz cut mid-frame (--from) starts from the whole frame before", "[export][faults]") {
  const auto dir = test::scratch_dir("torn-xyz");
  const std::string frame1 = "2\nProperties=species:S:1:pos:R:3\nP 1.5 2.5 0\nP 3.5 1.5 0\n";
  const std::string frame2 = "2\nProperties=species:S:1:pos:R:3\nP 7.5 2.5 0\nP 9.5 1.5 0\n";
  test::write_text(dir / "whole.xyz", frame1 + frame2);
  CHECK(exporter::read_last_xyz_frame(dir / "whole.xyz", 1.0).x[0] == 7.5);
  // Cut inside the second frame's last line, then after its first line, then after its count.
  for (const std::size_t keep : {frame2.size() - 3, frame2.size() - 12, std::size_t{2}}) {
    INFO("second frame cut to " << keep << " bytes");
    test::write_text(dir / "torn.xyz", frame1 + frame2.substr(0, keep));
    std::vector<std::string> warnings;
    const auto back = exporter::read_last_xyz_frame(dir / "torn.xyz", 1.0, &warnings);
    REQUIRE(back.size() == 2);
    CHECK(back.x[0] == 1.5);
    REQUIRE(warnings.size() == 1);
    CHECK_THAT(warnings[0], Contains("torn.xyz:") && Contains("the last frame is incomplete"));
  }
  // Without a whole frame before it, a cut frame is an error.
  test::write_text(dir / "only.xyz", frame1.substr(0, frame1.size() - 3));
  CHECK_THROWS_WITH(exporter::read_last_xyz_frame(dir / "only.xyz", 1.0),
                    Contains("only.xyz:4: frame ends early"));
}

TEST_CASE("a run folder has one writer at a time; a finished run lets it go", "[export][faults]") {
  const auto dir = test::scratch_dir("lock");
  engine::Simulation sim(tiny_slope());
  auto first = std::make_unique<exporter::RunWriter>(dir, config(), sim);
  const std::string pid = std::to_string(::getpid());
  CHECK_THROWS_WITH(exporter::RunWriter(dir, config(), sim),
                    Contains("is in use by another run (pid " + pid + ")"));
  CHECK(nlohmann::json::parse(read_all(dir / "run.json"))["status"] == "running");  // untouched
  first->finish(sim, "completed", "", 0);
  CHECK_NOTHROW(exporter::RunWriter(dir, config(), sim));  // and its own end releases it too
  first.reset();
  exporter::FolderLock lock(dir);
  CHECK(lock.held());
}

TEST_CASE("an empty run.json (left by a writer that truncated it first) is a note, not a refusal",
          "[export][faults]") {
  const auto dir = test::scratch_dir("empty-json");
  engine::Simulation sim(tiny_slope());
  {
    exporter::RunWriter writer(dir, config(), sim);
    writer.finish(sim, "completed", "", 0);
  }
  test::write_text(dir / "run.json", "");
  const auto run = exporter::read_run_folder(dir);
  CHECK_FALSE(run.info.has_value());
  CHECK(run.particles.size() == 16);
  CHECK(std::any_of(run.notes.begin(), run.notes.end(), [](const std::string& note) {
    return note.find("run.json") != std::string::npos && note.find("is empty") != std::string::npos;
  }));
  test::write_text(dir / "run.json", "{\"status\": ");  // torn JSON is still an error
  CHECK_THROWS_WITH(exporter::read_run_folder(dir), Contains("run.json"));
}
