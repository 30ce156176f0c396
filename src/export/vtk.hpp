// VTK XML frames for ParaView: one PolyData file (.vtp) a frame, a collection (.pvd) with times.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "engine/simulation.hpp"

namespace rainslide::exporter {

// The particles on the slope as VTK XML PolyData (ASCII): points (x, y, 0), one vertex cell
// each (so ParaView draws them as they are), point data id, velocity (3 components), mass (dry),
// water, status (0 resting, 1 moving), saturation, pore_pressure_ratio, factor_of_safety
// (Eq. 2; +inf, where nothing drives, is written as kVtkInfinity: VTK's ASCII reader takes no
// "inf"), and field data TIME (dynamics clock), rain_time, step, events.
void write_vtp(std::ostream& out, const engine::Simulation& sim);
inline constexpr double kVtkInfinity = 1e30;

struct PvdEntry {
  double time = 0;   // [time] dynamics clock
  std::string file;  // relative to the .pvd
};
// A ParaView collection: `paraview frames.pvd` opens every frame on its time slider.
void write_pvd(std::ostream& out, const std::vector<PvdEntry>& entries);

}  // namespace rainslide::exporter
