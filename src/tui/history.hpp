// The strip chart's memory: kinetic energy and moving count over the whole run, in bounded space.
#pragma once

#include <vector>

namespace rainslide::tui {

struct Sample {
  double time = 0;            // [time] dynamics clock at the end of the bucket
  double kinetic_energy = 0;  // maximum over the bucket
  int moving = 0;             // maximum over the bucket
};

// Keeps at most `capacity` buckets. Each bucket covers `stride()` steps; when the buffer fills,
// neighbouring buckets merge (maxima kept) and the stride doubles, so the whole run stays visible.
class History {
 public:
  explicit History(int capacity = 2048);
  void push(double time, double kinetic_energy, int moving);
  void clear();
  [[nodiscard]] const std::vector<Sample>& samples() const { return samples_; }
  [[nodiscard]] int stride() const { return stride_; }

 private:
  int capacity_;
  int stride_ = 1;
  std::vector<Sample> samples_;
  Sample pending_;
  int pending_count_ = 0;
};

// The samples folded into at most `columns` columns (maxima per column, in order).
std::vector<Sample> resample(const std::vector<Sample>& samples, int columns);

}  // namespace rainslide::tui
