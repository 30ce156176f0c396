// Fuzz target: the extended XYZ readers (animate's frame by frame, --from's last frame), then a
// few steps of a small slope from the frame.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "engine/params.hpp"
#include "engine/simulation.hpp"
#include "export/xyz.hpp"

using namespace rainslide;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  engine::Params params = engine::preset("sim1");
  params.grid_nx = 4;
  params.grid_ny = 4;
  params.slope_length = 8;
  params.slope_width = 8;
  params.toe = -1;
  // A step that cannot be integrated fails after this many sub-steps, not 100 000: the
  // failure is what is fuzzed, its slowness would read as a hang.
  params.max_substeps = 1000;
  std::vector<std::string> warnings;
  // Frame by frame as `animate` reads them: the same two kinds of error, nothing else.
  try {
    exporter::XyzFrameReader reader(in, "fuzz.xyz");
    exporter::XyzFrameData frame;
    while (reader.next(frame, &warnings)) {
    }
  } catch (const std::invalid_argument&) {
  } catch (const engine::NumericalError&) {
  }
  in.clear();
  in.seekg(0);
  // What --from may answer: a parse error (exit 2), a value past a double (exit 4). Anything
  // else escaping (bad_alloc, out_of_range, a crash) is a finding.
  try {
    const exporter::XyzFrame frame =
        exporter::read_last_xyz_frame(in, "fuzz.xyz", params.mass, &warnings);
    // A small slope of the frame's own box, so that the start from it is fuzzed too.
    if (const auto& l = frame.box.lattice; l && (*l)[0] <= 64 && (*l)[1] <= 64) {
      params.slope_length = (*l)[0];
      params.slope_width = (*l)[1];
    }
    if (const auto& p = frame.box.periodic) {
      params.downslope =
          (*p)[0] ? engine::DownslopeBoundary::kPeriodic : engine::DownslopeBoundary::kOpenBelow;
      params.lateral =
          (*p)[1] ? engine::LateralBoundary::kPeriodic : engine::LateralBoundary::kOpen;
    }
    exporter::check_frame_box(frame, params, "fuzz.xyz");
    if (frame.particles.size() > 64) return 0;  // the reader is the target, not the engine
    engine::Simulation sim(params, frame.particles);
    for (int k = 0; k < 5; ++k) sim.step();
  } catch (const std::invalid_argument&) {
  } catch (const engine::NumericalError&) {
  }
  return 0;
}
