// Extended XYZ frames (OVITO, ASE): writing a frame and reading the last one back.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "engine/simulation.hpp"

namespace rainslide::exporter {

// One frame of the particles on the slope: species, id, pos, velo, force, mass, water, moving.
// The comment line carries the lattice (slope length x width), both clocks, scenario and seed.
void write_xyz_frame(std::ostream& out, const engine::Simulation& sim, const std::string& scenario);

// The last frame of a file written by write_xyz_frame, as particles to start a run from
// (ids renumbered 0..n-1 in file order). Throws std::invalid_argument naming file and line for
// a file that does not parse (or a count beyond engine::kSizeLimits), engine::NumericalError
// for a value that is not finite (inf, nan).
// A last frame cut short by the end of the file is skipped for the whole one before it, with a
// "FILE:LINE: ..." line in `warnings` (when given).
engine::Particles read_last_xyz_frame(const std::filesystem::path& file, double default_mass,
                                      std::vector<std::string>* warnings = nullptr);

}  // namespace rainslide::exporter
