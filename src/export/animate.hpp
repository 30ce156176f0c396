// Animations of a run through gnuplot: NAME.dat (one block per frame, written as frames come),
// NAME.gp (re-renders it: an animated GIF, or one PNG a frame for a video) and NAME.gif.
#pragma once

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "export/gnuplot_process.hpp"

namespace rainslide::exporter {

// How one class of particles is drawn: one entry of the legend.
struct GlyphClass {
  std::string label;   // legend text, e.g. "resting"
  std::string colour;  // "#rrggbb"
  bool arrow = false;  // an arrow along the particle's heading (moving), else a disc of its radius
  double width = 1;    // line width of an arrow
};

struct AnimationConfig {
  std::string name = "animation";  // NAME.dat, NAME.gp, NAME.gif
  std::string title;               // the line above the map: scenario, seed, view
  std::vector<GlyphClass> classes;
  double slope_length = 0, slope_width = 0;  // [length] the domain [0, L) x [0, W)
  double toe = -1;                 // [length] start of the runout zone; < 0: none
  double radius = 0.5;             // [length] of a disc
  int fps = 10;                    // GIF frames per second (>= 1)
  int width = 960, height = 540;   // [pixels]
  std::string length_unit;         // axis label unit, "" for model units
};

// One particle on the map: where, the arrow (world length, zero for a disc), its class.
struct AnimationPoint {
  double x = 0, y = 0;    // [length]
  double dx = 0, dy = 0;  // [length] the arrow from (x, y)
  int glyph_class = 0;    // index into AnimationConfig::classes
  long id = 0;
};

struct AnimationFrame {
  double dynamics_time = 0, rain_time = 0;  // [time]
  long events = -1;                         // events so far; < 0: unknown
  std::vector<AnimationPoint> points;
};

// The clock line in a frame's corner: "t = 1061.3  rain 1060.0  events 3" (dynamics clock first).
std::string animation_clock(const AnimationFrame& frame, const std::string& time_unit);

// Writes NAME.dat frame by frame (only each frame's clock line is kept), then NAME.gp. Memory
// does not grow with the points of the frames, only by a line a frame.
class AnimationWriter {
 public:
  // Opens DIR/NAME.dat (DIR created); throws std::runtime_error naming it when it cannot.
  AnimationWriter(const std::filesystem::path& dir, AnimationConfig config,
                  std::string time_unit = "");
  void add(const AnimationFrame& frame);
  // Closes NAME.dat and writes NAME.gp; returns its path. Throws std::runtime_error naming the
  // file that cannot be written, or saying no frame was added.
  std::filesystem::path finish();
  [[nodiscard]] std::size_t frames() const { return clocks_.size(); }
  [[nodiscard]] std::filesystem::path gif() const { return dir_ / (config_.name + ".gif"); }

 private:
  std::filesystem::path dir_;
  AnimationConfig config_;
  std::string time_unit_;
  std::ofstream dat_;
  std::vector<std::string> clocks_;
};

// The script's text (AnimationWriter::finish writes it), for `frames` frames with these clocks.
std::string animation_script(const AnimationConfig& config, const std::vector<std::string>& clocks);

// Runs NAME.gp in `dir`: term "gif" writes NAME.gif, "png" NAME-0001.png ... (frames of a video).
GnuplotRun render_animation(const std::filesystem::path& gnuplot, const std::filesystem::path& dir,
                            const std::string& name, const std::string& term,
                            std::chrono::milliseconds timeout);

}  // namespace rainslide::exporter
