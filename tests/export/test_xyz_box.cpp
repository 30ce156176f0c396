// The slope an extended XYZ frame declares (Lattice, Origin, pbc): frames as OVITO and ASE
// write them, frames of another slope refused for --from, and the writer's own box read back.
#include <catch2/catch.hpp>
#include <sstream>
#include <string>

#include "engine/params.hpp"
#include "engine/simulation.hpp"
#include "export/xyz.hpp"
#include "run_fixture.hpp"

using namespace rainslide;
using Catch::Matchers::Contains;

namespace {

exporter::XyzFrame read(const std::string& text) {
  std::istringstream in(text);
  return exporter::read_last_xyz_frame(in, "f.xyz", 0.25);
}

// An 8 x 6 slope, open at the foot and on the sides.
engine::Params eight_by_six() {
  engine::Params p;
  p.grid_nx = 4;
  p.grid_ny = 3;
  p.slope_length = 8;
  p.slope_width = 6;
  p.toe = -1;
  return p;
}

}  // namespace

TEST_CASE("a frame as OVITO writes it: Lattice, Origin, its own property names", "[export][xyz]") {
  // OVITO's "File > Export > XYZ (extended)": Lattice with a third vector, Origin, and its
  // names for the properties (Position written as pos, Velocity as velo, Mass as mass).
  const auto frame = read(
      "3\n"
      "Lattice=\"8.0 0.0 0.0 0.0 6.0 0.0 0.0 0.0 2.0\" Origin=\"0.0 0.0 -1.0\" "
      "Properties=species:S:1:pos:R:3:velo:R:3:mass:R:1\n"
      "Si 0.5 0.5 0 0.25 0 0 0.001\n"
      "Si 1.5 2.5 0 0 0 0 0.002\n"
      "Si 7.5 5.5 0 0 0 0 0.003\n");
  REQUIRE(frame.particles.size() == 3);
  REQUIRE(frame.box.lattice);
  CHECK((*frame.box.lattice)[0] == 8.0);
  CHECK((*frame.box.lattice)[1] == 6.0);
  CHECK_FALSE(frame.box.periodic);
  CHECK(frame.comment_line == 2);
  CHECK(frame.particles.y[1] == 2.5);
  CHECK(frame.particles.vx[0] == 0.25);
  CHECK(frame.particles.dry_mass[2] == 0.003);
  CHECK(frame.particles.water[2] == 0.0);
}

TEST_CASE("a frame as ASE writes it: pbc flags, species and pos only", "[export][xyz]") {
  // ase.io.write(..., format="extxyz") of Atoms with cell [8, 6, 0] and pbc [True, False, False].
  const auto frame = read(
      "2\n"
      "Lattice=\"8.0 0.0 0.0 0.0 6.0 0.0 0.0 0.0 0.0\" Properties=species:S:1:pos:R:3 "
      "pbc=\"T F F\"\n"
      "H        0.50000000       0.50000000       0.00000000\n"
      "H        3.50000000       1.25000000       0.00000000\n");
  REQUIRE(frame.particles.size() == 2);
  REQUIRE(frame.box.periodic);
  CHECK((*frame.box.periodic)[0]);
  CHECK_FALSE((*frame.box.periodic)[1]);
  CHECK(frame.particles.x[1] == 3.5);
  CHECK(frame.particles.dry_mass[1] == 0.25);  // the default mass: ASE wrote none
  CHECK(frame.particles.status[0] == engine::ParticleStatus::kResting);
  engine::Params p = eight_by_six();
  p.downslope = engine::DownslopeBoundary::kPeriodic;
  CHECK_NOTHROW(exporter::check_frame_box(frame, p, "f.xyz"));
}

TEST_CASE("a Lattice, Origin or pbc that is no slope is refused with what a slope needs",
          "[export][xyz]") {
  const auto with = [](const std::string& keys) {
    return "1\n" + keys + " Properties=species:S:1:pos:R:3\nP 1 1 0\n";
  };
  CHECK_THROWS_WITH(read(with("Lattice=\"8 0 0 0 6 0\"")),
                    Contains("f.xyz:2: ") && Contains("is not 9 finite numbers"));
  CHECK_THROWS_WITH(read(with("Lattice=\"8 1 0 0 6 0 0 0 1\"")),
                    Contains("a slope is a rectangle along x and y"));
  CHECK_THROWS_WITH(read(with("Lattice=\"8 0 0 0 -6 0 0 0 1\"")),
                    Contains("a slope is a rectangle along x and y"));
  CHECK_THROWS_WITH(read(with("Lattice=\"8 0 0 0 nan 0 0 0 1\"")),
                    Contains("is not 9 finite numbers"));
  CHECK_THROWS_WITH(read(with("Origin=\"1 0 0\"")), Contains("the slope starts at x = y = 0"));
  CHECK_THROWS_WITH(read(with("pbc=\"T F\"")), Contains("pbc=\"T F\" is not three flags"));
  CHECK_THROWS_WITH(read(with("pbc=\"T F yes\"")), Contains("is not three flags"));
  CHECK_THROWS_WITH(read(with("Lattice=\"8 0 0 0 6 0 0 0 1")), Contains("unterminated"));
}

TEST_CASE("a start frame (--from) of another slope is refused, naming both and the --set to match",
          "[export][xyz]") {
  const auto dir = test::scratch_dir("xyz-box");
  const engine::Params p = eight_by_six();
  test::write_text(dir / "ten.xyz",
                   "1\nLattice=\"10 0 0 0 5 0 0 0 1\" Properties=species:S:1:pos:R:3\nP 1 1 1\n");
  CHECK_THROWS_AS(exporter::read_start_frame(dir / "ten.xyz", p), std::invalid_argument);
  CHECK_THROWS_WITH(exporter::read_start_frame(dir / "ten.xyz", p),
                    Contains("ten.xyz:2: the frame's Lattice is a slope of 10 x 5") &&
                        Contains("slope_length = 8, slope_width = 6") &&
                        Contains("--set slope_length=10 --set slope_width=5"));
  test::write_text(dir / "wraps.xyz",
                   "1\nLattice=\"8 0 0 0 6 0 0 0 1\" pbc=\"F T F\" "
                   "Properties=species:S:1:pos:R:3\nP 1 1 1\n");
  CHECK_THROWS_WITH(
      exporter::read_start_frame(dir / "wraps.xyz", p),
      Contains("wraps.xyz:2: the frame's pbc=\"F T ...\"") && Contains("--set lateral=periodic"));
  engine::Params periodic = p;
  periodic.lateral = engine::LateralBoundary::kPeriodic;
  CHECK(exporter::read_start_frame(dir / "wraps.xyz", periodic).size() == 1);
  // A wall is not periodic either: pbc F matches it.
  engine::Params walls = p;
  walls.lateral = engine::LateralBoundary::kWall;
  test::write_text(dir / "walls.xyz",
                   "1\nLattice=\"8 0 0 0 6 0 0 0 1\" pbc=\"F F F\" "
                   "Properties=species:S:1:pos:R:3\nP 1 1 1\n");
  CHECK(exporter::read_start_frame(dir / "walls.xyz", walls).size() == 1);
  // Without Lattice and pbc there is nothing to compare: the frame's positions decide.
  test::write_text(dir / "bare.xyz", "1\nProperties=species:S:1:pos:R:3\nP 1 1 1\n");
  CHECK(exporter::read_start_frame(dir / "bare.xyz", p).size() == 1);
}

TEST_CASE("the writer's Lattice and pbc are the run's slope and boundaries", "[export][xyz]") {
  engine::Params p = eight_by_six();
  p.lateral = engine::LateralBoundary::kPeriodic;
  const engine::Simulation sim(p);
  std::ostringstream out;
  // A scenario name with a quote, a key of its own and a line break stays one quoted value.
  exporter::write_xyz_frame(out, sim, "odd \"name\" Properties=x:R:1\nnext");
  const auto frame = read(out.str());
  REQUIRE(frame.particles.size() == 12);
  REQUIRE(frame.box.lattice);
  CHECK((*frame.box.lattice)[0] == p.slope_length);
  CHECK((*frame.box.lattice)[1] == p.slope_width);
  REQUIRE(frame.box.periodic);
  CHECK_FALSE((*frame.box.periodic)[0]);  // the foot is open
  CHECK((*frame.box.periodic)[1]);
  CHECK(frame.particles.x[11] == sim.particles().x[11]);
  CHECK_NOTHROW(exporter::check_frame_box(frame, p, "f.xyz"));
}

TEST_CASE("a Properties count that would wrap the field index is refused", "[export][xyz]") {
  // The counts are summed into field indices: one near 2^64 wrapped them, and a particle line
  // was read past its end.
  CHECK_THROWS_WITH(read("1\nProperties=species:S:1:pos:R:18446744073709551615:x:R:2\nP 1 1 0\n"),
                    Contains("f.xyz:2: ") && Contains("is not an integer in [1, 65536]"));
  CHECK_THROWS_WITH(read("1\nProperties=species:S:1:pos:R:3:pos:R:2\nP 1 1 0 1 1\n"),
                    Contains("'pos' is named twice"));
}

TEST_CASE("a start frame with two particles on one spot is a numerical failure, not a NaN run",
          "[export][xyz]") {
  // Found by fuzzing (fuzz/corpus/xyz/finding-coincident-particles.xyz): their pair force was
  // 0/0 and the first step put a NaN position into the linked cells.
  const engine::Params p = eight_by_six();
  const auto pair = [](const char* second) {
    return read(std::string("2\nProperties=species:S:1:pos:R:2:moving:I:1\nP 1.5 0.5 1\nP ") +
                second + " 1\n");
  };
  const auto same = pair("1.5 0.5");
  CHECK_THROWS_AS(engine::Simulation(p, same.particles), engine::NumericalError);
  CHECK_THROWS_WITH(engine::Simulation(p, same.particles),
                    Contains("initial particle 0 at (1.5, 0.5): its force is not finite"));
  // 1e-13 apart the force is finite (about 1e169): the first step is the failure.
  engine::Simulation near(p, pair("1.5 0.5000000000001").particles);
  CHECK_THROWS_AS(near.step(), engine::NumericalError);
}

TEST_CASE("an id or an event count that is no whole number is refused at its line, in both readers",
          "[export][xyz]") {
  // A fuzzer's find: id "inf" reached a cast to long (undefined behaviour). 1e300 and 2.5 are
  // no ids either, and events= counts.
  const auto frame_text = [](const std::string& id, const std::string& events) {
    return "1\nProperties=species:S:1:id:I:1:pos:R:3 Time=0 events=" + events + "\n" +
           "H " + id + " 0.5 0.5 0.0\n";
  };
  for (const std::string id : {"inf", "1e300", "2.5", "-inf"}) {
    INFO("id " << id);
    std::istringstream in(frame_text(id, "0"));
    exporter::XyzFrameReader reader(in, "f.xyz");
    exporter::XyzFrameData frame;
    CHECK_THROWS_WITH(reader.next(frame),
                      Contains("f.xyz:3") && Contains("id '" + id + "' is not a whole number"));
  }
  std::istringstream huge(frame_text("7", "1e300"));
  exporter::XyzFrameReader reader(huge, "f.xyz");
  exporter::XyzFrameData frame;
  CHECK_THROWS_WITH(reader.next(frame), Contains("events=1e300 is not a whole number"));
  CHECK_THROWS_WITH(read(frame_text("1e300", "0")), Contains("is not a whole number"));
  // A whole id reads as itself.
  std::istringstream fine(frame_text("7", "3"));
  exporter::XyzFrameReader good(fine, "f.xyz");
  REQUIRE(good.next(frame));
  CHECK(frame.particles.at(0).id == 7);
  CHECK(frame.events == 3);
}
