// The strip chart's memory: kinetic energy, moving count, the slope's least factor of safety,
// rain intensity, water and friction over the whole run, in bounded space.
#pragma once

#include <limits>
#include <vector>

namespace rainslide::tui {

struct Sample {
  double time = 0;            // [time] dynamics clock at the end of the bucket
  double kinetic_energy = 0;  // maximum over the bucket
  int moving = 0;             // maximum over the bucket
  // Minimum over the bucket of the least infinite-slope factor of safety on the slope
  // (SlopeState::min_factor_of_safety); NaN: not observed in this bucket.
  double min_safety = std::numeric_limits<double>::quiet_NaN();
  double rain_intensity = 0;  // I in force, maximum over the bucket
  double water = 0;           // [mass] total water on the slope, maximum over the bucket
  // Minimum over the bucket of the slope's effective static friction (status_friction), noted
  // per frame like the factor of safety; NaN: not observed.
  double friction = std::numeric_limits<double>::quiet_NaN();
};

// Keeps at most `capacity` buckets. Each bucket covers `stride()` steps; when the buffer fills,
// neighbouring buckets merge (maxima and minima kept) and the stride doubles, so the whole run
// stays visible.
class History {
 public:
  explicit History(int capacity = 2048);
  // One step. The factor of safety may be left out (NaN) and noted later with note_min_safety.
  void push(double time, double kinetic_energy, int moving,
            double min_safety = std::numeric_limits<double>::quiet_NaN());
  void push(const Sample& step);
  // Folds a factor of safety seen now into the newest bucket (the one of the latest step). The
  // screen notes the snapshot's at every frame: computing it costs a pass over the particles,
  // which a frame makes anyway for the status and a step need not. Ignored before any step.
  void note_min_safety(double min_safety);
  void note_friction(double friction);  // likewise, the effective static friction
  void clear();
  // Forgets the buckets that end after `time` (dynamics clock), and the half-filled one: the
  // chart after a rewind shows the run up to where it went back to.
  void truncate(double time);
  // The full buckets, oldest first.
  [[nodiscard]] const std::vector<Sample>& samples() const { return samples_; }
  // Everything pushed so far: the full buckets and, if any, the newest, half-filled one (what a
  // chart shows, so the step on screen is in it).
  [[nodiscard]] std::vector<Sample> with_pending() const;
  [[nodiscard]] int stride() const { return stride_; }

 private:
  int capacity_;
  int stride_ = 1;
  std::vector<Sample> samples_;
  Sample pending_;
  int pending_count_ = 0;
};

// The samples folded into at most `columns` columns (maxima, and minima of the factor of
// safety, per column, in order).
std::vector<Sample> resample(const std::vector<Sample>& samples, int columns);

}  // namespace rainslide::tui
