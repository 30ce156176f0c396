// The event catalog and the trigger log, as avalanches start, grow and end.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/heap_bytes.hpp"
#include "engine/observables.hpp"
#include "engine/particles.hpp"
#include "engine/trigger_log.hpp"

namespace rainslide::engine {

class EventCatalog {
 public:
  // Particle i triggered at (x, y): opens an event when none is ongoing, counts i in it once,
  // and logs the trigger. Times are the rain clock and the dynamics clock at the trigger.
  void record_trigger(int i, Real x, Real y, Real rain_time, Real dynamics_time,
                      Particles& particles);
  // Particle i left the slope: counted in the ongoing event if it moved in it.
  void record_leave(int i, const Particles& particles);
  // End of a step: the ongoing event's kinetic-energy peak and integral (over dt), and its end
  // when nothing moves any more.
  void end_step(Real kinetic_energy, Real dt, int moving, Real dynamics_time);

  // A moving particle entered asset `asset` during event `event` with kinetic energy `energy`:
  // counted in that pair's record, opened at the first.
  void record_hit(int asset, std::int64_t event, Real rain_time, Real dynamics_time, Real energy);
  [[nodiscard]] const std::vector<EventRecord>& events() const { return events_; }
  [[nodiscard]] const std::vector<HitRecord>& hits() const { return hits_; }
  [[nodiscard]] const TriggerLog& triggers() const { return triggers_; }
  [[nodiscard]] bool ongoing() const { return !events_.empty() && events_.back().ongoing(); }
  // What a copy allocates (the trigger log's full chunks are shared, see trigger_log.hpp).
  [[nodiscard]] std::size_t heap_bytes() const {
    return engine::heap_bytes_of(events_, hits_) + triggers_.heap_bytes();
  }

 private:
  std::vector<EventRecord> events_;
  TriggerLog triggers_;
  std::vector<HitRecord> hits_;
};

}  // namespace rainslide::engine
