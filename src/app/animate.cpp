// `rainslide animate` and the live view's clips: frames classified as the live map's views, then
// streamed through exporter::AnimationWriter and gnuplot (ffmpeg for a video).
#include "app/animate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <span>

#include "app/cli.hpp"
#include "app/terminal_text.hpp"
#include "export/gnuplot_process.hpp"
#include "engine/param_table.hpp"
#include "engine/units.hpp"
#include "export/run_folder.hpp"
#include "tui/snapshot.hpp"
#include "tui/theme.hpp"
#include "tui/views.hpp"

namespace rainslide::app {

namespace {

using exporter::GlyphClass;

constexpr auto kRenderTimeout = std::chrono::minutes(10);
constexpr double kArrowLength = 1.6;  // [radii] a mover's arrow on the map

// The xterm 256-colour palette's RGB (the colours the live view asks the terminal for).
std::string xterm_rgb(int index) {
  int r = 0, g = 0, b = 0;
  if (index >= 232) {
    r = g = b = 8 + 10 * (index - 232);
  } else if (index >= 16) {
    static constexpr std::array<int, 6> kLevel{0, 95, 135, 175, 215, 255};
    const int k = index - 16;
    r = kLevel[static_cast<std::size_t>(k / 36)];
    g = kLevel[static_cast<std::size_t>((k / 6) % 6)];
    b = kLevel[static_cast<std::size_t>(k % 6)];
  } else {
    static constexpr std::array<int, 16> kSystem{0x000000, 0x800000, 0x008000, 0x808000,
                                                 0x000080, 0x800080, 0x008080, 0xc0c0c0,
                                                 0x808080, 0xff0000, 0x00ff00, 0xffff00,
                                                 0x0000ff, 0xff00ff, 0x00ffff, 0xffffff};
    const int v = kSystem[static_cast<std::size_t>(std::clamp(index, 0, 15))];
    r = v >> 16, g = (v >> 8) & 0xff, b = v & 0xff;
  }
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", r, g, b);
  return text;
}

std::string colour_of(tui::Role role) { return xterm_rgb(tui::role_colours(role).fg256); }

tui::Role offset(tui::Role first, int k) {
  return static_cast<tui::Role>(static_cast<int>(first) + k);
}

std::string edge(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// Legend labels of a fixed scale's classes: "< e0", "e0-e1", ..., ">= last".
std::vector<std::string> bin_labels(std::span<const double> edges, const std::string& what) {
  std::vector<std::string> labels{what + " < " + edge(edges[0])};
  for (std::size_t k = 1; k < edges.size(); ++k)
    labels.push_back(edge(edges[k - 1]) + "-" + edge(edges[k]));
  labels.push_back(">= " + edge(edges.back()));
  return labels;
}

// Class indices per view, in AnimationConfig::classes order.
constexpr int kResting = 0, kSlow = 1, kFast = 2;  // state
constexpr int kSafetyMoving = 8;                   // fs: 0..6 bins, 7 flat, 8 moving

}  // namespace

std::optional<AnimationView> animation_view(std::string_view name) {
  if (name == "state") return AnimationView::kState;
  if (name == "water") return AnimationView::kWater;
  if (name == "ru" || name == "pore_pressure") return AnimationView::kPorePressure;
  if (name == "fs" || name == "safety") return AnimationView::kSafety;
  return std::nullopt;
}

std::string_view animation_view_name(AnimationView view) {
  switch (view) {
    case AnimationView::kState: return "state";
    case AnimationView::kWater: return "water";
    case AnimationView::kPorePressure: return "ru";
    case AnimationView::kSafety: return "fs";
  }
  return "state";
}

exporter::AnimationConfig animation_config(AnimationView view, const AnimationRun& run, int fps,
                                           std::string name) {
  exporter::AnimationConfig c;
  c.name = std::move(name);
  c.slope_length = run.slope_length;
  c.slope_width = run.slope_width;
  c.toe = run.toe;
  c.radius = run.radius;
  c.fps = fps;
  c.length_unit = run.length_unit;
  const tui::View tv = view == AnimationView::kState          ? tui::View::kState
                       : view == AnimationView::kWater        ? tui::View::kWater
                       : view == AnimationView::kPorePressure ? tui::View::kPorePressure
                                                              : tui::View::kSafety;
  c.title = run.scenario + ", seed " + std::to_string(run.seed) + ": " +
            std::string(tui::view_info(tv).name);
  switch (view) {
    case AnimationView::kState:
      c.classes = {{"resting", colour_of(tui::Role::kResting), false, 1},
                   {"moving", colour_of(tui::Role::kMovingSlow), true, 1.5},
                   {"fast (>= " + edge(tui::kFastSpeed) + ")", colour_of(tui::Role::kMovingFast),
                    true, 2.5}};
      break;
    case AnimationView::kWater: {
      const auto labels = run.has_water_capacity
                              ? bin_labels(tui::kSaturationEdges, "S")
                              : bin_labels(tui::kWaterDecadeEdges, "w/m");
      for (int k = 0; k < 6; ++k)
        c.classes.push_back({labels[static_cast<std::size_t>(k)],
                             colour_of(offset(tui::Role::kWater0, k)), false, 1});
      if (run.has_water_capacity) c.classes.back().label = "saturated";
      break;
    }
    case AnimationView::kPorePressure: {
      const auto labels = bin_labels(tui::kPorePressureEdges, "r_u");
      for (int k = 0; k < 6; ++k)
        c.classes.push_back({labels[static_cast<std::size_t>(k)],
                             colour_of(offset(tui::Role::kWater0, k)), false, 1});
      break;
    }
    case AnimationView::kSafety: {
      const auto labels = bin_labels(tui::kSafetyEdges, "FS");
      for (int k = 0; k < 7; ++k)
        c.classes.push_back({labels[static_cast<std::size_t>(k)],
                             colour_of(offset(tui::Role::kSafety0, k)), false, 1});
      c.classes.push_back({"flat", colour_of(tui::Role::kFlat), false, 1});
      c.classes.push_back({"moving", colour_of(tui::Role::kMovingSlow), true, 1.5});
      break;
    }
  }
  return c;
}

void classify_frame(const exporter::XyzFrameData& frame, AnimationView view,
                    const AnimationRun& run, exporter::AnimationFrame& out) {
  out.dynamics_time = frame.time;
  out.rain_time = frame.rain_time;
  out.events = frame.events;
  out.points.clear();
  const double arrow = kArrowLength * run.radius * 2;
  for (const exporter::XyzParticle& p : frame.particles) {
    exporter::AnimationPoint a;
    a.x = p.x;
    a.y = p.y;
    a.id = p.id;
    const double speed = std::hypot(p.vx, p.vy);
    const bool moving = p.moving;
    // A particle triggered this step has no velocity yet: it sets off downslope (+x).
    const auto heading = [&] {
      a.dx = speed > 0 ? arrow * p.vx / speed : arrow;
      a.dy = speed > 0 ? arrow * p.vy / speed : 0;
    };
    switch (view) {
      case AnimationView::kState:
        a.glyph_class = !moving ? kResting : speed >= tui::kFastSpeed ? kFast : kSlow;
        if (moving) heading();
        break;
      case AnimationView::kWater:
        a.glyph_class = run.has_water_capacity
                            ? tui::saturation_bin(p.saturation)
                            : tui::water_decade_bin(p.mass > 0 ? p.water / p.mass : 0);
        break;
      case AnimationView::kPorePressure:
        a.glyph_class = tui::pore_pressure_bin(p.pore_pressure_ratio);
        break;
      case AnimationView::kSafety:
        if (moving) {
          a.glyph_class = kSafetyMoving;
          heading();
        } else {
          a.glyph_class = tui::safety_bin(p.safety);
        }
        break;
    }
    out.points.push_back(a);
  }
}

AnimationRun clip_run(const tui::Snapshot& s) {
  AnimationRun run{s.run.scenario, s.run.seed, s.slope_length, s.slope_width, s.toe, s.radius,
                   s.has_water_capacity, {}, {}};
  if (s.units == engine::Units::kCgs) {  // model units go without a label
    run.length_unit = engine::unit_label(s.units, "length");
    run.time_unit = engine::unit_label(s.units, "time");
  }
  return run;
}

exporter::XyzFrameData frame_of(const tui::Snapshot& s) {
  exporter::XyzFrameData f;
  f.time = s.observables.dynamics_time;
  f.rain_time = s.observables.rain_time;
  f.events = static_cast<long>(s.event_count);
  f.has_safety = f.has_saturation = true;
  f.particles.reserve(static_cast<std::size_t>(s.size()));
  for (int i = 0; i < s.size(); ++i) {
    if (!s.on_slope(i)) continue;
    exporter::XyzParticle p;
    const auto k = static_cast<std::size_t>(i);
    p.id = i;
    p.x = s.x[k];
    p.y = s.y[k];
    p.vx = s.vx[k];
    p.vy = s.vy[k];
    p.mass = 1;  // the snapshot holds w/m itself
    p.water = s.water_ratio[k];
    p.saturation = s.saturation[k];
    p.pore_pressure_ratio = s.pore_pressure_ratio[k];
    p.safety = s.safety[k];
    p.moving = s.status[k] == engine::ParticleStatus::kMoving;
    f.particles.push_back(p);
  }
  return f;
}

namespace {

// What the drawing needs of the run: run.json's scenario, seed and parameters (the folder's
// name and defaults without one), the slope from the first frame's Lattice where it has one.
AnimationRun run_of(const std::filesystem::path& dir, const std::optional<exporter::RunInfo>& info,
                    const exporter::XyzFrameData& first) {
  AnimationRun run;
  run.scenario = info ? info->scenario : dir.filename().string();
  run.seed = info ? info->seed : 0;
  const auto param = [&](const char* name) -> const engine::ParamValue* {
    if (!info) return nullptr;
    const auto it = info->params.find(name);
    return it == info->params.end() ? nullptr : &it->second;
  };
  const auto real = [&](const char* name, double fallback) {
    const auto* v = param(name);
    const auto* r = v ? std::get_if<engine::Real>(v) : nullptr;
    return r ? *r : fallback;
  };
  const auto text = [&](const char* name) {
    const auto* v = param(name);
    const auto* t = v ? std::get_if<std::string>(v) : nullptr;
    return t ? *t : std::string();
  };
  const auto lattice = first.box.lattice;
  run.slope_length = lattice ? (*lattice)[0] : real("slope_length", 0);
  run.slope_width = lattice ? (*lattice)[1] : real("slope_width", 0);
  run.toe = real("toe", -1);
  run.radius = real("radius", 0.5);
  if (text("units") == "cgs") {  // model units go without a label
    run.length_unit = engine::unit_label(engine::Units::kCgs, "length");
    run.time_unit = engine::unit_label(engine::Units::kCgs, "time");
  }
  run.has_water_capacity = text("hydrology") == "reservoir";
  return run;
}

std::string animation_name(AnimationView view) {
  return view == AnimationView::kState ? "animation"
                                       : "animation_" + std::string(animation_view_name(view));
}

// ffmpeg: the PNG frames into an H.264 MP4 that slides and browsers play.
exporter::GnuplotRun encode_mp4(const std::filesystem::path& ffmpeg, const std::filesystem::path& dir,
                                const std::string& name, int fps) {
  return exporter::run_program(ffmpeg, dir,
                               {"-y", "-loglevel", "error", "-framerate", std::to_string(fps), "-i",
                                name + "-%04d.png", "-vf", "scale=trunc(iw/2)*2:trunc(ih/2)*2",
                                "-pix_fmt", "yuv420p", name + ".mp4"},
                               kRenderTimeout);
}

}  // namespace

int run_animate_command(const AnimateRequest& request, std::ostream& out, std::ostream& err) {
  const auto fail = [&](int status, const std::string& why) {
    err << "rainslide animate: " << escape_controls(why) << '\n';
    return status;
  };
  const auto view = animation_view(request.view);
  if (!view)
    return fail(kExitUsage, "--view " + request.view + ": expected one of " +
                                std::string(kAnimationViews));
  if (!(request.from <= request.to))
    return fail(kExitUsage, "--from must not be after --to (both on the dynamics clock)");
  const char* path = std::getenv("PATH");
  const std::string path_list = path ? path : "/usr/local/bin:/usr/bin:/bin";
  std::optional<std::filesystem::path> ffmpeg;
  if (request.format == "mp4") {
    ffmpeg = exporter::find_program("ffmpeg", path_list);
    // Said before any work, so nothing is half done.
    if (!ffmpeg)
      return fail(kExitFailure,
                  "--format mp4 needs ffmpeg, which is not on PATH (Debian: apt-get install "
                  "ffmpeg); --format gif (the default) needs only gnuplot");
  }
  const std::filesystem::path frames_file = request.dir / "frames.xyz";
  std::ifstream in(frames_file);
  if (!in)
    return fail(kExitOutput, frames_file.string() +
                                 ": cannot open (the run needs --frames T or "
                                 "--frames-during-events DT to write frames)");
  try {
    // Only run.json besides the frames: the folder's tables may be long, and are not drawn.
    std::optional<exporter::RunInfo> info;
    std::error_code ec;
    if (std::filesystem::file_size(request.dir / "run.json", ec) > 0 && !ec)
      info = exporter::read_run_info(request.dir / "run.json");
    exporter::XyzFrameReader reader(in, frames_file.string());
    std::vector<std::string> warnings;
    exporter::XyzFrameData frame;
    std::optional<exporter::AnimationWriter> writer;
    exporter::AnimationFrame drawn;
    AnimationRun run;
    const std::filesystem::path dir = request.out.empty() ? request.dir / "plots" : request.out;
    const std::string name = animation_name(*view);
    long read = 0;
    while (reader.next(frame, &warnings)) {
      ++read;
      if (frame.time < request.from) continue;
      if (frame.time > request.to) break;  // frames come in time order
      if (!writer) {
        if (*view == AnimationView::kSafety && !frame.has_safety)
          return fail(kExitUsage, frames_file.string() + ":" + std::to_string(frame.comment_line) +
                                      ": the frames carry no safety property (a rainslide from "
                                      "before it wrote them): --view fs cannot be drawn");
        run = run_of(request.dir, info, frame);
        writer.emplace(dir, animation_config(*view, run, request.fps, name), run.time_unit);
      }
      classify_frame(frame, *view, run, drawn);
      writer->add(drawn);
    }
    for (const auto& w : warnings) err << "rainslide animate: warning: " << escape_controls(w) << '\n';
    if (!writer)
      return fail(kExitUsage, frames_file.string() + ": none of its " + std::to_string(read) +
                                  " frames lies in the range asked (--from/--to on the dynamics "
                                  "clock)");
    const auto gp = writer->finish();
    out << writer->frames() << " frames of " << frames_file.string() << " into "
        << gp.parent_path().string() << "/" << name << ".dat and " << name << ".gp\n";
    const auto gnuplot = exporter::find_gnuplot();
    if (!gnuplot)
      return fail(kExitFailure, "gnuplot is not installed (Debian: apt-get install gnuplot-nox); "
                                "render later with: cd " + dir.string() + " && gnuplot " + name + ".gp");
    const bool video = request.format == "mp4";
    const auto rendered =
        exporter::render_animation(*gnuplot, dir, name, video ? "png" : "gif", kRenderTimeout);
    if (!rendered.ok) return fail(kExitFailure, rendered.error + ": " + rendered.output);
    if (!video) {
      out << "wrote " << writer->gif().string() << " (" << request.fps << " frames a second)\n";
      return kExitOk;
    }
    const auto encoded = encode_mp4(*ffmpeg, dir, name, request.fps);
    for (std::size_t k = 1; k <= writer->frames(); ++k) {
      char png[32];
      std::snprintf(png, sizeof png, "-%04zu.png", k);
      std::error_code ec;
      std::filesystem::remove(dir / (name + png), ec);
    }
    if (!encoded.ok) return fail(kExitFailure, "ffmpeg: " + encoded.error + ": " + encoded.output);
    out << "wrote " << (dir / (name + ".mp4")).string() << '\n';
    return kExitOk;
  } catch (const engine::NumericalError& e) {
    return fail(kExitOutput, e.what());
  } catch (const std::exception& e) {
    return fail(kExitOutput, e.what());
  }
}

std::filesystem::path write_clip(const std::vector<exporter::XyzFrameData>& frames,
                                 AnimationView view, const AnimationRun& run,
                                 const std::filesystem::path& dir, const std::string& name, int fps) {
  exporter::AnimationWriter writer(dir, animation_config(view, run, fps, name), run.time_unit);
  exporter::AnimationFrame drawn;
  for (const auto& f : frames) {
    classify_frame(f, view, run, drawn);
    writer.add(drawn);
  }
  writer.finish();
  const auto gnuplot = exporter::find_gnuplot();
  if (!gnuplot)
    throw std::runtime_error("gnuplot is not installed; " + (dir / (name + ".gp")).string() +
                             " renders the clip once it is");
  const auto rendered = exporter::render_animation(*gnuplot, dir, name, "gif", kRenderTimeout);
  if (!rendered.ok) throw std::runtime_error(rendered.error);
  return writer.gif();
}

void ClipRing::offer(const tui::Snapshot& snapshot, std::chrono::steady_clock::time_point now) {
  if (now - last_ < std::chrono::milliseconds(1000 / kClipFps)) return;
  if (!frames_.empty() && frames_.back().time == snapshot.observables.dynamics_time) return;
  last_ = now;
  frames_.push_back(frame_of(snapshot));
  const std::size_t per_frame =
      sizeof(exporter::XyzParticle) * std::max<std::size_t>(1, frames_.back().particles.size());
  const std::size_t keep = std::max<std::size_t>(
      1, std::min<std::size_t>(kClipFps * kClipSeconds, kClipBytes / per_frame));
  while (frames_.size() > keep) frames_.pop_front();
}

std::string ClipRing::save(const std::filesystem::path& dir, const std::string& name,
                           AnimationView view, const AnimationRun& run) {
  if (saving_.valid()) return "a clip is still being written; G again when it is done";
  if (dir.empty()) return "no run folder to save a clip into (this session writes none)";
  if (frames_.empty()) return "no frames to save yet: let the run go on a moment";
  std::vector<exporter::XyzFrameData> frames(frames_.begin(), frames_.end());
  const double span = frames.back().time - frames.front().time;
  // Rendered off the view's thread: the class keeps watching while gnuplot draws.
  saving_ = std::async(std::launch::async, [frames = std::move(frames), view, run, dir, name] {
    Done done;
    try {
      const auto gif = write_clip(frames, view, run, dir, name, kClipFps);
      done.ok = true;
      done.message = "saved " + gif.string() + " (" + std::to_string(frames.size()) +
                     " frames; gnuplot " + name + ".gp there re-renders it)";
    } catch (const std::exception& e) {
      done.message = std::string("clip not saved: ") + e.what();
    }
    return done;
  });
  char text[64];
  std::snprintf(text, sizeof text, "%.1f", span);
  return "saving the last " + std::to_string(frames_.size()) + " frames (" + text +
         " time units) as " + (dir / (name + ".gif")).string() + " ...";
}

std::optional<ClipRing::Done> ClipRing::poll() {
  if (!saving_.valid() ||
      saving_.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
    return std::nullopt;
  return saving_.get();
}

}  // namespace rainslide::app
