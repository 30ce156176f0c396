// Extended XYZ: the format OVITO and ASE read, one frame per block.
#include "export/xyz.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "export/number_format.hpp"

namespace rainslide::exporter {

void write_xyz_frame(std::ostream& out, const engine::Simulation& sim, const std::string& scenario) {
  const auto& p = sim.particles();
  const auto& o = sim.observables();
  const auto& params = sim.params();
  out << o.on_slope << '\n';
  out << "Lattice=\"" << params.slope_length << " 0 0 0 " << params.slope_width
      << " 0 0 0 1\" Properties=species:S:1:id:I:1:pos:R:3:velo:R:3:force:R:3:mass:R:1:"
         "water:R:1:moving:I:1 Time=";
  put_number(out, o.dynamics_time);
  out << " rain_time=";
  put_number(out, o.rain_time);
  out << " step=" << o.step << " scenario=\"" << scenario << "\" seed=" << params.seed
      << " pbc=\"" << (params.downslope == engine::DownslopeBoundary::kPeriodic ? 'T' : 'F') << ' '
      << (params.lateral == engine::LateralBoundary::kPeriodic ? 'T' : 'F') << " F\"\n";
  for (int i = 0; i < p.size(); ++i) {
    if (p.status[i] == engine::ParticleStatus::kLeft) continue;
    out << "P " << i;
    for (double v : {p.x[i], p.y[i], 0.0, p.vx[i], p.vy[i], 0.0, p.fx[i], p.fy[i], 0.0,
                     p.dry_mass[i], p.water[i]}) {
      out << ' ';
      put_number(out, v);
    }
    out << ' ' << (p.status[i] == engine::ParticleStatus::kMoving ? 1 : 0) << '\n';
  }
}

engine::Particles read_last_xyz_frame(const std::filesystem::path& file, double default_mass) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open");
  struct Row {
    double x, y, vx, vy, mass, water;
    bool moving;
  };
  std::vector<Row> last;
  std::string line;
  long line_number = 0;
  auto fail = [&](const std::string& why) {
    throw std::runtime_error(file.string() + ":" + std::to_string(line_number) + ": " + why);
  };
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    long count = 0;
    try {
      count = std::stol(line);
    } catch (const std::exception&) {
      fail("expected the particle count of a frame");
    }
    if (count < 0) fail("negative particle count");
    if (!std::getline(in, line)) fail("missing comment line");
    ++line_number;
    const bool has_mass = line.find("mass:R:1") != std::string::npos;
    std::vector<Row> frame;
    frame.reserve(static_cast<std::size_t>(count));
    for (long k = 0; k < count; ++k) {
      if (!std::getline(in, line)) fail("frame ends early");
      ++line_number;
      std::istringstream fields(line);
      std::string species;
      long id = 0;
      double z = 0, vz = 0, fx = 0, fy = 0, fz = 0;
      Row r{0, 0, 0, 0, default_mass, 0, false};
      int moving = 0;
      fields >> species >> id >> r.x >> r.y >> z >> r.vx >> r.vy >> vz >> fx >> fy >> fz;
      if (has_mass) fields >> r.mass >> r.water >> moving;
      if (!fields) fail("malformed particle line");
      r.moving = moving != 0;
      frame.push_back(r);
    }
    last = std::move(frame);
  }
  if (last.empty()) throw std::runtime_error(file.string() + ": no frame with particles");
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
    particles.status[i] =
        last[k].moving ? engine::ParticleStatus::kMoving : engine::ParticleStatus::kResting;
  }
  return particles;
}

}  // namespace rainslide::exporter
