// The curses backend: setup and teardown, key translation, colour pairs, buffer -> screen.
#include "tui/terminal.hpp"

#include <curses.h>
#include <langinfo.h>
#include <termios.h>
#include <unistd.h>

#include <clocale>
#include <csignal>
#include <cstring>
#include <cwchar>
#include <stdexcept>

namespace rainslide::tui {

namespace {

// The only mutable globals: what a signal handler may touch. The first SIGINT / SIGTERM / SIGHUP
// only sets the flag (the loop quits cleanly and endwin() runs). A second one means the loop is
// stuck (e.g. inside a step that never returns): the handler then restores the terminal with
// async-signal-safe calls only (tcsetattr, write) and exits.
volatile std::sig_atomic_t g_stop_signal = 0;
struct termios g_saved_termios;
volatile std::sig_atomic_t g_have_termios = 0;

// Leave the alternate screen, show the cursor, stop mouse reports, reset attributes.
constexpr char kEmergencyReset[] = "\033[0m\033[?1000l\033[?1002l\033[?1006l\033[?25h\033[?1049l\r\n";

// Internal linkage (an extern "C" name would clash with other handlers in the program).
void on_stop_signal(int signal_number) {
  if (g_stop_signal != 0) {
    if (g_have_termios) tcsetattr(STDIN_FILENO, TCSANOW, &g_saved_termios);
    [[maybe_unused]] const auto n = write(STDOUT_FILENO, kEmergencyReset, sizeof kEmergencyReset - 1);
    _exit(128 + signal_number);
  }
  g_stop_signal = signal_number;
}

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

short pair_of(Role role) { return static_cast<short>(static_cast<int>(role) + 1); }

attr_t curses_attrs(std::uint8_t attrs) {
  attr_t a = A_NORMAL;
  if (attrs & kBold) a |= A_BOLD;
  if (attrs & kDim) a |= A_DIM;
  if (attrs & kReverse) a |= A_REVERSE;
  if (attrs & kUnderline) a |= A_UNDERLINE;
  return a;
}

Key translate(int code) {
  switch (code) {
    case KEY_UP: return keys::kUp;
    case KEY_DOWN: return keys::kDown;
    case KEY_LEFT: return keys::kLeft;
    case KEY_RIGHT: return keys::kRight;
    case KEY_F(1): return keys::kF1;
    case KEY_BTAB: return keys::kBackTab;
    case KEY_RESIZE: return keys::kResize;
    case KEY_MOUSE: return keys::kMouse;
    case KEY_HOME: return keys::kHome;
    case KEY_END: return keys::kEnd;
    case KEY_DC: return keys::kDelete;
    case KEY_PPAGE: return keys::kPageUp;
    case KEY_NPAGE: return keys::kPageDown;
    case KEY_BACKSPACE: return keys::kBackspace;
    case KEY_ENTER: return keys::kEnter;
    default: return keys::kSpecial + 100 + code;  // unbound
  }
}

}  // namespace

struct Terminal::SavedSignals {
  struct sigaction old[3];
};

Terminal::Terminal(const TerminalOptions& options) : saved_(std::make_unique<SavedSignals>()) {
  std::setlocale(LC_ALL, "");
  const char* codeset = nl_langinfo(CODESET);
  unicode_ = codeset && (std::strcmp(codeset, "UTF-8") == 0 || std::strcmp(codeset, "utf8") == 0);

  g_stop_signal = 0;
  g_have_termios = tcgetattr(STDIN_FILENO, &g_saved_termios) == 0 ? 1 : 0;
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: a blocking read returns and the loop sees the flag
  for (int k = 0; k < 3; ++k) sigaction(kSignals[k], &action, &saved_->old[k]);

  if (!initscr()) throw std::runtime_error("cannot initialise the terminal (initscr failed)");
  started_ = true;
  try {
    cbreak();  // not raw(): Ctrl-C still raises SIGINT, which the handler turns into a quit
    noecho();
    nonl();
    keypad(stdscr, TRUE);
    set_escdelay(25);
    curs_set(0);
    intrflush(stdscr, FALSE);
    if (options.mouse) {
      mousemask(BUTTON1_CLICKED | BUTTON1_PRESSED, nullptr);
      mouseinterval(0);
    }
    // start_color() makes pair 0 white on black, which would paint a black background over a
    // light terminal theme: under NO_COLOR it is never called (the terminal's own colours stay),
    // and otherwise use_default_colors() gives pair 0 and colour -1 the terminal's own ones.
    const bool no_color = options.no_color && *options.no_color;
    const bool colours = !no_color && has_colors();
    bool default_bg = false;
    if (colours) {
      start_color();
      default_bg = use_default_colors() == OK;
    }
    tier_ = choose_tier(colours, colours ? COLORS : 0, options.no_color);
    if (tier_ != ColourTier::kNone) {
      for (int r = 0; r < static_cast<int>(Role::kCount); ++r) {
        const RoleColours c = role_colours(static_cast<Role>(r));
        short fg = tier_ == ColourTier::k256 ? c.fg256 : c.fg8;
        if (fg < 0 && !default_bg) fg = COLOR_WHITE;
        if (fg >= COLORS) fg = c.fg8;
        init_pair(pair_of(static_cast<Role>(r)), fg, default_bg ? -1 : COLOR_BLACK);
      }
    }
  } catch (...) {
    endwin();
    throw;
  }
}

Terminal::~Terminal() {
  if (started_) {
    if (tier_ != ColourTier::kNone) attrset(A_NORMAL);
    curs_set(1);
    endwin();
  }
  for (int k = 0; k < 3; ++k) sigaction(kSignals[k], &saved_->old[k], nullptr);
}

int Terminal::width() const { return COLS; }
int Terminal::height() const { return LINES; }

int Terminal::stop_signal() { return static_cast<int>(g_stop_signal); }

std::optional<InputEvent> Terminal::poll(int timeout_ms) {
  timeout(timeout_ms);
  wint_t ch = 0;
  const int kind = get_wch(&ch);
  if (kind == ERR) return std::nullopt;
  InputEvent event;
  if (kind == KEY_CODE_YES) {
    event.key = translate(static_cast<int>(ch));
    if (event.key == keys::kMouse) {
      MEVENT m;
      if (getmouse(&m) != OK || !(m.bstate & (BUTTON1_CLICKED | BUTTON1_PRESSED))) return std::nullopt;
      event.mouse_x = m.x;
      event.mouse_y = m.y;
    }
    return event;
  }
  switch (ch) {  // normalise the control characters terminals disagree on
    case L'\r': event.key = keys::kEnter; break;
    case 8: event.key = keys::kBackspace; break;
    default: event.key = static_cast<Key>(ch);
  }
  return event;
}

void Terminal::present(const CellBuffer& buffer) {
  const int w = std::min(buffer.width(), COLS), h = std::min(buffer.height(), LINES);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const Cell& c = buffer.at(x, y);
      attr_t attrs = curses_attrs(c.style.attrs);
      short pair = 0;
      if (tier_ == ColourTier::kNone)
        attrs |= curses_attrs(role_colours(c.style.role).mono_attrs);
      else
        pair = pair_of(c.style.role);
      wchar_t text[2] = {static_cast<wchar_t>(c.glyph), L'\0'};
      cchar_t cc;
      setcchar(&cc, text, attrs, pair, nullptr);
      mvadd_wch(y, x, &cc);  // the bottom-right cell returns ERR but is drawn
    }
  }
  refresh();
}

void Terminal::force_redraw() { clearok(curscr, TRUE); }

}  // namespace rainslide::tui
