// VTK XML PolyData and a .pvd collection, written as text so any XML reader can check them.
#include "export/vtk.hpp"

#include <cmath>
#include <ostream>

#include "export/number_format.hpp"

namespace rainslide::exporter {

namespace {

using engine::ParticleStatus;

// Opens a DataArray; `body` writes its values, one tuple a line.
template <class Body>
void data_array(std::ostream& out, const char* type, const char* name, int components, Body&& body) {
  out << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\"";
  if (components > 1) out << " NumberOfComponents=\"" << components << "\"";
  out << " format=\"ascii\">\n";
  body();
  out << "        </DataArray>\n";
}

void value(std::ostream& out, double v) {
  put_number(out, std::isinf(v) ? std::copysign(kVtkInfinity, v) : v);
}

}  // namespace

void write_vtp(std::ostream& out, const engine::Simulation& sim) {
  const auto& p = sim.particles();
  const auto& o = sim.observables();
  std::vector<int> on;  // the particles on the slope, in id order
  on.reserve(static_cast<std::size_t>(p.size()));
  for (int i = 0; i < p.size(); ++i)
    if (p.status[i] != ParticleStatus::kLeft) on.push_back(i);
  const auto each = [&](auto&& put) {
    return [&, put] {
      for (const int i : on) {
        put(i);
        out << '\n';
      }
    };
  };
  const auto scalar = [&](auto&& f) {
    return each([&, f](int i) { value(out, f(i)); });
  };
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
         "  <PolyData>\n"
         "    <FieldData>\n";
  const auto field = [&](const char* type, const char* name, double v) {
    out << "      <DataArray type=\"" << type << "\" Name=\"" << name
        << "\" NumberOfTuples=\"1\" format=\"ascii\">";
    put_number(out, v);
    out << "</DataArray>\n";
  };
  field("Float64", "TIME", o.dynamics_time);
  field("Float64", "rain_time", o.rain_time);
  field("Int64", "step", static_cast<double>(o.step));
  field("Int64", "events", static_cast<double>(sim.events().size()));
  out << "    </FieldData>\n"
      << "    <Piece NumberOfPoints=\"" << on.size() << "\" NumberOfVerts=\"" << on.size()
      << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
      << "      <PointData Scalars=\"status\" Vectors=\"velocity\">\n";
  data_array(out, "Int64", "id", 1, each([&](int i) { out << i; }));
  data_array(out, "Float64", "velocity", 3, each([&](int i) {
               value(out, p.vx[i]);
               out << ' ';
               value(out, p.vy[i]);
               out << " 0";
             }));
  data_array(out, "Float64", "mass", 1, scalar([&](int i) { return p.dry_mass[i]; }));
  data_array(out, "Float64", "water", 1, scalar([&](int i) { return p.water[i]; }));
  data_array(out, "Int32", "status", 1,
             each([&](int i) { out << (p.status[i] == ParticleStatus::kMoving ? 1 : 0); }));
  data_array(out, "Float64", "saturation", 1, scalar([&](int i) { return sim.saturation_at(i); }));
  data_array(out, "Float64", "pore_pressure_ratio", 1,
             scalar([&](int i) { return p.pore_pressure_ratio[i]; }));
  data_array(out, "Float64", "factor_of_safety", 1,
             scalar([&](int i) { return sim.factor_of_safety(i); }));
  out << "      </PointData>\n      <Points>\n";
  data_array(out, "Float64", "position", 3, each([&](int i) {
               value(out, p.x[i]);
               out << ' ';
               value(out, p.y[i]);
               out << " 0";
             }));
  out << "      </Points>\n      <Verts>\n";
  std::size_t k = 0;
  data_array(out, "Int64", "connectivity", 1, each([&](int) { out << k++; }));
  k = 0;
  data_array(out, "Int64", "offsets", 1, each([&](int) { out << ++k; }));
  out << "      </Verts>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
}

void write_pvd(std::ostream& out, const std::vector<PvdEntry>& entries) {
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
         "  <Collection>\n";
  for (const PvdEntry& e : entries) {
    out << "    <DataSet timestep=\"";
    put_number(out, e.time);
    // File names are ours (frames/frame_NNNNNN.vtp): nothing to escape.
    out << "\" group=\"\" part=\"0\" file=\"" << e.file << "\"/>\n";
  }
  out << "  </Collection>\n</VTKFile>\n";
}

}  // namespace rainslide::exporter
