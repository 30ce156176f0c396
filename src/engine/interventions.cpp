// The geometry of interventions and assets: where a particle stands relative to drains, walls
// and assets, the box around it in which that stays the same, and a wall's stop and reaction.
#include "engine/interventions.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace rainslide::engine {

const char* intervention_name(InterventionKind kind) {
  switch (kind) {
    case InterventionKind::kCut: return "cut";
    case InterventionKind::kLoad: return "load";
    case InterventionKind::kDrain: return "drain";
    case InterventionKind::kRoots: return "roots";
    case InterventionKind::kWall: return "wall";
  }
  return "?";
}

bool intervention_kind(std::string_view name, InterventionKind& kind) {
  for (const InterventionKind k : {InterventionKind::kCut, InterventionKind::kLoad,
                                   InterventionKind::kDrain, InterventionKind::kRoots,
                                   InterventionKind::kWall})
    if (name == intervention_name(k)) {
      kind = k;
      return true;
    }
  return false;
}

namespace {

bool finite_region(const Region& r) {
  return std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.w) && std::isfinite(r.h);
}

}  // namespace

bool Interventions::spatial() const {
  if (!assets.empty()) return true;
  return std::any_of(applied.begin(), applied.end(), [](const AppliedIntervention& a) {
    return a.what.kind == InterventionKind::kDrain || a.what.kind == InterventionKind::kWall;
  });
}

std::vector<Wall> Interventions::walls() const {
  std::vector<Wall> out;
  for (const AppliedIntervention& a : applied)
    if (a.what.kind == InterventionKind::kWall)
      out.push_back({a.what.region.x, a.what.region.y, a.what.region.y + a.what.region.h});
  return out;
}

std::size_t interventions_heap_bytes(const Interventions& iv) {
  std::size_t bytes = iv.applied.size() * sizeof(AppliedIntervention) +
                      iv.assets.size() * sizeof(Asset);
  for (const AppliedIntervention& a : iv.applied)
    bytes += a.particles.size() * sizeof(int) + a.before.size() * sizeof(Real) +
             a.cells.size() * sizeof(int);
  for (const Asset& a : iv.assets) bytes += a.name.size();
  return bytes;
}

namespace {

// Shrinks [lo, hi) around v so that it does not straddle the line at `line`.
void cut_box(Real line, Real v, Real& lo, Real& hi) {
  if (!(line > lo && line < hi)) return;
  if (v < line) hi = line;
  else lo = line;
}

void cut_box_at_region(Real x0, Real x1, Real y0, Real y1, Real x, Real y, Real& bx_lo,
                       Real& bx_hi, Real& by_lo, Real& by_hi) {
  cut_box(x0, x, bx_lo, bx_hi);
  cut_box(x1, x, bx_lo, bx_hi);
  cut_box(y0, y, by_lo, by_hi);
  cut_box(y1, y, by_lo, by_hi);
}

}  // namespace

Spot spot_at(const Interventions& iv, Real radius, Real x, Real y, Real& box_x_lo, Real& box_x_hi,
             Real& box_y_lo, Real& box_y_hi) {
  Spot s;
  for (const AppliedIntervention& a : iv.applied) {
    const Region& r = a.what.region;
    if (a.what.kind == InterventionKind::kDrain) {
      if (r.contains(x, y)) s.drain_level = std::min(s.drain_level, a.what.amount);
      cut_box_at_region(r.x, r.x + r.w, r.y, r.y + r.h, x, y, box_x_lo, box_x_hi, box_y_lo,
                        box_y_hi);
    } else if (a.what.kind == InterventionKind::kWall) {
      // The band [x - radius, x) against the upslope face, and the line itself.
      const Region band{r.x - radius, r.y, radius, r.h};
      s.held = s.held || band.contains(x, y);
      cut_box_at_region(band.x, r.x, r.y, r.y + r.h, x, y, box_x_lo, box_x_hi, box_y_lo,
                        box_y_hi);
    }
  }
  for (std::size_t k = 0; k < iv.assets.size(); ++k) {
    const Region& r = iv.assets[k].region;
    if (s.asset < 0 && r.contains(x, y)) s.asset = static_cast<int>(k);
    cut_box_at_region(r.x, r.x + r.w, r.y, r.y + r.h, x, y, box_x_lo, box_x_hi, box_y_lo,
                      box_y_hi);
  }
  return s;
}

Real stop_at_walls(const std::vector<Wall>& walls, Real box_x_lo, Real box_x_hi, Real& x, Real y,
                   Real& vx, Real total_mass) {
  Real absorbed = 0;
  for (const Wall& w : walls) {
    if (y < w.y0 || y >= w.y1) continue;
    const bool from_above = box_x_hi <= w.x && x >= w.x;
    const bool from_below = box_x_lo >= w.x && x < w.x;
    if (!from_above && !from_below) continue;
    // Back onto the face it came from; the wall takes the momentum across it.
    x = from_above ? std::nextafter(w.x, -std::numeric_limits<Real>::infinity()) : w.x;
    absorbed += total_mass * std::abs(vx);
    vx = 0;
  }
  return absorbed;
}

void check_intervention(const Intervene& c, const Params& params) {
  const std::string name = intervention_name(c.kind);
  const Region& r = c.region;
  const bool wall = c.kind == InterventionKind::kWall;
  if (!finite_region(r) || !(r.h > 0) || (!wall && !(r.w > 0)))
    throw std::invalid_argument(name + ": the region needs finite x, y and w > 0, h > 0" +
                                (wall ? " (a wall: h > 0)" : ""));
  if (wall && !(r.x > 0 && r.x < params.slope_length)) {
    std::ostringstream m;
    m << "wall: x = " << r.x << " must lie inside the slope (0, " << params.slope_length << ")";
    throw std::invalid_argument(m.str());
  }
  if (!std::isfinite(c.amount)) throw std::invalid_argument(name + ": the amount must be finite");
  if ((c.kind == InterventionKind::kLoad || c.kind == InterventionKind::kRoots) && !(c.amount > 0))
    throw std::invalid_argument(name + ": the amount must be > 0");
  if (c.kind == InterventionKind::kDrain && !(c.amount >= 0 && c.amount <= 1))
    throw std::invalid_argument("drain: the level must be in [0, 1] (a fraction of capacity)");
}


Real wall_reaction(Real ax, Real ay, Real resistance) {
  if (!(ax > 0)) return 0;
  const Real across = resistance * resistance - ay * ay;
  if (across <= 0) return ax;
  return std::max<Real>(0, ax - std::sqrt(across));
}

}  // namespace rainslide::engine
