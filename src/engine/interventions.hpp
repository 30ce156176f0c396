// What people do to a slope (a cut, a load, a drain, roots, a wall) and what they put at risk
// below it (assets): the commands, the state the simulation keeps of them, and the geometry the
// step asks about a particle's place (docs/classroom.md "Hands on the hillside").
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "engine/params.hpp"
#include "engine/particles.hpp"

namespace rainslide::engine {

// A rectangle [x, x + w) x [y, y + h) on the slope. [length]
struct Region {
  Real x = 0, y = 0, w = 0, h = 0;
  [[nodiscard]] bool contains(Real px, Real py) const {
    return px >= x && px < x + w && py >= y && py < y + h;
  }
};

enum class InterventionKind : std::uint8_t {
  kCut,    // removes the particles in the region (a road cut, a toe excavation)
  kLoad,   // adds `amount` [mass] to the dry mass of each particle in it (a fill, a building)
  kDrain,  // holds the water at most `amount` x capacity and r_u at most `amount` x r_sat there
  kRoots,  // adds `amount` [force] to the cohesion c' of the surface cells whose centre is in it
  kWall,   // the line x = region.x for y in [region.y, region.y + h): particles cannot cross it
};

// The command: one intervention on a region (a wall's region has w = 0).
struct Intervene {
  InterventionKind kind = InterventionKind::kCut;
  Region region;
  Real amount = 0;
};
// The command: take back the last intervention still in force (its lasting effect ends now).
struct UndoIntervention {};
// The command: a named region the catalog watches for avalanches (a house, a road).
struct PlaceAsset {
  std::string name;
  Region region;
};

[[nodiscard]] const char* intervention_name(InterventionKind kind);
// The kind named "cut", "load", "drain", "roots" or "wall"; false for any other name.
[[nodiscard]] bool intervention_kind(std::string_view name, InterventionKind& kind);

// One applied intervention and what undoing it needs.
struct AppliedIntervention {
  Intervene what;
  std::vector<int> particles;  // cut: removed ids; load: loaded ids
  std::vector<Real> before;    // cut: x, y, dry mass, water, r_u per removed particle;
                               // load: dry mass before; roots: c' before, per cell (cells)
  std::vector<int> cells;      // roots: the surface cells changed, as row * ny + column
};

struct Asset {
  std::string name;
  Region region;
};

// A wall as the step reads it.
struct Wall {
  Real x = 0, y0 = 0, y1 = 0;  // [length] the line x, for y in [y0, y1)
};

// Everything the interventions leave on the simulation; plain values, so a copy of the
// simulation copies it exactly.
struct Interventions {
  std::vector<AppliedIntervention> applied;  // in force, oldest first
  std::vector<Asset> assets;
  int removed = 0;           // particles cut away (they count among those that left)
  Real drained_water = 0;    // [mass] water the drains took out of the soil
  Real wall_impulse = 0;     // [mass*length/time] downslope momentum the walls absorbed

  // Is anything placed that the step must look at per particle (a drain, a wall, an asset)?
  [[nodiscard]] bool spatial() const;
  [[nodiscard]] std::vector<Wall> walls() const;
};

// What a copy of them allocates.
[[nodiscard]] std::size_t interventions_heap_bytes(const Interventions& iv);

// What the spatial interventions say about one place, and the box around it in which that stays
// the same (the caller's box, shrunk at every region edge and wall band it straddles).
struct Spot {
  Real drain_level = std::numeric_limits<Real>::infinity();  // smallest drain level over it
  bool held = false;  // against a wall's upslope face: within `radius` above its line
  int asset = -1;     // the first asset containing it
};
Spot spot_at(const Interventions& iv, Real radius, Real x, Real y, Real& box_x_lo, Real& box_x_hi,
             Real& box_y_lo, Real& box_y_hi);

// A particle at (x, y) that moved there from a box [box_x_lo, box_x_hi): if it crossed a wall,
// it is put back on the side it came from, its downslope velocity is stopped and the momentum
// it carried (total_mass * vx) is returned; else 0.
Real stop_at_walls(const std::vector<Wall>& walls, Real box_x_lo, Real box_x_hi, Real& x, Real y,
                   Real& vx, Real total_mass);

// Throws std::invalid_argument naming the intervention and what is wrong: a region not finite
// or empty (a wall: h > 0 and x inside the slope), a load or roots amount <= 0, a drain level
// outside [0, 1].
void check_intervention(const Intervene& command, const Params& params);

// The wall's reaction on a particle held against it, with downslope active force ax, across
// force ay and static resistance F^(s) + c': what is left of ax when static friction has
// carried all it can (the smallest R >= 0 with |(ax - R, ay)| <= resistance; ax when even the
// across force alone overcomes the resistance). [force]
[[nodiscard]] Real wall_reaction(Real ax, Real ay, Real resistance);

}  // namespace rainslide::engine
