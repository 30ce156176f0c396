// The run's log: one line type for the runner, the headless output, the run folder's log.txt
// and the view. It lives in tui because tui is the lowest layer that shows it (app depends on
// tui, never the reverse); it has nothing to do with drawing.
#pragma once

#include <cstddef>
#include <deque>
#include <string>

namespace rainslide::tui {

struct LogEntry {
  enum class Kind {
    kInfo,     // the app's notes (reloads, exports, key presses)
    kScript,   // say() / print() and ':' line results
    kEvent,    // avalanches starting and ending
    kWarning,  // something did not happen as asked (a rejected command, a missing folder)
    kError,    // a script or numerical error, with its traceback
    kDetail,   // diagnostics (fit notes, plot notes): the log file only, never the screen
  } kind = Kind::kInfo;
  double rain_time = 0;  // [time]
  std::string text;
};

// How log.txt names the kind.
inline const char* kind_name(LogEntry::Kind kind) {
  switch (kind) {
    case LogEntry::Kind::kInfo: return "info";
    case LogEntry::Kind::kScript: return "script";
    case LogEntry::Kind::kEvent: return "event";
    case LogEntry::Kind::kWarning: return "warning";
    case LogEntry::Kind::kError: return "error";
    case LogEntry::Kind::kDetail: return "detail";
  }
  return "?";
}

// A bounded log whose lines keep their sequence number (0 for the first line ever pushed)
// when old ones are dropped: a reader that remembers the next number it wants never skips
// nor repeats a line, however many were dropped in between.
// It keeps at most `limit` lines and about `byte_limit` bytes of text (the newest line always),
// so a script that says a great deal cannot grow it beyond its bound.
class LogBuffer {
 public:
  explicit LogBuffer(std::size_t limit, std::size_t byte_limit = 16u << 20)
      : limit_(limit > 0 ? limit : 1), byte_limit_(byte_limit) {}
  void push(LogEntry line) {
    bytes_ += line.text.size();
    lines_.push_back(std::move(line));
    while (lines_.size() > 1 && (lines_.size() > limit_ || bytes_ > byte_limit_)) {
      bytes_ -= lines_.front().text.size();
      lines_.pop_front();
      ++first_;
    }
  }
  // [bytes] of text held now.
  [[nodiscard]] std::size_t bytes() const { return bytes_; }
  // The sequence number of the oldest line kept, and one past the newest.
  [[nodiscard]] std::size_t first() const { return first_; }
  [[nodiscard]] std::size_t end() const { return first_ + lines_.size(); }
  [[nodiscard]] std::size_t size() const { return lines_.size(); }
  [[nodiscard]] bool empty() const { return lines_.empty(); }
  // The line numbered seq; first() <= seq < end().
  [[nodiscard]] const LogEntry& at(std::size_t seq) const { return lines_.at(seq - first_); }
  [[nodiscard]] const LogEntry& back() const { return lines_.back(); }

 private:
  std::deque<LogEntry> lines_;
  std::size_t first_ = 0;
  std::size_t limit_;
  std::size_t byte_limit_;
  std::size_t bytes_ = 0;
};

}  // namespace rainslide::tui
