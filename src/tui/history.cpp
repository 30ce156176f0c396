// Bounded, whole-run history of the strip chart's series.
#include "tui/history.hpp"

#include <algorithm>
#include <cmath>

namespace rainslide::tui {

namespace {
// fmin: a bucket that saw no factor of safety (NaN) takes the other's.
Sample merge(const Sample& a, const Sample& b) {
  return {b.time,
          std::max(a.kinetic_energy, b.kinetic_energy),
          std::max(a.moving, b.moving),
          std::fmin(a.min_safety, b.min_safety),
          std::max(a.rain_intensity, b.rain_intensity),
          std::max(a.water, b.water),
          std::fmin(a.friction, b.friction)};
}
}  // namespace

History::History(int capacity) : capacity_(std::max(2, capacity)) {
  samples_.reserve(static_cast<std::size_t>(capacity_));
}

void History::push(double time, double kinetic_energy, int moving, double min_safety) {
  Sample s;
  s.time = time;
  s.kinetic_energy = kinetic_energy;
  s.moving = moving;
  s.min_safety = min_safety;
  push(s);
}

void History::push(const Sample& s) {
  pending_ = pending_count_ == 0 ? s : merge(pending_, s);
  if (++pending_count_ < stride_) return;
  samples_.push_back(pending_);
  pending_count_ = 0;
  if (static_cast<int>(samples_.size()) < capacity_) return;
  std::vector<Sample> merged;
  merged.reserve(samples_.capacity());
  for (std::size_t i = 0; i + 1 < samples_.size(); i += 2) merged.push_back(merge(samples_[i], samples_[i + 1]));
  if (samples_.size() % 2 == 1) {  // odd tail: becomes a half-filled pending bucket
    pending_ = samples_.back();
    pending_count_ = stride_;
  }
  samples_ = std::move(merged);
  stride_ *= 2;
}

void History::note_min_safety(double min_safety) {
  Sample* newest = pending_count_ > 0 ? &pending_ : (samples_.empty() ? nullptr : &samples_.back());
  if (newest) newest->min_safety = std::fmin(newest->min_safety, min_safety);
}

void History::note_friction(double friction) {
  Sample* newest = pending_count_ > 0 ? &pending_ : (samples_.empty() ? nullptr : &samples_.back());
  if (newest) newest->friction = std::fmin(newest->friction, friction);
}

std::vector<Sample> History::with_pending() const {
  std::vector<Sample> out = samples_;
  if (pending_count_ > 0) out.push_back(pending_);
  return out;
}

void History::clear() {
  samples_.clear();
  stride_ = 1;
  pending_count_ = 0;
}

void History::truncate(double time) {
  while (!samples_.empty() && samples_.back().time > time) samples_.pop_back();
  pending_count_ = 0;
}

std::vector<Sample> resample(const std::vector<Sample>& samples, int columns) {
  const auto n = static_cast<long>(samples.size());
  if (columns <= 0) return {};
  if (n <= columns) return samples;
  std::vector<Sample> out;
  out.reserve(static_cast<std::size_t>(columns));
  for (long c = 0; c < columns; ++c) {
    const long begin = c * n / columns, end = (c + 1) * n / columns;
    Sample s = samples[static_cast<std::size_t>(begin)];
    for (long i = begin + 1; i < end; ++i) s = merge(s, samples[static_cast<std::size_t>(i)]);
    out.push_back(s);
  }
  return out;
}

}  // namespace rainslide::tui
