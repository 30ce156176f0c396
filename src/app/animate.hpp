// `rainslide animate`: a run's frames as an animated GIF (or MP4), drawn as the live map draws
// them; and the same drawing of the live view's recent frames (its GIF key).
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <future>
#include <filesystem>
#include <iosfwd>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "export/animate.hpp"
#include "export/xyz.hpp"

namespace rainslide::tui {
struct Snapshot;
}

namespace rainslide::app {

// What a frame shows: the live map's views that a frame carries the data for.
enum class AnimationView { kState, kWater, kPorePressure, kSafety };
// "state", "water", "ru", "fs" (the command line's names); nullopt for another.
std::optional<AnimationView> animation_view(std::string_view name);
std::string_view animation_view_name(AnimationView view);
inline constexpr std::string_view kAnimationViews = "state, water, ru, fs";

// What the drawing needs of the run besides the frames.
struct AnimationRun {
  std::string scenario;
  std::uint64_t seed = 0;
  double slope_length = 0, slope_width = 0;  // [length]
  double toe = -1;                           // [length] < 0: none
  double radius = 0.5;                       // [length]
  bool has_water_capacity = false;  // reservoir hydrology: the water view bins saturation S
  std::string length_unit, time_unit;  // "" in model units
};

// The classes (glyph and colour of the live map's view: tui/views.hpp's fixed bins, colours
// from tui/theme.cpp's 256-colour palette) and the layout.
exporter::AnimationConfig animation_config(AnimationView view, const AnimationRun& run, int fps,
                                           std::string name);
// One frame's particles in those classes (movers as arrows along their heading where the map
// draws arrows).
void classify_frame(const exporter::XyzFrameData& frame, AnimationView view,
                    const AnimationRun& run, exporter::AnimationFrame& out);
// What a live-view snapshot says of its run.
AnimationRun clip_run(const tui::Snapshot& snapshot);
// A live-view snapshot as a frame (what the GIF key keeps).
exporter::XyzFrameData frame_of(const tui::Snapshot& snapshot);

struct AnimateRequest {
  std::filesystem::path dir;   // the run folder (frames.xyz, run.json)
  std::filesystem::path out;   // where to write; empty: DIR/plots
  double from = -std::numeric_limits<double>::infinity();  // [time] dynamics clock
  double to = std::numeric_limits<double>::infinity();
  int fps = 10;
  std::string view = "state";
  std::string format = "gif";  // "gif" or "mp4"
};

// Streams DIR/frames.xyz through the drawing into OUT/NAME.dat + NAME.gp and renders them;
// prints what it wrote. Returns an exit status (cli.hpp): 0, 1 when gnuplot or ffmpeg is
// missing or fails (.dat and .gp stay), 2 for a bad request, 5 for an unreadable folder.
int run_animate_command(const AnimateRequest& request, std::ostream& out, std::ostream& err);

// The live view's clip: `frames` (oldest first) into DIR/NAME.{dat,gp,gif}. Returns the GIF's
// path; throws std::runtime_error saying why it could not (gnuplot missing, a failed write).
std::filesystem::path write_clip(const std::vector<exporter::XyzFrameData>& frames,
                                 AnimationView view, const AnimationRun& run,
                                 const std::filesystem::path& dir, const std::string& name, int fps);

// The live view's recent frames, for its GIF key: a frame every 1 / kClipFps of wall time while
// the run moves on (a paused view adds none), the last kClipSeconds of them, fewer when they would
// hold more than kClipBytes. Saving renders in the background; poll() says when it is done.
class ClipRing {
 public:
  static constexpr int kClipFps = 8;
  static constexpr int kClipSeconds = 8;
  static constexpr std::size_t kClipBytes = std::size_t{64} << 20;

  void offer(const tui::Snapshot& snapshot, std::chrono::steady_clock::time_point now);
  // Starts writing DIR/NAME.{dat,gp,gif}; returns the log line ("saving ..." or why not).
  std::string save(const std::filesystem::path& dir, const std::string& name, AnimationView view,
                   const AnimationRun& run);
  struct Done {
    bool ok = false;
    std::string message;  // "saved PATH (N frames ...)" or why it failed
  };
  // The save that finished since the last call, once.
  std::optional<Done> poll();
  void clear() { frames_.clear(); }
  [[nodiscard]] std::size_t frames() const { return frames_.size(); }

 private:
  std::deque<exporter::XyzFrameData> frames_;
  std::chrono::steady_clock::time_point last_{};
  std::future<Done> saving_;
};

}  // namespace rainslide::app
