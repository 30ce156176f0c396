// The live view's cost per frame at scale: the snapshot of the run (fill_snapshot) and the drawing
// of the whole screen into the cell buffer (draw_screen), without a terminal, for a square grid
// of N particles during an avalanche (Sim 1 of Table 1 on a slope too steep to hold).
//   view N WIDTH HEIGHT FRAMES [THREADS [SECONDS]]
// Prints: view N width height frames snapshot_ms draw_ms frame_ms frames_per_s moving
// (medians over the frames; frames_per_s = 1000 / frame_ms is the view's ceiling with the
// engine on other threads).
// With SECONDS, then the live loop's pace over that much wall time, as src/app/live.cpp runs it:
// steps with frames drawn between steps and between sub-steps at the live view's pace;
// then the same steps on a copy of the run without a view. Prints:
//   live N width height seconds frames_per_s steps steps_per_s steps_per_s_without_view moving
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "engine/simulation.hpp"
#include "tui/cell_buffer.hpp"
#include "tui/glyphs.hpp"
#include "tui/history.hpp"
#include "tui/screen.hpp"
#include "tui/snapshot.hpp"
#include "tui/ui_state.hpp"

namespace engine = rainslide::engine;
namespace tui = rainslide::tui;

namespace {

double milliseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5 || argc > 7) {
    std::fprintf(stderr, "usage: %s N WIDTH HEIGHT FRAMES [THREADS [SECONDS]]\n", argv[0]);
    return 2;
  }
  const int n = std::atoi(argv[1]), width = std::atoi(argv[2]), height = std::atoi(argv[3]);
  const int frames = std::atoi(argv[4]);
  const int threads = argc >= 6 ? std::atoi(argv[5]) : 0;
  const double seconds = argc == 7 ? std::atof(argv[6]) : 0;
  if (n < 1 || width < 1 || height < 1 || frames < 1 || threads < 0 || seconds < 0) {
    std::fprintf(stderr, "view: bad arguments\n");
    return 2;
  }
  engine::Params p = engine::preset("sim1");
  p.grid_nx = p.grid_ny = static_cast<int>(std::lround(std::sqrt(static_cast<double>(n))));
  p.slope_length = 2.0 * p.grid_nx;
  p.slope_width = p.grid_ny;
  p.toe = 1.2 * p.grid_nx;
  p.slope_angle = 40;  // steeper than the wet friction holds: an avalanche from the first steps
  p.cohesion = 0;
  p.threads = threads;
  engine::Simulation sim(p);
  for (int s = 0; s < 3; ++s) sim.step();
  tui::Snapshot snapshot;
  tui::CellBuffer buffer(width, height);
  tui::UiState ui;
  tui::History history;
  const tui::Glyphs& glyphs = tui::unicode_glyphs();
  std::vector<double> fill_ms, draw_ms, frame_ms;
  for (int f = 0; f < frames; ++f) {
    sim.step();  // the picture changes from frame to frame, as in class
    const auto start = std::chrono::steady_clock::now();
    tui::fill_snapshot(snapshot, sim, tui::RunInfo{});
    const double filled = milliseconds_since(start);
    const auto drawing = std::chrono::steady_clock::now();
    tui::draw_screen(buffer, snapshot, ui, history, glyphs);
    const double drawn = milliseconds_since(drawing);
    fill_ms.push_back(filled);
    draw_ms.push_back(drawn);
    frame_ms.push_back(filled + drawn);
  }
  const double frame = median(frame_ms);
  std::printf("view %d %d %d %d %.2f %.2f %.2f %.1f %d\n", sim.particles().size(), width, height,
              frames, median(fill_ms), median(draw_ms), frame, 1000 / frame,
              sim.observables().moving);
  if (seconds > 0) {
    engine::Simulation plain = sim;  // the same run, stepped after without a view
    // src/app/live.cpp's pace: between steps a frame when 33 ms have passed since the last
    // ended, between sub-steps at the sub-step end nearest 50 ms after the last frame started.
    constexpr double kFrameMs = 33, kSubstepFrameMs = 50;
    using Clock = std::chrono::steady_clock;
    Clock::time_point frame_start = Clock::now(), frame_end = frame_start, substep_start;
    long drawn = 0;
    const auto draw = [&](const engine::Simulation& s) {
      frame_start = Clock::now();
      tui::fill_snapshot(snapshot, s, tui::RunInfo{});
      tui::draw_screen(buffer, snapshot, ui, history, glyphs);
      frame_end = Clock::now();
      ++drawn;
    };
    const auto between_substeps = [&](const engine::Simulation& s) {
      const double substep = milliseconds_since(substep_start);
      if (milliseconds_since(frame_start) + substep / 2 >= kSubstepFrameMs) draw(s);
      substep_start = Clock::now();
    };
    const auto start = Clock::now();
    long steps = 0;
    while (milliseconds_since(start) < 1000 * seconds) {
      substep_start = Clock::now();
      sim.step(between_substeps);
      (void)sim.slope_state();  // the run's writer reads it after every step
      ++steps;
      if (milliseconds_since(frame_end) >= kFrameMs) draw(sim);
    }
    const double with_view = milliseconds_since(start) / 1000;
    const auto plain_start = std::chrono::steady_clock::now();
    for (long k = 0; k < steps; ++k) {
      plain.step();
      (void)plain.slope_state();
    }
    const double without_view = milliseconds_since(plain_start) / 1000;
    std::printf("live %d %d %d %.1f %.1f %ld %.2f %.2f %d\n", sim.particles().size(), width,
                height, with_view, static_cast<double>(drawn) / with_view, steps,
                static_cast<double>(steps) / with_view, static_cast<double>(steps) / without_view,
                sim.observables().moving);
  }
  return 0;
}
