// The curses backend: owns the terminal (initscr .. endwin) and copies cell buffers to it.
#pragma once

#include <memory>
#include <optional>

#include "tui/cell_buffer.hpp"
#include "tui/theme.hpp"
#include "tui/ui_state.hpp"

namespace rainslide::tui {

struct TerminalOptions {
  bool mouse = true;             // report clicks (if the terminal can)
  const char* no_color = nullptr;  // the NO_COLOR environment value (nullptr: unset)
};

// RAII: the constructor sets the locale (LC_ALL from the environment), starts curses in cbreak
// mode with keypad, Esc delay 25 ms, default colours and the colour tier, and installs SIGINT /
// SIGTERM / SIGHUP handlers that only set a flag; the destructor restores the handlers and calls
// endwin(), so the terminal is restored on every exit path, exceptions included. A second signal
// while the first is still pending (the loop is stuck) restores the terminal from the handler
// and exits with 128 + signal.
// One instance at a time (curses has one screen).
class Terminal {
 public:
  explicit Terminal(const TerminalOptions& options = {});
  ~Terminal();
  Terminal(const Terminal&) = delete;
  Terminal& operator=(const Terminal&) = delete;

  [[nodiscard]] int width() const;
  [[nodiscard]] int height() const;
  [[nodiscard]] ColourTier tier() const { return tier_; }
  [[nodiscard]] bool unicode() const { return unicode_; }

  // Waits up to timeout_ms (0: no wait) for a key, mouse click or resize.
  std::optional<InputEvent> poll(int timeout_ms);
  // Copies the buffer to the screen and refreshes (curses sends only what changed).
  void present(const CellBuffer& buffer);
  // The next present() repaints everything (Ctrl-L).
  void force_redraw();

  // The number of the SIGINT / SIGTERM / SIGHUP that arrived (the loop should finish and quit),
  // or 0 while none did.
  [[nodiscard]] static int stop_signal();

 private:
  ColourTier tier_ = ColourTier::kNone;
  bool unicode_ = false;
  bool started_ = false;
  struct SavedSignals;
  std::unique_ptr<SavedSignals> saved_;
};

}  // namespace rainslide::tui
