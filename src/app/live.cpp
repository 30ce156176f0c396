// The live loop: poll input every ~15 ms, step the runner within a per-frame budget at the
// requested speed (sim time per real second), redraw about 30 times per second.
#include "app/live.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <exception>
#include <optional>
#include <system_error>
#include <utility>
#include <vector>

#include "tui/history.hpp"
#include "tui/layout.hpp"
#include "tui/screen.hpp"
#include "tui/snapshot.hpp"
#include "tui/terminal.hpp"
#include "tui/ui_state.hpp"

namespace rainslide::app {

namespace {

using Clock = std::chrono::steady_clock;
using Ms = std::chrono::duration<double, std::milli>;

constexpr auto kFrame = std::chrono::milliseconds(33);       // ~30 redraws per second
constexpr auto kStepChunk = std::chrono::milliseconds(15);   // input is polled between chunks
constexpr auto kMinChunk = std::chrono::milliseconds(4);
constexpr auto kIdlePoll = std::chrono::milliseconds(15);
constexpr auto kPausedRefresh = std::chrono::milliseconds(500);
constexpr auto kWatchInterval = std::chrono::seconds(1);
constexpr std::size_t kMaxLog = 500;

const char* state_name(RunStatus status, bool paused) {
  switch (status) {
    case RunStatus::kRunning: return paused ? "paused" : "running";
    case RunStatus::kCompleted: return "completed";
    case RunStatus::kInterrupted: return "interrupted";
    case RunStatus::kScriptError: return "script error";
    case RunStatus::kNumericalError: return "numerical error";
  }
  return "?";
}

tui::LogEntry::Kind log_kind(LogLine::Kind kind) {
  switch (kind) {
    case LogLine::Kind::kInfo: return tui::LogEntry::Kind::kInfo;
    case LogLine::Kind::kScript: return tui::LogEntry::Kind::kScript;
    case LogLine::Kind::kEvent: return tui::LogEntry::Kind::kEvent;
    case LogLine::Kind::kError: return tui::LogEntry::Kind::kError;
  }
  return tui::LogEntry::Kind::kInfo;
}

std::optional<std::filesystem::file_time_type> mtime(const std::filesystem::path& path) {
  if (path.empty()) return std::nullopt;
  std::error_code ec;
  const auto t = std::filesystem::last_write_time(path, ec);
  if (ec) return std::nullopt;
  return t;
}

// Everything the loop keeps; one instance per run_live call.
class LiveLoop {
 public:
  LiveLoop(Runner& runner, const LiveOptions& options, tui::Terminal& terminal)
      : options_(options), terminal_(terminal), runner_(&runner) {
    if (options.speed > 0) {
      ui_.speed_index = 0;
      while (ui_.speed_index + 1 < static_cast<int>(tui::kSpeeds.size()) &&
             tui::kSpeeds[static_cast<std::size_t>(ui_.speed_index)] < options.speed)
        ++ui_.speed_index;
    }
    ui_.paused = options.start_paused;
    watched_mtime_ = mtime(options.scenario_file);
    note(tui::LogEntry::Kind::kInfo, "live view: ? for help, q to quit");
  }

  int run() {
    draw();  // a first frame, so input handling always has a snapshot and a layout
    auto last_tick = Clock::now();
    auto last_draw = Clock::now() - kFrame;
    auto last_watch = Clock::now();
    bool dirty = true;
    for (;;) {
      if (const int signal_number = tui::Terminal::stop_signal()) return quit(128 + signal_number);
      // 1. Input: wait a little when there is nothing to simulate, else just drain.
      const bool busy = stepping() && (tui::is_max_speed(ui_.speed()) || debt_ >= dt());
      Clock::duration timeout = kIdlePoll;
      if (busy) timeout = Clock::duration::zero();
      else if (stepping()) timeout = std::clamp<Clock::duration>(last_draw + kFrame - Clock::now(), Clock::duration::zero(), kIdlePoll);
      for (int n = 0; n < 64; ++n) {
        const int ms = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(timeout).count());
        const auto event = terminal_.poll(ms);
        if (!event) break;
        timeout = Clock::duration::zero();
        dirty = true;
        if (const auto code = handle(*event)) return quit(*code);
      }
      // 2. Simulation, for at most one chunk.
      const auto now = Clock::now();
      if (stepping()) {
        const double speed = ui_.speed();
        if (tui::is_max_speed(speed)) {
          debt_ = dt() * 1e9;
        } else {
          debt_ += std::chrono::duration<double>(now - last_tick).count() * speed;
        }
        // Stop when the next frame is due, but simulate at least a little every round so the
        // run advances even on a terminal slow enough that frames are always overdue.
        const auto chunk_end = std::clamp<Clock::time_point>(last_draw + kFrame, now + kMinChunk,
                                                             now + kStepChunk);
        while (debt_ >= dt() && Clock::now() < chunk_end && stepping()) {
          step_once();
          debt_ -= dt();
        }
        if (tui::is_max_speed(speed)) debt_ = 0;
      } else {
        debt_ = 0;
      }
      last_tick = now;
      count_rate(now);
      // 3. Reload when the scenario file changed on disk.
      if (now - last_watch >= kWatchInterval) {
        last_watch = now;
        const auto t = mtime(options_.scenario_file);
        if (t && watched_mtime_ && *t != *watched_mtime_) {
          watched_mtime_ = t;
          note(tui::LogEntry::Kind::kInfo, "scenario file changed on disk: reloading");
          reload();
          dirty = true;
        }
      }
      // 4. Redraw.
      const auto since = Clock::now() - last_draw;
      if (dirty || (stepping() && since >= kFrame) || since >= kPausedRefresh) {
        draw();
        last_draw = Clock::now();
        dirty = false;
        ++frames_in_window_;
      }
    }
  }

  // Best effort when an exception leaves the loop: flush the run's files.
  void finish_after_error() noexcept {
    try {
      finish();
    } catch (...) {
    }
  }

 private:
  [[nodiscard]] double dt() const { return runner_->simulation().params().dt; }
  [[nodiscard]] bool running() const { return !finished_ && runner_->status() == RunStatus::kRunning; }
  [[nodiscard]] bool stepping() const { return !ui_.paused && running(); }

  int quit(int code) {
    finish();
    return code;
  }

  void finish() {
    if (finished_) return;
    finished_ = true;
    runner_->finish(runner_->status() == RunStatus::kRunning ? RunStatus::kInterrupted
                                                             : runner_->status());
  }

  void step_once() {
    const bool more = runner_->step();
    const auto& o = runner_->simulation().observables();
    history_.push({.time = o.dynamics_time, .kinetic_energy = o.kinetic_energy, .moving = o.moving,
                   .rain_intensity = o.rain_intensity, .water = o.total_water});
    if (ui_.follow >= 0) {
      const auto& p = runner_->simulation().particles();
      if (ui_.follow < p.size()) tui::update_track(ui_, p.x[ui_.follow], p.y[ui_.follow]);
    }
    ++steps_in_window_;
    if (runner_->pause_requested()) {
      ui_.paused = true;
      note(tui::LogEntry::Kind::kInfo, "paused by the scenario (space resumes)");
    }
    if (!more || runner_->status() != RunStatus::kRunning) {
      if (runner_->status() == RunStatus::kCompleted) note(tui::LogEntry::Kind::kInfo, "run completed");
      ui_.paused = true;
      debt_ = 0;
    }
  }

  void count_rate(Clock::time_point now) {
    if (now - rate_start_ >= std::chrono::seconds(1)) {
      const double seconds = std::chrono::duration<double>(now - rate_start_).count();
      steps_per_second_ = steps_in_window_ / seconds;
      frames_per_second_ = frames_in_window_ / seconds;
      steps_in_window_ = 0;
      frames_in_window_ = 0;
      rate_start_ = now;
    }
  }

  void note(tui::LogEntry::Kind kind, std::string text) {
    const double t = runner_ ? runner_->simulation().observables().rain_time : 0;
    log_.push_back({kind, t, std::move(text)});
    if (log_.size() > kMaxLog) log_.erase(log_.begin(), log_.begin() + static_cast<long>(kMaxLog / 5));
  }

  void sync_log() {
    const auto& lines = runner_->log();
    for (; runner_log_seen_ < lines.size(); ++runner_log_seen_) {
      const LogLine& l = lines[runner_log_seen_];
      log_.push_back({log_kind(l.kind), l.rain_time, l.text});
    }
    if (log_.size() > kMaxLog) log_.erase(log_.begin(), log_.begin() + static_cast<long>(kMaxLog / 5));
  }

  // Returns an exit code when the input asks to quit.
  std::optional<int> handle(const tui::InputEvent& event) {
    if (event.key == tui::keys::kResize) terminal_.force_redraw();
    const tui::Layout layout = tui::compute_layout(terminal_.width(), terminal_.height());
    const tui::Response r = tui::handle_input(ui_, event, snapshot_, layout);
    if (!r.text.empty() && r.request != tui::Request::kRunLua) note(tui::LogEntry::Kind::kInfo, r.text);
    switch (r.request) {
      case tui::Request::kNone: break;
      case tui::Request::kQuit: return 0;
      case tui::Request::kStep:
        if (running()) step_once();
        else note(tui::LogEntry::Kind::kInfo, "the run is over: R restarts it");
        break;
      case tui::Request::kToggleRain: toggle_rain(); break;
      case tui::Request::kExport: export_now(); break;
      case tui::Request::kReload: reload(); break;
      case tui::Request::kRedraw: terminal_.force_redraw(); break;
      case tui::Request::kRunLua:
        note(tui::LogEntry::Kind::kScript, ":" + r.text);
        try {
          runner_->run_lua(r.text);
        } catch (const std::exception& e) {
          note(tui::LogEntry::Kind::kError, e.what());
        }
        break;
      case tui::Request::kSpeedChanged:
      case tui::Request::kPauseChanged:
        debt_ = 0;  // the lag is measured from the last change
        if (!ui_.paused && !running())
          note(tui::LogEntry::Kind::kInfo, "the run is over: R restarts it");
        break;
    }
    return std::nullopt;
  }

  void toggle_rain() {
    const double now = runner_->simulation().params().rain_intensity;
    try {
      if (now > 0) {
        rain_before_off_ = now;
        runner_->apply(engine::SetRainIntensity{0});
        note(tui::LogEntry::Kind::kInfo, "rain off (r turns it back on)");
      } else {
        const double on = rain_before_off_ > 0 ? rain_before_off_ : 1.0;
        runner_->apply(engine::SetRainIntensity{on});
        note(tui::LogEntry::Kind::kInfo, "rain on, I = " + tui::format_number(on));
      }
    } catch (const std::exception& e) {
      note(tui::LogEntry::Kind::kError, e.what());
    }
  }

  void export_now() {
    try {
      note(tui::LogEntry::Kind::kInfo,
           options_.export_now ? options_.export_now(*runner_)
                               : runner_->export_now(Runner::ExportMode::kBackground));
    } catch (const std::exception& e) {
      note(tui::LogEntry::Kind::kError, std::string("export failed: ") + e.what());
    }
  }

  void reload() {
    if (!options_.make_runner) {
      note(tui::LogEntry::Kind::kInfo, "reload is not available in this session");
      return;
    }
    watched_mtime_ = mtime(options_.scenario_file);
    finish();  // flush the old run's files before the new run opens the folder
    try {
      std::unique_ptr<Runner> fresh = options_.make_runner();
      owned_ = std::move(fresh);  // the previous owned runner (if any) is released here
      runner_ = owned_.get();
      runner_log_seen_ = 0;
      finished_ = false;
      history_.clear();
      tui::set_follow(ui_, -1);
      debt_ = 0;
      note(tui::LogEntry::Kind::kInfo, "reloaded " + runner_->scenario_name() + ", restarted at t = 0");
    } catch (const std::exception& e) {
      ui_.paused = true;
      note(tui::LogEntry::Kind::kError, std::string("reload failed: ") + e.what());
    }
  }

  void draw() {
    runner_->poll();  // a background export may have finished
    sync_log();
    tui::RunInfo info;
    info.scenario = runner_->scenario_name();
    info.seed = runner_->seed();
    info.until = runner_->until();
    info.paused = ui_.paused;
    info.state = finished_ && runner_->status() == RunStatus::kRunning
                     ? "stopped"
                     : state_name(runner_->status(), ui_.paused);
    info.speed = ui_.speed();
    info.behind = tui::is_max_speed(ui_.speed()) ? 0 : debt_ / ui_.speed();
    info.steps_per_second = steps_per_second_;
    info.frames_per_second = stepping() ? frames_per_second_ : 0;  // paused: redraws on demand
    const std::size_t shown = std::min<std::size_t>(log_.size(), 60);
    info.log.assign(log_.end() - static_cast<long>(shown), log_.end());
    tui::fill_snapshot(snapshot_, runner_->simulation(), std::move(info));

    const int w = terminal_.width(), h = terminal_.height();
    if (buffer_.width() != w || buffer_.height() != h) buffer_.resize(w, h);
    const tui::Layout layout = tui::compute_layout(w, h);
    if (!layout.too_small) follow_in_view(layout);
    tui::draw_screen(buffer_, snapshot_, ui_, history_, tui::glyphs_for(terminal_.unicode()));
    terminal_.present(buffer_);
  }

  // When zoomed in, keep the followed particle inside the middle of the map.
  void follow_in_view(const tui::Layout& layout) {
    if (ui_.follow < 0 || ui_.follow >= snapshot_.size() || !snapshot_.on_slope(ui_.follow)) return;
    if (ui_.viewport.zoom <= tui::kMinZoom) return;
    const tui::MapTransform t = tui::map_transform(ui_, snapshot_, layout);
    const int c = t.col(snapshot_.x[ui_.follow]) - t.area.x, r = t.row(snapshot_.y[ui_.follow]) - t.area.y;
    if (c < t.area.w / 5 || c > t.area.w * 4 / 5 || r < t.area.h / 5 || r > t.area.h * 4 / 5)
      tui::centre_on(ui_.viewport, snapshot_.x[ui_.follow], snapshot_.y[ui_.follow]);
  }

  const LiveOptions& options_;
  tui::Terminal& terminal_;
  Runner* runner_;                // the original runner, or owned_ after a reload
  std::unique_ptr<Runner> owned_;
  tui::UiState ui_;
  tui::History history_;
  tui::Snapshot snapshot_;
  tui::CellBuffer buffer_;
  std::vector<tui::LogEntry> log_;
  std::size_t runner_log_seen_ = 0;
  double debt_ = 0;               // [sim time] owed to the requested speed
  bool finished_ = false;         // runner_->finish() was called
  double rain_before_off_ = 0;
  std::optional<std::filesystem::file_time_type> watched_mtime_;
  Clock::time_point rate_start_ = Clock::now();
  long steps_in_window_ = 0;
  long frames_in_window_ = 0;
  double steps_per_second_ = 0;
  double frames_per_second_ = 0;
};

}  // namespace

int run_live(Runner& runner, const LiveOptions& options) {
  std::exception_ptr error;
  int code = 0;
  {
    tui::TerminalOptions terminal_options;
    terminal_options.mouse = options.mouse;
    terminal_options.no_color = std::getenv("NO_COLOR");
    tui::Terminal terminal(terminal_options);
    LiveLoop loop(runner, options, terminal);
    try {
      code = loop.run();
    } catch (...) {
      loop.finish_after_error();
      error = std::current_exception();
    }
  }  // the terminal is restored here, before anything is reported
  if (error) std::rethrow_exception(error);
  return code;
}

}  // namespace rainslide::app
