// Extended XYZ: the format OVITO and ASE read, one frame per block.
#include "export/xyz.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "engine/units.hpp"
#include "export/number_format.hpp"

namespace rainslide::exporter {

void write_xyz_frame(std::ostream& out, const engine::Simulation& sim, const std::string& scenario) {
  const auto& p = sim.particles();
  const auto& o = sim.observables();
  const auto& params = sim.params();
  out << o.on_slope << '\n';
  out << "Lattice=\"" << params.slope_length << " 0 0 0 " << params.slope_width
      << " 0 0 0 1\" Properties=species:S:1:id:I:1:pos:R:3:velo:R:3:force:R:3:mass:R:1:"
         "water:R:1:moving:I:1:saturation:R:1:pore_pressure_ratio:R:1 Time=";
  put_number(out, o.dynamics_time);
  out << " rain_time=";
  put_number(out, o.rain_time);
  out << " step=" << o.step << " scenario=\"" << scenario << "\" seed=" << params.seed << " pbc=\""
      << (params.downslope == engine::DownslopeBoundary::kPeriodic ? 'T' : 'F') << ' '
      << (params.lateral == engine::LateralBoundary::kPeriodic ? 'T' : 'F') << " F\""
      << " units=\"" << engine::units_name(params.units) << "\"\n";
  for (int i = 0; i < p.size(); ++i) {
    if (p.status[i] == engine::ParticleStatus::kLeft) continue;
    out << "P " << i;
    for (double v : {p.x[i], p.y[i], 0.0, p.vx[i], p.vy[i], 0.0, p.fx[i], p.fy[i], 0.0,
                     p.dry_mass[i], p.water[i]}) {
      out << ' ';
      put_number(out, v);
    }
    out << ' ' << (p.status[i] == engine::ParticleStatus::kMoving ? 1 : 0);
    for (double v : {sim.saturation_at(i), p.pore_pressure_ratio[i]}) {
      out << ' ';
      put_number(out, v);
    }
    out << '\n';
  }
}

namespace {

// Where each property of a Properties=name:type:count:... spec sits on a particle line.
struct PropertyColumns {
  struct Slot {
    std::size_t first = 0, count = 0;
  };
  std::map<std::string, Slot, std::less<>> slots;
  std::size_t fields = 0;
  [[nodiscard]] const Slot* find(std::string_view name) const {
    const auto it = slots.find(name);
    return it == slots.end() ? nullptr : &it->second;
  }
};

// The Properties= value of a comment line (extended XYZ's default when there is none); throws
// std::invalid_argument for a spec that is not name:type:count triples.
PropertyColumns parse_properties(const std::string& comment) {
  std::string spec = "species:S:1:pos:R:3";
  const std::string key = "Properties=";
  for (std::size_t at = comment.find(key); at != std::string::npos;
       at = comment.find(key, at + 1)) {
    if (at > 0 && !std::isspace(static_cast<unsigned char>(comment[at - 1]))) continue;
    std::size_t begin = at + key.size(), end = 0;
    if (begin < comment.size() && comment[begin] == '"') {
      end = comment.find('"', ++begin);
      if (end == std::string::npos) throw std::invalid_argument("unterminated Properties value");
    } else {
      end = comment.find_first_of(" \t", begin);
      if (end == std::string::npos) end = comment.size();
    }
    spec = comment.substr(begin, end - begin);
    break;
  }
  PropertyColumns columns;
  std::vector<std::string> parts;
  for (std::size_t begin = 0;;) {
    const std::size_t end = spec.find(':', begin);
    parts.push_back(spec.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  if (parts.size() % 3 != 0)
    throw std::invalid_argument("Properties '" + spec + "' is not name:type:count triples");
  for (std::size_t k = 0; k < parts.size(); k += 3) {
    std::size_t count = 0;
    const auto& c = parts[k + 2];
    const auto result = std::from_chars(c.data(), c.data() + c.size(), count);
    if (result.ec != std::errc() || result.ptr != c.data() + c.size() || count == 0)
      throw std::invalid_argument("Properties '" + spec + "': count '" + c + "' of '" + parts[k] +
                                  "' is not a positive integer");
    columns.slots[parts[k]] = {columns.fields, count};
    columns.fields += count;
  }
  return columns;
}

}  // namespace

engine::Particles read_last_xyz_frame(const std::filesystem::path& file, double default_mass,
                                      std::vector<std::string>* warnings) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument(file.string() + ": cannot open");
  struct Row {
    double x, y, vx, vy, mass, water, pore_pressure_ratio;
    bool moving;
  };
  std::vector<Row> last;
  std::string line;
  long line_number = 0;
  auto where = [&] { return file.string() + ":" + std::to_string(line_number) + ": "; };
  auto fail = [&](const std::string& why) { throw std::invalid_argument(where() + why); };
  // A frame cut short at the end of the file (a run killed mid-write) gives way to the last
  // whole one before it, with a warning; anywhere else, or with no whole frame, it is an error.
  auto torn = [&](const std::string& why) {
    if (!in.eof()) fail(why);
    if (last.empty()) fail(why + " (the file ends mid-frame, as a run killed mid-write leaves it)");
    if (warnings)
      warnings->push_back(where() + why + ": the last frame is incomplete; starting from the "
                                          "frame before it");
  };
  bool complete = true;
  while (complete && std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    long count = 0;
    try {
      count = std::stol(line);
    } catch (const std::exception&) {
      fail("expected the particle count of a frame");
    }
    if (count < 0) fail("negative particle count");
    // Before anything is reserved: a count line is the file's word, not a size to trust.
    try {
      engine::check_particle_count(count, "the frame's particle count");
    } catch (const std::invalid_argument& e) {
      fail(e.what());
    }
    if (!std::getline(in, line)) {
      torn("missing comment line");
      break;
    }
    ++line_number;
    // Properties by name, so files with more (or fewer) of them read as well; what a frame does
    // not carry takes its default (mass: default_mass; water, r_u, velocity: 0; resting).
    PropertyColumns columns;
    try {
      columns = parse_properties(line);
    } catch (const std::invalid_argument& e) {
      fail(e.what());
    }
    const auto* pos = columns.find("pos");
    if (!pos || pos->count < 2) fail("Properties has no pos of 2 or 3 components");
    const auto* velo = columns.find("velo");
    const auto* mass = columns.find("mass");
    const auto* water = columns.find("water");
    const auto* moving = columns.find("moving");
    const auto* pressure = columns.find("pore_pressure_ratio");
    std::vector<Row> frame;
    frame.reserve(static_cast<std::size_t>(count));
    std::vector<std::string> fields;
    for (long k = 0; k < count; ++k) {
      // A line without its '\n' at the end of the file was cut mid-write.
      if (!std::getline(in, line) || in.eof()) {
        line_number += in.eof() && !line.empty();
        torn("frame ends early");
        complete = false;
        break;
      }
      ++line_number;
      std::istringstream words(line);
      fields.clear();
      for (std::string w; words >> w;) fields.push_back(std::move(w));
      if (fields.size() < columns.fields)
        fail("malformed particle line: " + std::to_string(fields.size()) +
             " fields, Properties "
             "names " +
             std::to_string(columns.fields));
      const auto real = [&](const PropertyColumns::Slot* slot, std::size_t component,
                            double fallback) {
        if (!slot) return fallback;
        const std::string& f = fields[slot->first + component];
        double v = 0;
        const auto result = std::from_chars(f.data(), f.data() + f.size(), v);
        if (result.ec != std::errc() || result.ptr != f.data() + f.size())
          fail("malformed particle line: '" + f + "' is not a number");
        if (!std::isfinite(v))
          throw engine::NumericalError(where() + "'" + f + "' is not a finite number");
        return v;
      };
      Row r{};
      r.x = real(pos, 0, 0);
      r.y = real(pos, 1, 0);
      r.vx = real(velo, 0, 0);
      r.vy = velo && velo->count > 1 ? real(velo, 1, 0) : 0.0;
      r.mass = real(mass, 0, default_mass);
      r.water = real(water, 0, 0);
      r.pore_pressure_ratio = real(pressure, 0, 0);
      r.moving = real(moving, 0, 0) != 0;
      frame.push_back(r);
    }
    if (complete) last = std::move(frame);
  }
  if (last.empty()) throw std::invalid_argument(file.string() + ": no frame with particles");
  engine::Particles particles;
  particles.resize(static_cast<int>(last.size()));
  for (std::size_t k = 0; k < last.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    particles.x[i] = last[k].x;
    particles.y[i] = last[k].y;
    particles.vx[i] = last[k].vx;
    particles.vy[i] = last[k].vy;
    particles.dry_mass[i] = last[k].mass;
    particles.water[i] = last[k].water;
    particles.pore_pressure_ratio[i] = last[k].pore_pressure_ratio;
    particles.status[i] =
        last[k].moving ? engine::ParticleStatus::kMoving : engine::ParticleStatus::kResting;
  }
  return particles;
}

}  // namespace rainslide::exporter
