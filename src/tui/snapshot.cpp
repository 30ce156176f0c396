// Building the view's snapshot from the simulation's public accessors.
#include "tui/snapshot.hpp"

#include <cmath>

#include "engine/simulation.hpp"

namespace rainslide::tui {

Real Snapshot::speed(int i) const { return std::hypot(vx[i], vy[i]); }

void fill_snapshot(Snapshot& out, const engine::Simulation& simulation, RunInfo run) {
  const engine::Params& params = simulation.params();
  const engine::Particles& p = simulation.particles();
  out.run = std::move(run);
  out.observables = simulation.observables();
  out.slope = simulation.slope_state();
  out.dt = params.dt;
  out.rain_intensity = params.rain_intensity;
  out.slope_length = params.slope_length;
  out.slope_width = params.slope_width;
  out.toe = params.toe;
  out.radius = params.radius;
  out.mass = params.mass;
  out.grid_spacing = params.grid_spacing;
  out.static_friction_base = simulation.static_friction();
  out.dynamic_friction_base = simulation.dynamic_friction();
  out.effective_stress = params.friction_driver == engine::FrictionDriver::kEffectiveStress;
  out.friction_spread = params.friction_spread;
  out.cohesion_low = params.cohesion;
  out.cohesion_noise = params.cohesion_noise;
  out.velocity_threshold = params.velocity_threshold;
  out.slope_angle = params.slope_angle;
  out.units = params.units;
  out.has_water_capacity = params.hydrology == engine::Hydrology::kReservoir;
  const auto& events = simulation.events();
  out.event_count = static_cast<std::int64_t>(events.size());
  out.last_event_particles = events.empty() ? 0 : events.back().particles;

  const int n = p.size();
  const auto un = static_cast<std::size_t>(n);
  for (auto* v : {&out.x, &out.y, &out.vx, &out.vy, &out.water_ratio, &out.saturation,
                  &out.pore_pressure_ratio, &out.safety, &out.infinite_slope_safety,
                  &out.static_friction, &out.cohesion, &out.driving, &out.resisting})
    v->resize(un);
  out.status.resize(un);
  out.held.resize(un);
  // Blocks of particles on the step's threads: at N = 250 000 this is most of a frame.
  simulation.parallel_for(n, [&](int from, int to) {
    for (int i = from; i < to; ++i) {
      const auto k = static_cast<std::size_t>(i);
      out.x[k] = p.x[i];
      out.y[k] = p.y[i];
      out.vx[k] = p.vx[i];
      out.vy[k] = p.vy[i];
      out.water_ratio[k] = p.water[i] / p.dry_mass[i];
      out.pore_pressure_ratio[k] = p.pore_pressure_ratio[i];
      out.status[k] = p.status[i];
      const engine::Simulation::LocalState local = simulation.local_state(i);
      out.saturation[k] = local.saturation;
      if (p.status[i] == engine::ParticleStatus::kLeft) {
        out.safety[k] = out.infinite_slope_safety[k] = out.static_friction[k] = out.cohesion[k] = 0;
        out.driving[k] = out.resisting[k] = 0;
        out.held[k] = 0;
        continue;
      }
      out.driving[k] = local.balance.driving;
      out.resisting[k] = local.balance.resisting;
      out.held[k] = local.held ? 1 : 0;
      out.safety[k] = local.factor_of_safety;
      out.infinite_slope_safety[k] = local.infinite_slope_factor_of_safety;
      out.static_friction[k] = local.static_friction;
      out.cohesion[k] = local.cohesion;
    }
  });

  out.interventions.clear();
  for (const engine::AppliedIntervention& a : simulation.interventions().applied)
    out.interventions.push_back(a.what);
  out.assets = simulation.interventions().assets;
  out.asset_hits.assign(out.assets.size(), 0);
  for (const engine::HitRecord& h : simulation.hits()) ++out.asset_hits[static_cast<std::size_t>(h.asset)];
  out.wall_force = simulation.wall_force();

  const engine::Surface& s = simulation.surface();
  out.surface_cell = s.cell;
  out.surface_nx = s.nx();
  out.surface_ny = s.ny();
  const auto cells = static_cast<std::size_t>(s.nx()) * static_cast<std::size_t>(s.ny());
  out.surface_cohesion.resize(cells);
  out.surface_friction_factor.resize(cells);
  for (int i = 0; i < s.nx(); ++i) {
    for (int j = 0; j < s.ny(); ++j) {
      const auto k = static_cast<std::size_t>(i) * static_cast<std::size_t>(s.ny()) + j;
      out.surface_cohesion[k] = s.cohesion(i, j);
      out.surface_friction_factor[k] = s.friction_factor(i, j);
    }
  }
}

Snapshot make_snapshot(const engine::Simulation& simulation, RunInfo run) {
  Snapshot out;
  fill_snapshot(out, simulation, std::move(run));
  return out;
}

}  // namespace rainslide::tui
