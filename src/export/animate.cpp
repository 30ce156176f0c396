// Animations through gnuplot: the data streamed to one .dat (a block a frame), a script that
// draws each block as the live map does, rendered to an animated GIF.
#include "export/animate.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "export/gnuplot_script.hpp"
#include "export/number_format.hpp"

namespace rainslide::exporter {

namespace {

std::string fixed(double value, int decimals) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(decimals);
  out << value;
  return out.str();
}

std::string unit_suffix(const std::string& unit) { return unit.empty() ? "" : " " + unit; }

}  // namespace

std::string animation_clock(const AnimationFrame& frame, const std::string& time_unit) {
  std::string s = "t = " + fixed(frame.dynamics_time, 1) + unit_suffix(time_unit) +
                  "   rain clock " + fixed(frame.rain_time, 1);
  if (frame.events >= 0) s += "   events " + std::to_string(frame.events);
  return s;
}

AnimationWriter::AnimationWriter(const std::filesystem::path& dir, AnimationConfig config,
                                 std::string time_unit)
    : dir_(dir), config_(std::move(config)), time_unit_(std::move(time_unit)) {
  if (config_.classes.empty()) throw std::invalid_argument("an animation needs a glyph class");
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  const auto file = dir_ / (config_.name + ".dat");
  if (!ec) dat_.open(file);
  if (ec || !dat_)
    throw std::runtime_error("cannot write " + file.string() + ": " +
                             (ec ? ec.message() : std::strerror(errno)));
  dat_ << "# " << config_.name << ".dat: one block a frame (gnuplot index k-1 is frame k)\n"
       << "# columns: x y dx dy class id  (x downslope, y across; dx dy: a mover's arrow, 0 0 "
          "for a disc)\n# classes:";
  for (std::size_t c = 0; c < config_.classes.size(); ++c)
    dat_ << ' ' << c << '=' << config_.classes[c].label;
  dat_ << '\n';
}

void AnimationWriter::add(const AnimationFrame& frame) {
  const std::string clock = animation_clock(frame, time_unit_);
  if (!clocks_.empty()) dat_ << "\n\n";  // two blank lines: the next gnuplot index
  dat_ << "# frame " << clocks_.size() + 1 << ": " << clock << '\n';
  for (const AnimationPoint& p : frame.points) {
    for (const double v : {p.x, p.y, p.dx, p.dy}) {
      put_number(dat_, v);
      dat_ << ' ';
    }
    dat_ << p.glyph_class << ' ' << p.id << '\n';
  }
  // A frame with nothing on the slope is still a block (the indices stay the frame numbers).
  if (frame.points.empty()) dat_ << "NaN NaN 0 0 -1 -1\n";
  if (!dat_)
    throw std::runtime_error("cannot write " + (dir_ / (config_.name + ".dat")).string() + ": " +
                             std::strerror(errno));
  clocks_.push_back(clock);
}

std::filesystem::path AnimationWriter::finish() {
  const auto dat = dir_ / (config_.name + ".dat");
  dat_.close();
  if (!dat_) throw std::runtime_error("cannot write " + dat.string() + ": " + std::strerror(errno));
  if (clocks_.empty())
    throw std::runtime_error("no frame to animate (" + dat.string() + " is empty)");
  const auto gp = dir_ / (config_.name + ".gp");
  const auto tmp = dir_ / (config_.name + ".gp.tmp");
  {
    std::ofstream out(tmp);
    out << animation_script(config_, clocks_);
    out.close();
    if (!out) throw std::runtime_error("cannot write " + tmp.string() + ": " + std::strerror(errno));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, gp, ec);
  if (ec) throw std::runtime_error("cannot write " + gp.string() + ": " + ec.message());
  return gp;
}

std::string animation_script(const AnimationConfig& c, const std::vector<std::string>& clocks) {
  const std::string n = std::to_string(clocks.size());
  const std::string size = std::to_string(c.width) + "," + std::to_string(c.height);
  // GIF delays are in hundredths of a second.
  const int delay = std::max(1, static_cast<int>(std::lround(100.0 / std::max(1, c.fps))));
  std::string s;
  s += "# " + c.name + ".gp: an animation of the run's frames, oriented and coloured as the live "
       "map\n";
  s += "# Re-draw from this folder: gnuplot " + c.name + ".gp    (writes " + c.name + ".gif)\n";
  s += "# One PNG a frame (for a video or a slide): gnuplot -e 'term=\"png\"' " + c.name +
       ".gp  (" + c.name + "-0001.png ...)\n";
  s += "# Some frames only: gnuplot -e 'first=10; last=20' " + c.name + ".gp\n";
  s += "if (!exists(\"term\")) term = \"gif\"\n";
  s += "if (!exists(\"outbase\")) outbase = \"" + c.name + "\"\n";
  s += "if (!exists(\"first\")) first = 1\n";
  s += "if (!exists(\"last\")) last = " + n + "\n";
  s += "if (!exists(\"delay\")) delay = " + std::to_string(delay) + "  # [1/100 s] a frame\n";
  s += "set encoding utf8\n";
  s += "if (term eq \"gif\") {\n";
  s += "  set terminal gif animate delay delay loop 0 size " + size + " font \",11\" noenhanced\n";
  s += "  set output outbase.\".gif\"\n";
  s += "} else {\n";
  s += "  set terminal pngcairo size " + size + " font \",11\" noenhanced\n";
  s += "}\n";
  s += "set datafile commentschars \"#\"\n";
  s += "set datafile missing \"NaN\"\n";
  s += "set title " + gp_quote(c.title) + "\n";
  s += "set size ratio -1\n";
  const double margin = 0.02 * std::max({c.slope_length, c.slope_width, 1.0});
  s += "set xrange [" + gp_number(-margin) + ":" + gp_number(c.slope_length + margin) + "]\n";
  // y grows downwards, as on the live map (the slope seen from above, its top edge at y = 0).
  s += "set yrange [" + gp_number(c.slope_width + margin) + ":" + gp_number(-margin) + "]\n";
  const std::string unit = c.length_unit.empty() ? "" : " [" + c.length_unit + "]";
  s += "set xlabel " + gp_quote("x, downslope →" + unit) + "\n";
  s += "set ylabel " + gp_quote("y, across ↓" + unit) + "\n";
  s += "set object 1 rectangle from 0,0 to " + gp_number(c.slope_length) + "," +
       gp_number(c.slope_width) + " behind fillstyle empty border lc rgb '#606060' dt 2 lw 1\n";
  if (c.toe >= 0)
    s += "set arrow 1 from " + gp_number(c.toe) + ",0 to " + gp_number(c.toe) + "," +
         gp_number(c.slope_width) + " nohead dt 3 lc rgb '#606060' lw 1\n";
  s += "set key outside bottom center horizontal samplen 1.5\n";
  s += "array clock[" + n + "]\n";
  for (std::size_t k = 0; k < clocks.size(); ++k)
    s += "clock[" + std::to_string(k + 1) + "] = " + gp_quote(clocks[k]) + "\n";
  // One element a class, filtered on the class column; the legend from NaN samples, so it is
  // the same in every frame whatever classes the frame holds.
  std::string plot = "plot ";
  const std::string dat = gp_quote(c.name + ".dat");
  for (std::size_t k = 0; k < c.classes.size(); ++k) {
    const GlyphClass& g = c.classes[k];
    const std::string is = "($5 == " + std::to_string(k) + " ? $2 : NaN)";
    const std::string colour = " lc rgb " + gp_quote(g.colour);
    plot += (k == 0 ? dat : std::string("''")) + " index (k - 1) using 1:" + is;
    if (g.arrow)
      plot += ":3:4 with vectors filled head size screen 0.008,25 lw " + gp_number(g.width) +
              colour + " notitle, \\\n     ";
    else
      plot += ":(" + gp_number(c.radius) + ") with circles fill solid noborder" + colour +
              " notitle, \\\n     ";
  }
  for (std::size_t k = 0; k < c.classes.size(); ++k) {
    const GlyphClass& g = c.classes[k];
    plot += std::string(k == 0 ? "" : ", \\\n     ") + "NaN with " +
            (g.arrow ? "lines lw " + gp_number(3 * g.width) : std::string("points pt 7 ps 1.5")) +
            " lc rgb " + gp_quote(g.colour) + " title " + gp_quote(g.label);
  }
  s += "do for [k = first:last] {\n";
  s += "  if (term ne \"gif\") { set output sprintf(\"%s-%04d.png\", outbase, k) }\n";
  s += "  set label 1 clock[k] at graph 0, graph 1.03 left front\n";  // above the map's corner
  s += "  " + plot + "\n";
  s += "}\n";
  s += "unset output\n";  // closes (and so completes) the file before gnuplot exits
  return s;
}

GnuplotRun render_animation(const std::filesystem::path& gnuplot, const std::filesystem::path& dir,
                            const std::string& name, const std::string& term,
                            std::chrono::milliseconds timeout) {
  if (term == "gif") return run_gnuplot(gnuplot, dir, name + ".gp", timeout);
  // gnuplot takes one script: a two-line one sets the terminal and loads the real one.
  const std::string wrapper = name + "-" + term + ".gp";
  {
    std::ofstream out(dir / wrapper);
    out << "term = " << gp_quote(term) << "\nload " << gp_quote(name + ".gp") << "\n";
    if (!out) {
      GnuplotRun failed;
      failed.error = "cannot write " + (dir / wrapper).string();
      return failed;
    }
  }
  GnuplotRun run = run_gnuplot(gnuplot, dir, wrapper, timeout);
  std::error_code ec;
  std::filesystem::remove(dir / wrapper, ec);
  return run;
}

}  // namespace rainslide::exporter
