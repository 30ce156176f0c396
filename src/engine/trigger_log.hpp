// The trigger log: every trigger of a run in order, appended to and never changed.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "engine/observables.hpp"

namespace rainslide::engine {

// Read as a vector (size, [k], front, back), kept in chunks of kChunk records. A full chunk is
// never written again, so copies of the log share it (read-only, reference-counted) and a copy
// holds only the pointers and the last, partly filled chunk. A snapshot of a run with millions
// of triggers (a 500 x 500 slope has tens of millions by t = 3000) so costs what the chunk
// being filled costs, not the whole log, and the snapshots of the rewind ring share one log.
// Copies are still values: what one appends, the others never see.
class TriggerLog {
 public:
  static constexpr std::size_t kChunk = 8192;  // records per chunk (384 KiB)

  void push_back(const TriggerRecord& record) {
    last_.push_back(record);
    if (last_.size() == kChunk) {
      full_.push_back(std::make_shared<const std::vector<TriggerRecord>>(std::move(last_)));
      last_ = {};
    }
  }
  [[nodiscard]] std::size_t size() const { return full_.size() * kChunk + last_.size(); }
  [[nodiscard]] bool empty() const { return size() == 0; }
  // 0 <= k < size().
  [[nodiscard]] const TriggerRecord& operator[](std::size_t k) const {
    const std::size_t chunk = k / kChunk;
    return chunk < full_.size() ? (*full_[chunk])[k % kChunk] : last_[k - full_.size() * kChunk];
  }
  [[nodiscard]] const TriggerRecord& front() const { return (*this)[0]; }
  [[nodiscard]] const TriggerRecord& back() const { return (*this)[size() - 1]; }
  // [bytes] What a copy allocates: the last chunk and a pointer per full chunk (shared chunks
  // are not copied).
  [[nodiscard]] std::size_t heap_bytes() const {
    return last_.size() * sizeof(TriggerRecord) + full_.size() * sizeof(full_.front());
  }
  // [bytes] Everything the log reads from, shared chunks included.
  [[nodiscard]] std::size_t held_bytes() const { return size() * sizeof(TriggerRecord); }

 private:
  std::vector<std::shared_ptr<const std::vector<TriggerRecord>>> full_;
  std::vector<TriggerRecord> last_;
};

}  // namespace rainslide::engine
