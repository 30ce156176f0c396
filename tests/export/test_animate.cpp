// Animations: frames on the dynamics clock during events (RunWriter), frames.xyz streamed back
// (XyzFrameReader), NAME.dat one block a frame, and the GIF gnuplot renders from NAME.gp, whose
// blocks the test walks itself (GIF89a, the NETSCAPE2.0 loop, one image descriptor a frame).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "engine/param_table.hpp"
#include "engine/params.hpp"
#include "engine/simulation.hpp"
#include "export/animate.hpp"
#include "export/gnuplot_process.hpp"
#include "export/run_writer.hpp"
#include "export/xyz.hpp"
#include "failing_slope.hpp"
#include "run_fixture.hpp"

using namespace rainslide;
namespace fs = std::filesystem;

namespace {


// Runs the failing slope for `steps` steps into `dir` with the given frame settings.
void write_run(const fs::path& dir, double frames, double during_events, int steps,
               bool vtk = false) {
  engine::Simulation sim(test::failing_slope());
  exporter::RunWriterConfig config;
  config.scenario = "small";
  config.version = "test";
  config.until = steps * sim.params().dt;
  config.quiet_stride = 1;
  config.frame_interval = frames;
  config.event_frame_interval = during_events;
  config.vtk = vtk;
  exporter::RunWriter writer(dir, config, sim);
  for (int k = 0; k < steps; ++k) {
    sim.step();
    writer.write_step(sim);
  }
  writer.finish(sim, "completed", "", 0);
}

// A frame as the test reads frames.xyz itself: Time= and rain_time= of the comment line, and
// each particle line's id, x and y (the writer's Properties begin species:S:1:id:I:1:pos:R:3).
struct Frame {
  double time = 0, rain_time = 0;
  std::vector<long> ids;
  std::vector<double> x, y;
};

double key_value(const std::string& comment, const std::string& key) {
  const auto at = comment.find(" " + key + "=");
  REQUIRE(at != std::string::npos);
  return std::stod(comment.substr(at + key.size() + 2));
}

std::vector<Frame> read_frames(const fs::path& file) {
  std::ifstream in(file);
  REQUIRE(in);
  std::vector<Frame> frames;
  std::string line;
  while (std::getline(in, line)) {
    const int n = std::stoi(line);
    std::string comment;
    REQUIRE(std::getline(in, comment));
    REQUIRE(comment.find("Properties=species:S:1:id:I:1:pos:R:3") != std::string::npos);
    Frame f;
    f.time = key_value(comment, "Time");
    f.rain_time = key_value(comment, "rain_time");
    for (int k = 0; k < n; ++k) {
      REQUIRE(std::getline(in, line));
      std::istringstream words(line);
      std::string species;
      long id = 0;
      double x = 0, y = 0;
      words >> species >> id >> x >> y;
      f.ids.push_back(id);
      f.x.push_back(x);
      f.y.push_back(y);
    }
    frames.push_back(std::move(f));
  }
  return frames;
}

struct Event {
  double start = 0, end = 0;  // [time] dynamics clock
};

// events.csv's start and end on the dynamics clock (columns 3 and 4 of its schema).
std::vector<Event> read_events(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  REQUIRE(line.rfind("id,trigger_time,start_dynamics_time,end_dynamics_time,", 0) == 0);
  std::vector<Event> events;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string id, trigger, start, end;
    std::getline(row, id, ',');
    std::getline(row, trigger, ',');
    std::getline(row, start, ',');
    std::getline(row, end, ',');
    events.push_back({std::stod(start), std::stod(end)});
  }
  return events;
}

// What the test finds walking a GIF's blocks (GIF89a spec), independent of gnuplot and libgd.
struct GifBlocks {
  bool gif89a = false;
  bool netscape_loop = false;  // the application extension NETSCAPE2.0 (animation looping)
  int images = 0;              // image descriptors: one a frame
  int width = 0, height = 0;
  bool trailer = false;
};

GifBlocks walk_gif(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  GifBlocks g;
  REQUIRE(b.size() > 13);
  const auto u8 = [&](std::size_t i) { return static_cast<std::uint8_t>(b.at(i)); };
  g.gif89a = b.compare(0, 6, "GIF89a") == 0;
  g.width = u8(6) | (u8(7) << 8);
  g.height = u8(8) | (u8(9) << 8);
  std::size_t i = 13;
  if (u8(10) & 0x80) i += 3u * (1u << ((u8(10) & 7) + 1));  // the global colour table
  const auto skip_sub_blocks = [&] {
    while (u8(i) != 0) i += 1 + u8(i);
    ++i;
  };
  while (i < b.size()) {
    const std::uint8_t kind = u8(i);
    if (kind == 0x3B) {
      g.trailer = true;
      break;
    }
    if (kind == 0x21) {  // extension: label, then data sub-blocks
      const std::uint8_t label = u8(i + 1);
      if (label == 0xFF && u8(i + 2) == 11 && b.compare(i + 3, 11, "NETSCAPE2.0") == 0)
        g.netscape_loop = true;
      i += 2;
      skip_sub_blocks();
    } else if (kind == 0x2C) {  // image descriptor, optional local table, LZW size, data
      ++g.images;
      const std::uint8_t packed = u8(i + 9);
      i += 10;
      if (packed & 0x80) i += 3u * (1u << ((packed & 7) + 1));
      ++i;  // LZW minimum code size
      skip_sub_blocks();
    } else {
      FAIL("unexpected GIF block 0x" << std::hex << int(kind) << " at byte " << std::dec << i);
    }
  }
  return g;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

exporter::AnimationConfig two_classes(const std::string& name) {
  exporter::AnimationConfig c;
  c.name = name;
  c.title = "test";
  c.classes = {{"resting", "#af875f", false, 1}, {"moving", "#ff8700", true, 1.5}};
  c.slope_length = 20;
  c.slope_width = 8;
  c.width = 320;
  c.height = 200;
  return c;
}

// The blocks of NAME.dat as the test reads them: x, y and id of each row, block by block.
std::vector<Frame> read_dat_blocks(const fs::path& file) {
  std::ifstream in(file);
  std::vector<Frame> blocks(1);
  std::string line;
  int blank = 0;
  while (std::getline(in, line)) {
    if (line.empty()) {
      if (++blank == 2) blocks.emplace_back();
      continue;
    }
    blank = 0;
    if (line[0] == '#') continue;
    std::istringstream words(line);
    double x = 0, y = 0, dx = 0, dy = 0;
    int cls = 0;
    long id = 0;
    words >> x >> y >> dx >> dy >> cls >> id;
    blocks.back().x.push_back(x);
    blocks.back().y.push_back(y);
    blocks.back().ids.push_back(id);
  }
  return blocks;
}

}  // namespace

TEST_CASE("during an event frames are DT apart on the dynamics clock", "[export][frames]") {
  const auto dir = test::scratch_dir("frames-during-events");
  constexpr double kDt = 0.1, kRainFrames = 5;
  write_run(dir, kRainFrames, kDt, 1000);
  const auto frames = read_frames(dir / "frames.xyz");
  const auto events = read_events(dir / "events.csv");
  REQUIRE(events.size() >= 2);
  int framed_events = 0;
  for (const Event& e : events) {
    if (e.end - e.start < 3 * kDt) continue;  // too short to have several frames
    std::vector<double> inside;
    for (const Frame& f : frames)
      if (f.time >= e.start - 1e-9 && f.time < e.end - 1e-9) inside.push_back(f.time);
    INFO("event on the dynamics clock from " << e.start << " to " << e.end);
    REQUIRE(inside.size() >= 2);
    // The first frame is the event's first step; then every DT.
    CHECK(inside.front() - e.start < 0.0101);
    for (std::size_t k = 1; k < inside.size(); ++k) CHECK(inside[k] - inside[k - 1] == Approx(kDt).margin(1e-6));
    // None missing at the end: the last is within DT of the event's last moving step.
    CHECK(e.end - inside.back() <= kDt + 0.0101);
    ++framed_events;
  }
  CHECK(framed_events >= 2);
  // Outside events only the rain clock's frames: every kRainFrames of rain time.
  write_run(dir / "rain-only", kRainFrames, -1, 1000);
  const auto rain_only = read_frames(dir / "rain-only" / "frames.xyz");
  for (std::size_t k = 0; k < rain_only.size(); ++k)
    CHECK(rain_only[k].rain_time == Approx(k * kRainFrames).margin(1e-6));
  CHECK(frames.size() > rain_only.size() + 2 * static_cast<std::size_t>(framed_events));
}

TEST_CASE("frames.xyz streams back frame by frame, a torn last frame left out with a warning",
          "[export][frames]") {
  const auto dir = test::scratch_dir("frames-stream");
  write_run(dir, 1, -1, 300);
  const auto mine = read_frames(dir / "frames.xyz");
  std::ifstream in(dir / "frames.xyz");
  exporter::XyzFrameReader reader(in, "frames.xyz");
  exporter::XyzFrameData frame;
  std::size_t k = 0;
  for (; reader.next(frame); ++k) {
    REQUIRE(k < mine.size());
    CHECK(frame.time == mine[k].time);
    CHECK(frame.rain_time == mine[k].rain_time);
    REQUIRE(frame.particles.size() == mine[k].ids.size());
    for (std::size_t i = 0; i < frame.particles.size(); ++i) {
      CHECK(frame.particles[i].id == mine[k].ids[i]);
      CHECK(frame.particles[i].x == mine[k].x[i]);
    }
    CHECK(frame.has_safety);
    CHECK(frame.events >= 0);
  }
  CHECK(k == mine.size());

  std::string text = read_text(dir / "frames.xyz");
  text.resize(text.size() - 20);  // the last particle line cut mid-write
  std::istringstream torn(text);
  exporter::XyzFrameReader cut(torn, "torn.xyz");
  std::vector<std::string> warnings;
  std::size_t n = 0;
  while (cut.next(frame, &warnings)) ++n;
  CHECK(n == mine.size() - 1);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].find("torn.xyz:") == 0);
}

TEST_CASE("an animation: a .dat block a frame, the first the frames.xyz frame it came from, and "
          "an animated GIF with a frame each",
          "[export][animate]") {
  const auto dir = test::scratch_dir("animate-gif");
  write_run(dir, 0.5, -1, 400);
  const auto mine = read_frames(dir / "frames.xyz");
  REQUIRE(mine.size() >= 4);
  // Frames from t = 1 on, as `animate --from 1` asks.
  constexpr double kFrom = 1;
  std::ifstream in(dir / "frames.xyz");
  exporter::XyzFrameReader reader(in, "frames.xyz");
  exporter::AnimationWriter writer(dir / "plots", two_classes("animation"));
  exporter::XyzFrameData frame;
  exporter::AnimationFrame drawn;
  while (reader.next(frame)) {
    if (frame.time < kFrom) continue;
    drawn.dynamics_time = frame.time;
    drawn.rain_time = frame.rain_time;
    drawn.events = frame.events;
    drawn.points.clear();
    for (const auto& p : frame.particles)
      drawn.points.push_back({p.x, p.y, p.moving ? p.vx : 0, p.moving ? p.vy : 0, p.moving ? 1 : 0, p.id});
    writer.add(drawn);
  }
  const auto gp = writer.finish();
  std::size_t in_range = 0;
  for (const Frame& f : mine) in_range += f.time >= kFrom ? 1 : 0;
  REQUIRE(writer.frames() == in_range);

  const auto blocks = read_dat_blocks(dir / "plots" / "animation.dat");
  REQUIRE(blocks.size() == in_range);
  const Frame& first = mine[mine.size() - in_range];
  CHECK(blocks[0].ids == first.ids);
  CHECK(blocks[0].x == first.x);
  CHECK(blocks[0].y == first.y);
  const std::string script = read_text(gp);
  CHECK(script.find("last = " + std::to_string(in_range)) != std::string::npos);
  CHECK(script.find("set yrange [") != std::string::npos);  // y downwards, as on the map

  const auto gnuplot = exporter::find_gnuplot();
  if (!gnuplot) {
    WARN("gnuplot is not installed: the GIF is not rendered");
    return;
  }
  const auto run = exporter::render_animation(*gnuplot, dir / "plots", "animation", "gif",
                                              std::chrono::seconds(60));
  INFO(run.error << "\n" << run.output);
  REQUIRE(run.ok);
  const GifBlocks g = walk_gif(writer.gif());
  CHECK(g.gif89a);
  CHECK(g.netscape_loop);
  CHECK(g.trailer);
  CHECK(g.images == static_cast<int>(in_range));
  CHECK(g.width == 320);
  CHECK(g.height == 200);
}
