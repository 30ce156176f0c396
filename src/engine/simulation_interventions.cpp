// The interventions as the simulation applies and undoes them: cut, load, drain, roots, wall,
// and the assets it watches (interventions.hpp). Separate from the step, which reads only the
// per-particle arrays refresh_spatial() leaves.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "engine/simulation.hpp"
#include "engine/trigger.hpp"

namespace rainslide::engine {

namespace {

bool finite_region(const Region& r) {
  return std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.w) && std::isfinite(r.h);
}

}  // namespace

void Simulation::refresh_spatial() {
  spatial_ = interventions_.spatial();
  walls_ = interventions_.walls();
  const auto n = static_cast<std::size_t>(particles_.size());
  if (spatial_ && held_.size() != n) {
    drain_level_.setConstant(particles_.size(), std::numeric_limits<Real>::infinity());
    held_.assign(n, 0);
    asset_.assign(n, -1);
    hit_event_.assign(n, -1);
    hit_asset_.assign(n, -1);
  }
  for (int i = 0; i < particles_.size(); ++i) refresh_local(i);
  summary_valid_ = false;
  slope_state_valid_ = false;
}

// A cut particle leaves the slope without an event's leave: it counts among those that left
// (on the slope + left = N) and in Interventions::removed.
void Simulation::remove_particle(int i) {
  particles_.status[i] = ParticleStatus::kLeft;
  total_water_ -= particles_.water[i];
  particles_.vx[i] = particles_.vy[i] = 0;
  particles_.fx[i] = particles_.fy[i] = 0;
  ++left_count_;
  ++interventions_.removed;
}

// Holds every drained particle's water and pore pressure at its drain's level now; the step
// keeps them there.
void Simulation::drain_now() {
  if (!spatial_) return;
  for (int i = 0; i < particles_.size(); ++i) {
    if (particles_.status[i] == ParticleStatus::kLeft || !std::isfinite(drain_level_[i])) continue;
    const Real most = drain_level_[i] * params_.water_capacity * particles_.dry_mass[i];
    if (particles_.water[i] > most) {
      interventions_.drained_water += particles_.water[i] - most;
      total_water_ -= particles_.water[i] - most;
      particles_.water[i] = most;
    }
    particles_.pore_pressure_ratio[i] = std::min(
        particles_.pore_pressure_ratio[i], drain_level_[i] * params_.saturated_pore_pressure_ratio);
    refresh_mover(i);
  }
}

void Simulation::intervene(const Intervene& command) {
  check_intervention(command, params_);
  AppliedIntervention a{command, {}, {}, {}};
  if (command.kind == InterventionKind::kWall) a.what.region.w = 0;
  const Region& r = a.what.region;
  const int n = particles_.size();
  switch (command.kind) {
    case InterventionKind::kCut:
      for (int i = 0; i < n; ++i) {
        if (particles_.status[i] == ParticleStatus::kLeft ||
            !r.contains(particles_.x[i], particles_.y[i]))
          continue;
        a.particles.push_back(i);
        a.before.insert(a.before.end(), {particles_.x[i], particles_.y[i], particles_.dry_mass[i],
                                         particles_.water[i], particles_.pore_pressure_ratio[i]});
        remove_particle(i);
      }
      std::erase_if(movers_, [&](int i) { return particles_.status[i] == ParticleStatus::kLeft; });
      break;
    case InterventionKind::kLoad:
      // The fill is the same soil, as wet: its water grows with it, so saturation (and the
      // pore pressure it drives) stays, and the weight on the sliding surface grows.
      for (int i = 0; i < n; ++i) {
        if (particles_.status[i] == ParticleStatus::kLeft ||
            !r.contains(particles_.x[i], particles_.y[i]))
          continue;
        const Real dry = particles_.dry_mass[i], grown = dry + command.amount;
        a.particles.push_back(i);
        a.before.push_back(dry);
        const Real water = particles_.water[i] * (grown / dry);
        total_water_ += water - particles_.water[i];
        particles_.water[i] = water;
        particles_.dry_mass[i] = grown;
        refresh_mover(i);
      }
      break;
    case InterventionKind::kRoots:
      for (int cx = 0; cx < surface_.nx(); ++cx)
        for (int cy = 0; cy < surface_.ny(); ++cy) {
          if (!r.contains((cx + 0.5) * surface_.cell, (cy + 0.5) * surface_.cell)) continue;
          a.cells.push_back(cx * surface_.ny() + cy);
          a.before.push_back(surface_.cohesion(cx, cy));
          surface_.cohesion(cx, cy) += command.amount;
        }
      break;
    case InterventionKind::kDrain:
    case InterventionKind::kWall: break;
  }
  interventions_.applied.push_back(std::move(a));
  refresh_spatial();
  if (command.kind == InterventionKind::kDrain) drain_now();
  // The forces at once (a cut's neighbours lose their contacts), so the factors of safety read
  // now are the ones the next step's Eq. 2 sees; every resting particle is looked at then.
  rebuild_forces();
}

void Simulation::undo_intervention() {
  if (interventions_.applied.empty())
    throw std::invalid_argument("undo: no intervention is in force");
  const AppliedIntervention a = std::move(interventions_.applied.back());
  interventions_.applied.pop_back();
  switch (a.what.kind) {
    case InterventionKind::kCut: {
      // The soil goes back where it was, at rest, unless another particle stands in its place
      // (closer than the closest contact allowed, 0.8 x 2r).
      const Real min_gap2 = std::pow(1.6 * params_.radius, 2);
      for (std::size_t k = 0; k < a.particles.size(); ++k) {
        const int i = a.particles[k];
        const Real* s = &a.before[5 * k];
        if (particles_.status[i] != ParticleStatus::kLeft) continue;
        bool free = true;
        for (int j = 0; j < particles_.size() && free; ++j) {
          if (particles_.status[j] == ParticleStatus::kLeft) continue;
          const Real dx = particles_.x[j] - s[0], dy = particles_.y[j] - s[1];
          free = dx * dx + dy * dy >= min_gap2;
        }
        if (!free) continue;
        particles_.x[i] = s[0];
        particles_.y[i] = s[1];
        particles_.dry_mass[i] = s[2];
        particles_.water[i] = s[3];
        particles_.pore_pressure_ratio[i] = s[4];
        particles_.status[i] = ParticleStatus::kResting;
        total_water_ += s[3];
        --left_count_;
        --interventions_.removed;
        refresh_mover(i);
        // The Verlet list knows only the particles on the slope when it was built; one that
        // comes back is in no pair of it (one that leaves is caught by its validity check).
        cells_ = CellList{};
      }
      break;
    }
    case InterventionKind::kLoad:
      for (std::size_t k = 0; k < a.particles.size(); ++k) {
        const int i = a.particles[k];
        if (particles_.status[i] == ParticleStatus::kLeft) continue;
        const Real water = particles_.water[i] * (a.before[k] / particles_.dry_mass[i]);
        total_water_ += water - particles_.water[i];
        particles_.water[i] = water;
        particles_.dry_mass[i] = a.before[k];
        refresh_mover(i);
      }
      break;
    case InterventionKind::kRoots:
      for (std::size_t k = 0; k < a.cells.size(); ++k)
        surface_.cohesion(a.cells[k] / surface_.ny(), a.cells[k] % surface_.ny()) = a.before[k];
      break;
    case InterventionKind::kDrain:
    case InterventionKind::kWall: break;
  }
  refresh_spatial();
  rebuild_forces();
}

void Simulation::place_asset(const PlaceAsset& command) {
  if (command.name.empty()) throw std::invalid_argument("asset: the name must not be empty");
  const Region& r = command.region;
  if (!finite_region(r) || !(r.w > 0) || !(r.h > 0))
    throw std::invalid_argument("asset " + command.name +
                                ": the region needs finite x, y and w > 0, h > 0");
  interventions_.assets.push_back({command.name, r});
  refresh_spatial();
}

void Simulation::note_hit(int i) {
  if (!catalog_.ongoing() || particles_.status[i] != ParticleStatus::kMoving) return;
  const std::int64_t event = catalog_.events().back().id;
  const auto k = static_cast<std::size_t>(i);
  if (hit_event_[k] == event && hit_asset_[k] == asset_[k]) return;
  hit_event_[k] = event;
  hit_asset_[k] = asset_[k];
  const Real v2 = particles_.vx[i] * particles_.vx[i] + particles_.vy[i] * particles_.vy[i];
  catalog_.record_hit(asset_[k], event, observables_.rain_time,
                      observables_.dynamics_time + elapsed_in_step_,
                      0.5 * (particles_.dry_mass[i] + particles_.water[i]) * v2);
}

// After the second half kick: a mover held against a wall keeps no downslope velocity (the
// wall's reaction), so it can come to rest there (Eq. 2 without the push the wall takes).
void Simulation::hold_at_walls() {
  bool held_any = false;
  for (const int i : movers_) {
    if (held_[static_cast<std::size_t>(i)] == 0 || !(particles_.vx[i] > 0)) continue;
    interventions_.wall_impulse += total_mass_[i] * particles_.vx[i];
    particles_.vx[i] = 0;
    held_any = true;
  }
  if (held_any) summary_valid_ = false;  // the kinetic energy and the bound are read again
}

Simulation::ForceBalance Simulation::force_balance(int i) const {
  ForceBalance b;
  const Real total_mass = particles_.dry_mass[i] + particles_.water[i];
  b.active_x = active_force_x(i, total_mass);
  b.active_y = particles_.fy[i];
  b.driving = std::sqrt(b.active_x * b.active_x + b.active_y * b.active_y);  // factor_of_safety's
  b.resisting = static_resistance(i);
  b.factor_of_safety = engine::factor_of_safety(b.resisting, b.driving);
  return b;
}

Real Simulation::wall_force() const {
  if (!spatial_ || walls_.empty()) return 0;
  Real total = 0;
  for (int i = 0; i < particles_.size(); ++i) {
    if (held_[static_cast<std::size_t>(i)] == 0 || particles_.status[i] != ParticleStatus::kResting)
      continue;
    const Real total_mass = particles_.dry_mass[i] + particles_.water[i];
    total += wall_reaction(total_mass * g_sin_[i] + particles_.fx[i], particles_.fy[i],
                           static_resistance(i));
  }
  return total;
}

}  // namespace rainslide::engine
