// Extended XYZ frames (OVITO, ASE): writing a frame and reading the last one back.
#pragma once

#include <array>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "engine/params.hpp"
#include "engine/simulation.hpp"

namespace rainslide::exporter {

// One frame of the particles on the slope: species, id, pos, velo, force, mass, water, moving,
// saturation, pore_pressure_ratio, safety (Eq. 2's factor of safety; inf where nothing drives).
// The comment line carries the lattice (slope length x width), pbc (downslope, lateral, z),
// both clocks (Time= is the dynamics clock), the step, the events so far, scenario and seed.
void write_xyz_frame(std::ostream& out, const engine::Simulation& sim, const std::string& scenario);

// The slope a frame declares on its comment line. Lattice="L 0 0 0 W 0 c1 c2 c3" is the slope's
// rectangle (x downslope, y across; the third vector is z's and says nothing of the slope);
// pbc="X Y Z" (T or F) which of its edges wrap. Origin="x y z", when given, must put the
// rectangle's corner at x = y = 0, where the slope starts.
struct XyzBox {
  std::optional<std::array<double, 2>> lattice;  // [length] slope_length, slope_width
  std::optional<std::array<bool, 2>> periodic;   // downslope (x), lateral (y)
};

struct XyzFrame {
  engine::Particles particles;  // ids renumbered 0..n-1 in file order
  XyzBox box;
  long comment_line = 0;        // the frame's comment line in the file (1-based)
};

// The last frame of an extended XYZ file (`name` stands for the file in messages). Properties
// by name: what a frame does not carry takes its default (mass: default_mass; water, r_u,
// velocity: 0; resting). Throws std::invalid_argument "NAME:LINE: ..." for a file that does not
// parse (a count beyond engine::kSizeLimits, a Lattice that is not an axis-aligned rectangle,
// a pbc that is not three T/F), engine::NumericalError for a value that is not finite.
// A last frame cut short by the end of the input is skipped for the whole one before it, with a
// "NAME:LINE: ..." line in `warnings` (when given).
XyzFrame read_last_xyz_frame(std::istream& in, const std::string& name, double default_mass,
                             std::vector<std::string>* warnings = nullptr);
// Same, from a file.
engine::Particles read_last_xyz_frame(const std::filesystem::path& file, double default_mass,
                                      std::vector<std::string>* warnings = nullptr);

// The particles a run with `params` starts from (--from FILE): the last frame, whose Lattice and
// pbc (when it has them) must be the run's slope: slope_length, slope_width, and the downslope
// and lateral boundaries periodic or not. A frame of another slope is std::invalid_argument
// naming both and the --set that would match them.
engine::Particles read_start_frame(const std::filesystem::path& file, const engine::Params& params,
                                   std::vector<std::string>* warnings = nullptr);
// The check read_start_frame makes of the frame's box (`name` stands for its file).
void check_frame_box(const XyzFrame& frame, const engine::Params& params, const std::string& name);

// One particle of a frame as XyzFrameReader reads it: what the frame does not carry is 0
// (safety: NaN).
struct XyzParticle {
  long id = 0;  // the id property, or the place in the frame
  double x = 0, y = 0, vx = 0, vy = 0;
  double mass = 0, water = 0, saturation = 0, pore_pressure_ratio = 0, safety = 0;
  bool moving = false;
};

struct XyzFrameData {
  double time = -1;       // [time] Time=, the dynamics clock; -1 when absent
  double rain_time = -1;  // [time] rain_time=; -1 when absent
  long events = -1;       // events= (events so far, the one running included); -1 when absent
  XyzBox box;
  bool has_safety = false, has_saturation = false, has_mass = false;
  std::vector<XyzParticle> particles;
  long comment_line = 0;
};

// Reads an extended XYZ file one frame at a time, so a whole run's frames are never in memory.
// Errors as read_last_xyz_frame; a last frame cut short by the end of the input ends the
// reading (next() false) with a "NAME:LINE: ..." line in `warnings`.
class XyzFrameReader {
 public:
  // Numbers as written: "inf" is a factor of safety where nothing drives, so only NaN, what
  // does not parse and a position or velocity that is not finite are refused.
  enum class Numbers { kAsWritten,
                       kFinite };  // every field finite but the safety (a start frame)
  XyzFrameReader(std::istream& in, std::string name, Numbers numbers = Numbers::kAsWritten);
  // The next whole frame into `frame`; false at the end of the input.
  bool next(XyzFrameData& frame, std::vector<std::string>* warnings = nullptr);

 private:
  std::istream& in_;
  std::string name_;
  Numbers numbers_;
  long line_ = 0;
};

}  // namespace rainslide::exporter
