// Extended XYZ: the format OVITO and ASE read, one frame per block.
#include "export/xyz.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "engine/units.hpp"
#include "export/number_format.hpp"

namespace rainslide::exporter {

namespace {

// A whole number a long holds: casting anything else to one (inf, 1e300, 2.5) is undefined, and
// a fuzzer found "inf" as an id.
bool is_whole(double v) { return std::abs(v) < 0x1p62 && v == std::floor(v); }

// A string value of the comment line, quoted: '"' and '\\' escaped, and line breaks too, so a
// scenario path with a newline cannot end the comment line early.
void put_quoted(std::ostream& out, const std::string& text) {
  out << '"';
  for (const char c : text) {
    if (c == '"' || c == '\\') out << '\\' << c;
    else if (c == '\n') out << "\\n";
    else if (c == '\r') out << "\\r";
    else out << c;
  }
  out << '"';
}

}  // namespace

void write_xyz_frame(std::ostream& out, const engine::Simulation& sim, const std::string& scenario) {
  const auto& p = sim.particles();
  const auto& o = sim.observables();
  const auto& params = sim.params();
  out << o.on_slope << '\n';
  out << "Lattice=\"" << params.slope_length << " 0 0 0 " << params.slope_width
      << " 0 0 0 1\" Properties=species:S:1:id:I:1:pos:R:3:velo:R:3:force:R:3:mass:R:1:"
         "water:R:1:moving:I:1:saturation:R:1:pore_pressure_ratio:R:1:safety:R:1 Time=";
  put_number(out, o.dynamics_time);
  out << " rain_time=";
  put_number(out, o.rain_time);
  out << " step=" << o.step << " events=" << sim.events().size() << " scenario=";
  put_quoted(out, scenario);
  out << " seed=" << params.seed << " pbc=\""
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
    // safety: Eq. 2's factor of safety, "inf" where nothing drives (flat ground).
    for (double v : {sim.saturation_at(i), p.pore_pressure_ratio[i], sim.factor_of_safety(i)}) {
      out << ' ';
      put_number(out, v);
    }
    out << '\n';
  }
}

namespace {

// Bounds on what a comment line may declare: a property of more components than this is not a
// particle field (and the sum of the counts must not wrap).
constexpr std::size_t kMaxPropertyCount = 1 << 16;

// The key=value pairs of an extended XYZ comment line, left to right. A value is a word or a
// quoted string ('\' escapes the next character); a key without '=' is a flag (value "T").
// Throws std::invalid_argument for an unterminated quote.
std::map<std::string, std::string, std::less<>> comment_pairs(const std::string& comment) {
  std::map<std::string, std::string, std::less<>> pairs;
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  std::size_t i = 0;
  const std::size_t n = comment.size();
  while (i < n) {
    while (i < n && space(comment[i])) ++i;
    if (i == n) break;
    std::string key;
    while (i < n && !space(comment[i]) && comment[i] != '=') key += comment[i++];
    if (i == n || comment[i] != '=') {
      pairs.emplace(std::move(key), "T");
      continue;
    }
    ++i;  // '='
    std::string value;
    if (i < n && comment[i] == '"') {
      ++i;
      bool closed = false;
      while (i < n) {
        const char c = comment[i++];
        if (c == '"') {
          closed = true;
          break;
        }
        if (c == '\\' && i < n) {
          const char e = comment[i++];
          value += e == 'n' ? '\n' : e == 'r' ? '\r' : e;
        } else {
          value += c;
        }
      }
      if (!closed) throw std::invalid_argument("unterminated quoted value of '" + key + "'");
    } else {
      while (i < n && !space(comment[i])) value += comment[i++];
    }
    pairs.emplace(std::move(key), std::move(value));  // the first of a repeated key counts
  }
  return pairs;
}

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

// A Properties= spec (extended XYZ's default when there is none); throws std::invalid_argument
// for a spec that is not name:type:count triples.
PropertyColumns parse_properties(const std::string& spec) {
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
    if (result.ec != std::errc() || result.ptr != c.data() + c.size() || count == 0 ||
        count > kMaxPropertyCount)
      throw std::invalid_argument("Properties '" + spec + "': count '" + c + "' of '" + parts[k] +
                                  "' is not an integer in [1, " +
                                  std::to_string(kMaxPropertyCount) + "]");
    if (!columns.slots.emplace(parts[k], PropertyColumns::Slot{columns.fields, count}).second)
      throw std::invalid_argument("Properties '" + spec + "': '" + parts[k] + "' is named twice");
    columns.fields += count;
  }
  return columns;
}

// The numbers of a whitespace-separated value (Lattice, Origin); nullopt when one is not a
// finite number or there are not `count` of them.
std::optional<std::vector<double>> numbers(const std::string& value, std::size_t count) {
  std::vector<double> out;
  std::istringstream words(value);
  for (std::string w; words >> w;) {
    double v = 0;
    const auto result = std::from_chars(w.data(), w.data() + w.size(), v);
    if (result.ec != std::errc() || result.ptr != w.data() + w.size() || !std::isfinite(v))
      return std::nullopt;
    out.push_back(v);
  }
  if (out.size() != count) return std::nullopt;
  return out;
}

// Lattice, Origin and pbc of a comment line; throws std::invalid_argument saying what a
// rainslide slope needs of them.
XyzBox parse_box(const std::map<std::string, std::string, std::less<>>& pairs) {
  XyzBox box;
  if (const auto it = pairs.find("Lattice"); it != pairs.end()) {
    const auto v = numbers(it->second, 9);
    if (!v)
      throw std::invalid_argument("Lattice=\"" + it->second +
                                  "\" is not 9 finite numbers (three cell vectors)");
    const auto& a = *v;
    // The slope is a rectangle with its length along x and its width along y.
    if (!(a[0] > 0) || a[1] != 0 || a[2] != 0 || a[3] != 0 || !(a[4] > 0) || a[5] != 0)
      throw std::invalid_argument(
          "Lattice=\"" + it->second +
          "\": a slope is a rectangle along x and y, \"L 0 0 0 W 0 ...\" with L, W > 0");
    box.lattice = std::array<double, 2>{a[0], a[4]};
  }
  if (const auto it = pairs.find("Origin"); it != pairs.end()) {
    const auto v = numbers(it->second, 3);
    if (!v) throw std::invalid_argument("Origin=\"" + it->second + "\" is not 3 finite numbers");
    if ((*v)[0] != 0 || (*v)[1] != 0)
      throw std::invalid_argument("Origin=\"" + it->second +
                                  "\": the slope starts at x = y = 0 (move the frame there)");
  }
  if (const auto it = pairs.find("pbc"); it != pairs.end()) {
    std::vector<bool> flags;
    std::istringstream words(it->second);
    for (std::string w; words >> w;) {
      if (w == "T" || w == "True" || w == "true" || w == "1") flags.push_back(true);
      else if (w == "F" || w == "False" || w == "false" || w == "0") flags.push_back(false);
      else flags.clear(), flags.resize(4);  // not a flag: refused below
    }
    if (flags.size() != 3)
      throw std::invalid_argument("pbc=\"" + it->second + "\" is not three flags T or F (x y z)");
    box.periodic = std::array<bool, 2>{flags[0], flags[1]};
  }
  return box;
}

std::string flag(bool periodic) { return periodic ? "T" : "F"; }

}  // namespace

XyzFrame read_last_xyz_frame(std::istream& in, const std::string& name, double default_mass,
                             std::vector<std::string>* warnings) {
  XyzFrameReader reader(in, name, XyzFrameReader::Numbers::kFinite);
  XyzFrameData frame, last;
  std::vector<std::string> torn;
  bool any = false;
  while (reader.next(frame, &torn)) {
    std::swap(frame, last);
    any = true;
  }
  // A frame cut short at the end of the file (a run killed mid-write) gives way to the last
  // whole one before it, with a warning; with no whole frame it is an error.
  if (!torn.empty()) {
    if (!any) throw std::invalid_argument(torn.front() + " (the file ends mid-frame, as a run "
                                                         "killed mid-write leaves it)");
    if (warnings)
      for (const auto& w : torn) warnings->push_back(w + "; starting from the frame before it");
  }
  if (!any || last.particles.empty()) throw std::invalid_argument(name + ": no frame with particles");
  XyzFrame out;
  out.box = last.box;
  out.comment_line = last.comment_line;
  engine::Particles& particles = out.particles;
  particles.resize(static_cast<int>(last.particles.size()));
  for (std::size_t k = 0; k < last.particles.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    const XyzParticle& p = last.particles[k];
    particles.x[i] = p.x;
    particles.y[i] = p.y;
    particles.vx[i] = p.vx;
    particles.vy[i] = p.vy;
    particles.dry_mass[i] = last.has_mass ? p.mass : default_mass;
    particles.water[i] = p.water;
    particles.pore_pressure_ratio[i] = p.pore_pressure_ratio;
    particles.status[i] = p.moving ? engine::ParticleStatus::kMoving : engine::ParticleStatus::kResting;
  }
  return out;
}

engine::Particles read_last_xyz_frame(const std::filesystem::path& file, double default_mass,
                                      std::vector<std::string>* warnings) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument(file.string() + ": cannot open");
  return read_last_xyz_frame(in, file.string(), default_mass, warnings).particles;
}

void check_frame_box(const XyzFrame& frame, const engine::Params& params, const std::string& name) {
  const std::string where = name + ":" + std::to_string(frame.comment_line) + ": ";
  // The writer prints the slope with put_number (shortest round trip): equal means equal, up to
  // what another tool's own formatting may round.
  const auto same = [](double a, double b) {
    return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b));
  };
  if (const auto& l = frame.box.lattice;
      l && (!same((*l)[0], params.slope_length) || !same((*l)[1], params.slope_width))) {
    std::ostringstream m;
    // Shortest round-trip numbers: two lengths that differ show as different.
    const auto text = [](double v) {
      std::ostringstream t;
      put_number(t, v);
      return t.str();
    };
    m << where << "the frame's Lattice is a slope of " << text((*l)[0]) << " x " << text((*l)[1])
      << ", the run's is slope_length = " << text(params.slope_length)
      << ", slope_width = " << text(params.slope_width)
      << ": run with --set slope_length=" << text((*l)[0]) << " --set slope_width=" << text((*l)[1])
      << " (or the scenario the frame came from)";
    throw std::invalid_argument(m.str());
  }
  if (const auto& p = frame.box.periodic) {
    const bool downslope = params.downslope == engine::DownslopeBoundary::kPeriodic;
    const bool lateral = params.lateral == engine::LateralBoundary::kPeriodic;
    if ((*p)[0] != downslope || (*p)[1] != lateral)
      throw std::invalid_argument(
          where + "the frame's pbc=\"" + flag((*p)[0]) + " " + flag((*p)[1]) +
          " ...\" (x downslope, y lateral) is not the run's boundaries (downslope " +
          (downslope ? "periodic" : "open") + ", lateral " +
          (lateral ? "periodic" : "not periodic") + "): run with --set downslope=" +
          ((*p)[0] ? "periodic" : "open") + " --set lateral=" + ((*p)[1] ? "periodic" : "open") +
          " (or the scenario the frame came from)");
  }
}

engine::Particles read_start_frame(const std::filesystem::path& file, const engine::Params& params,
                                   std::vector<std::string>* warnings) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument(file.string() + ": cannot open");
  XyzFrame frame = read_last_xyz_frame(in, file.string(), params.mass, warnings);
  check_frame_box(frame, params, file.string());
  return std::move(frame.particles);
}

XyzFrameReader::XyzFrameReader(std::istream& in, std::string name, Numbers numbers)
    : in_(in), name_(std::move(name)), numbers_(numbers) {}

bool XyzFrameReader::next(XyzFrameData& frame, std::vector<std::string>* warnings) {
  std::string line;
  const auto where = [&] { return name_ + ":" + std::to_string(line_) + ": "; };
  const auto fail = [&](const std::string& why) { throw std::invalid_argument(where() + why); };
  // A frame cut short by the end of the input (a run still writing, or killed mid-write) ends
  // the reading with a warning; the frames before it stand.
  const auto torn = [&](const std::string& why) {
    if (!in_.eof()) fail(why);
    if (warnings) warnings->push_back(where() + why + ": the last frame is incomplete, left out");
    return false;
  };
  do {
    if (!std::getline(in_, line)) return false;
    ++line_;
  } while (line.find_first_not_of(" \t\r") == std::string::npos);
  long count = 0;
  try {
    std::size_t used = 0;
    count = std::stol(line, &used);
    if (line.find_first_not_of(" \t\r", used) != std::string::npos) throw std::invalid_argument("");
  } catch (const std::exception&) {
    fail("expected the particle count of a frame, not '" + line.substr(0, 40) + "'");
  }
  if (count < 0) fail("negative particle count");
  try {
    engine::check_particle_count(count, "the frame's particle count");
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
  if (!std::getline(in_, line)) return torn("missing comment line");
  ++line_;
  std::vector<XyzParticle> storage = std::move(frame.particles);  // reused: no allocation per frame
  storage.clear();
  frame = XyzFrameData{};
  frame.particles = std::move(storage);
  frame.comment_line = line_;
  PropertyColumns columns;
  try {
    const auto pairs = comment_pairs(line);
    const auto spec = pairs.find("Properties");
    columns = parse_properties(spec == pairs.end() ? "species:S:1:pos:R:3" : spec->second);
    frame.box = parse_box(pairs);
    const auto real = [&](const char* key, double& out) {
      const auto it = pairs.find(key);
      if (it == pairs.end()) return;
      const auto v = numbers(it->second, 1);
      if (!v) fail(std::string(key) + "=" + it->second + " is not a finite number");
      out = v->front();
    };
    real("Time", frame.time);
    real("rain_time", frame.rain_time);
    double events = -1;
    real("events", events);
    if (!is_whole(events)) fail("events=" + pairs.find("events")->second + " is not a whole number");
    frame.events = static_cast<long>(events);
  } catch (const std::invalid_argument& e) {
    if (std::string_view(e.what()).starts_with(name_)) throw;
    fail(e.what());
  }
  const auto* pos = columns.find("pos");
  if (!pos || pos->count < 2) fail("Properties has no pos of 2 or 3 components");
  const auto* id = columns.find("id");
  const auto* velo = columns.find("velo");
  const auto* mass = columns.find("mass");
  const auto* water = columns.find("water");
  const auto* moving = columns.find("moving");
  const auto* saturation = columns.find("saturation");
  const auto* pressure = columns.find("pore_pressure_ratio");
  const auto* safety = columns.find("safety");
  frame.has_safety = safety != nullptr;
  frame.has_saturation = saturation != nullptr;
  frame.has_mass = mass != nullptr;
  // The count is the file's word: storage grows with the lines that are there.
  frame.particles.reserve(std::min<std::size_t>(static_cast<std::size_t>(count), 1 << 16));
  std::vector<std::string> fields;
  for (long k = 0; k < count; ++k) {
    if (!std::getline(in_, line) || in_.eof()) {
      line_ += in_.eof() && !line.empty();
      return torn("frame ends early");
    }
    ++line_;
    std::istringstream words(line);
    fields.clear();
    for (std::string w; words >> w;) fields.push_back(std::move(w));
    if (fields.size() < columns.fields)
      fail("malformed particle line: " + std::to_string(fields.size()) +
           " fields, Properties names " + std::to_string(columns.fields));
    // Numbers as the reader was asked to take them (XyzFrameReader::Numbers).
    const auto value = [&](const PropertyColumns::Slot* slot, std::size_t component,
                           double fallback) {
      if (!slot || component >= slot->count) return fallback;
      const std::string& f = fields[slot->first + component];
      double v = 0;
      const auto result = std::from_chars(f.data(), f.data() + f.size(), v);
      if (result.ec != std::errc() || result.ptr != f.data() + f.size() ||
          (std::isnan(v) && numbers_ == Numbers::kAsWritten))
        fail("malformed particle line: '" + f + "' is not a number");
      if (numbers_ == Numbers::kFinite && slot != safety && !std::isfinite(v))
        throw engine::NumericalError(where() + "'" + f + "' is not a finite number");
      return v;
    };
    XyzParticle p;
    const double id_value = value(id, 0, static_cast<double>(k));
    if (!is_whole(id_value))
      fail("malformed particle line: id '" + fields[id->first] + "' is not a whole number");
    p.id = static_cast<long>(id_value);
    p.x = value(pos, 0, 0);
    p.y = value(pos, 1, 0);
    p.vx = value(velo, 0, 0);
    p.vy = value(velo, 1, 0);
    p.mass = value(mass, 0, 0);
    p.water = value(water, 0, 0);
    p.saturation = value(saturation, 0, 0);
    p.pore_pressure_ratio = value(pressure, 0, 0);
    p.safety = value(safety, 0, std::numeric_limits<double>::quiet_NaN());
    p.moving = value(moving, 0, 0) != 0;
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.vx) || !std::isfinite(p.vy))
      throw engine::NumericalError(where() + "a position or velocity is not a finite number");
    frame.particles.push_back(p);
  }
  return true;
}

}  // namespace rainslide::exporter
