// Events open at the first trigger while all rest and close when all rest again.
#include "engine/catalog.hpp"

#include <algorithm>

namespace rainslide::engine {

void EventCatalog::record_trigger(int i, Real x, Real y, Real rain_time, Real dynamics_time,
                                  Particles& particles) {
  if (!ongoing()) {
    EventRecord e;
    e.id = static_cast<std::int64_t>(events_.size());
    e.trigger_time = rain_time;
    e.start_dynamics_time = dynamics_time;
    e.first_particle = i;
    e.first_x = x;
    e.first_y = y;
    events_.push_back(e);
  }
  EventRecord& event = events_.back();
  if (particles.last_event[i] != event.id) {
    particles.last_event[i] = event.id;
    ++event.particles;
  }
  triggers_.push_back({rain_time, dynamics_time, i, event.id, x, y});
}

void EventCatalog::record_leave(int i, const Particles& particles) {
  if (ongoing() && particles.last_event[i] == events_.back().id) ++events_.back().left;
}

void EventCatalog::end_step(Real kinetic_energy, Real dt, int moving, Real dynamics_time) {
  if (!ongoing()) return;
  EventRecord& e = events_.back();
  e.peak_kinetic_energy = std::max(e.peak_kinetic_energy, kinetic_energy);
  e.kinetic_energy_integral += kinetic_energy * dt;
  if (moving == 0) {
    e.end_dynamics_time = dynamics_time;
    e.duration = e.end_dynamics_time - e.start_dynamics_time;
  }
}

}  // namespace rainslide::engine

namespace rainslide::engine {

void EventCatalog::record_hit(int asset, std::int64_t event, Real rain_time, Real dynamics_time,
                              Real energy) {
  // Hits of the ongoing event are at the back; few assets, so a short search.
  for (auto it = hits_.rbegin(); it != hits_.rend() && it->event == event; ++it) {
    if (it->asset != asset) continue;
    ++it->particles;
    it->kinetic_energy += energy;
    return;
  }
  hits_.push_back({asset, event, rain_time, dynamics_time, 1, energy});
}

}  // namespace rainslide::engine
