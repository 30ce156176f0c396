// The live loop: poll input every ~15 ms, step the runner within a per-frame budget at the
// requested speed (sim time per real second), redraw about 30 times per second.
#include "app/live.hpp"

#include <algorithm>
#include <array>
#include <functional>
#include <iterator>
#include <memory>
#include <string>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <exception>
#include <optional>
#include <system_error>
#include <utility>
#include <vector>

#include "app/animate.hpp"
#include "app/snapshot_file.hpp"
#include "tui/history.hpp"
#include "tui/lanes.hpp"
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
// Inside a step (between its sub-steps) the engine waits while a frame is drawn, about 20 ms at
// N = 250 000: there a frame every 50 ms (~20 a second) keeps a large avalanche moving on
// screen and leaves the engine about 60 % of the time.
constexpr auto kSubstepFrame = std::chrono::milliseconds(50);
constexpr auto kStepChunk = std::chrono::milliseconds(15);   // input is polled between chunks
constexpr auto kMinChunk = std::chrono::milliseconds(4);
constexpr auto kIdlePoll = std::chrono::milliseconds(15);
constexpr auto kPausedRefresh = std::chrono::milliseconds(500);
constexpr auto kWatchInterval = std::chrono::seconds(1);
constexpr std::size_t kViewLog = 5000;   // lines the view keeps for scrolling back
constexpr std::size_t kLogWindow = 200;  // lines handed to a frame (more than any pane shows)

// Rain intensities the i / I keys step through; above the last one I doubles.
constexpr double kRainLadder[] = {0, 0.25, 0.5, 1, 2, 4, 8};
constexpr double kSlopeStep = 1;  // [deg] per a / A
// The speed an avalanche is watched at after N: 5 time units per second.
constexpr int kWatchSpeedIndex = [] {
  int k = 0;
  while (k + 1 < static_cast<int>(tui::kSpeeds.size()) && tui::kSpeeds[static_cast<std::size_t>(k)] < 5) ++k;
  return k;
}();

// The rewind ring: a snapshot every kRingInterval on the dynamics clock and at every event's
// start, the last kRingSize of them, fewer when they would hold more than kRingBytes
// (docs/performance.md gives the figures).
constexpr double kRingInterval = 25;  // [time]
constexpr std::size_t kRingSize = 32;
constexpr std::size_t kRingBytes = std::size_t{512} << 20;
// An avalanche's start adds one only when the ring's copies keep to 1/kRingCopyShare of the wall
// time since the last: a copy of a 500 x 500 slope takes about 50 ms and its small avalanches
// can start every 100 ms. A rewind to an avalanche replays from an earlier one then.
constexpr int kRingCopyShare = 20;
constexpr auto kQuietRewind = std::chrono::seconds(1);  // a shorter replay shows no progress

// "paused" and "running" while the run is on, else its status ("script error" ...).
std::string state_text(RunStatus status, bool paused) {
  if (status == RunStatus::kRunning) return paused ? "paused" : "running";
  std::string text = status_name(status);
  std::replace(text.begin(), text.end(), '_', ' ');
  return text;
}

// A setting as typed: 0.25, 2, 23 (no trailing zeros).
std::string setting(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

double next_rain(double now, bool up) {
  if (up) {
    for (const double rung : kRainLadder)
      if (rung > now * (1 + 1e-12)) return rung;
    return now * 2;
  }
  if (now > kRainLadder[std::size(kRainLadder) - 1] * (1 + 1e-12)) return now / 2;
  double below = 0;
  for (const double rung : kRainLadder)
    if (rung < now * (1 - 1e-12)) below = rung;
  return below;
}

std::optional<std::filesystem::file_time_type> mtime(const std::filesystem::path& path) {
  if (path.empty()) return std::nullopt;
  std::error_code ec;
  const auto t = std::filesystem::last_write_time(path, ec);
  if (ec) return std::nullopt;
  return t;
}

// Lane B after a fork: a second run stepped in lockstep with the view's run (lane A).
struct LaneB {
  std::unique_ptr<Runner> runner;
  std::string label;        // what differs: "rain stopped at t = 20" ...
  tui::History history;
  tui::Snapshot snapshot;
  std::size_t log_seen = 0;  // sequence number of its next log line to copy
  bool finished = false;     // runner->finish() was called
};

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
    runner.accept_restore_requests(true);
    remember(runner.snapshot());  // the start: the oldest place '<' goes back to
    watched_mtime_ = mtime(options.scenario_file);
    note(tui::LogEntry::Kind::kInfo, "live view: ? for help, q to quit");
    if (!runner.options().out_dir.empty())
      note(tui::LogEntry::Kind::kInfo, "run folder: " + runner.options().out_dir.string());
    take_pause();  // the scenario's start may have failed or asked for a pause
  }

  int run() {
    draw();  // a first frame, so input handling always has a snapshot and a layout
    auto last_tick = Clock::now();
    last_draw_ = Clock::now() - kFrame;
    auto last_watch = Clock::now();
    bool dirty = true;
    for (;;) {
      if (const int signal_number = tui::Terminal::stop_signal()) return quit(128 + signal_number);
      // 1. Input: wait a little when there is nothing to simulate, else just drain.
      const bool busy = stepping() && (tui::is_max_speed(ui_.speed()) || debt_ >= dt());
      Clock::duration timeout = kIdlePoll;
      if (busy) timeout = Clock::duration::zero();
      else if (stepping()) timeout = std::clamp<Clock::duration>(last_draw_ + kFrame - Clock::now(), Clock::duration::zero(), kIdlePoll);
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
        const auto chunk_end = std::clamp<Clock::time_point>(last_draw_ + kFrame, now + kMinChunk,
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
      const auto since = Clock::now() - last_draw_;
      if (dirty || (stepping() && since >= kFrame) || since >= kPausedRefresh) {
        draw_frame();
        dirty = false;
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
  // Lane A (the run) is on.
  [[nodiscard]] bool running() const { return !finished_ && runner_->status() == RunStatus::kRunning; }
  [[nodiscard]] bool lane_b_running() const {
    return lane_b_ && !lane_b_->finished && lane_b_->runner->status() == RunStatus::kRunning;
  }
  [[nodiscard]] int lane_count() const { return lane_b_ ? 2 : 1; }
  [[nodiscard]] const engine::Simulation& lane_simulation(int k) const {
    return k == 0 || !lane_b_ ? runner_->simulation() : lane_b_->runner->simulation();
  }
  [[nodiscard]] bool any_running() const { return running() || lane_b_running(); }
  [[nodiscard]] bool stepping() const { return !ui_.paused && any_running(); }

  int quit(int code) {
    finish();
    return code;
  }

  void finish() {
    finish_lane_b();
    if (finished_) return;
    finished_ = true;
    runner_->finish(runner_->status() == RunStatus::kRunning ? RunStatus::kInterrupted
                                                             : runner_->status());
  }

  void finish_lane_b() {
    if (!lane_b_ || lane_b_->finished) return;
    lane_b_->finished = true;
    Runner& b = *lane_b_->runner;
    b.finish(b.status() == RunStatus::kRunning ? RunStatus::kInterrupted : b.status());
  }

  static void push_history(tui::History& history, const Runner& runner) {
    const auto& o = runner.simulation().observables();
    history.push({.time = o.dynamics_time, .kinetic_energy = o.kinetic_energy, .moving = o.moving,
                  .rain_intensity = o.rain_intensity, .water = o.total_water});
  }

  void draw_frame() {
    last_frame_start_ = Clock::now();
    draw();
    last_draw_ = Clock::now();
    ++frames_in_window_;
  }

  // One step of each lane still running (in lockstep: the same dynamics clock), then what the
  // steps asked for. A lane that is over keeps its last sample in the chart, so both charts
  // keep the same columns.
  void step_once() {
    // A step of a large avalanche runs many sub-steps (a 500 x 500 slope's take about 0.15 s):
    // the map is drawn between them when a frame is due, so it keeps moving (the engine waits
    // meanwhile). Keys wait for the step's end.
    // The frame goes to the sub-step end nearest its due time (the frames' start 50 ms apart
    // on average, whatever a sub-step costs).
    auto substep_start = Clock::now();
    const auto draw_if_due = [this, &substep_start](const engine::Simulation&) {
      const auto now = Clock::now();
      const auto substep = now - substep_start;
      if (now - last_frame_start_ + substep / 2 >= kSubstepFrame) draw_frame();
      substep_start = Clock::now();
    };
    if (running()) {
      const std::size_t events_before = runner_->simulation().events().size();
      const bool more = runner_->step(draw_if_due);
      const auto& o = runner_->simulation().observables();
      if (runner_->status() == RunStatus::kRunning) {
        const bool event_started = runner_->simulation().events().size() > events_before;
        if (event_started) event_steps_.push_back(o.step);  // the step its first trigger came in
        const bool copy_affordable = Clock::now() - last_ring_copy_end_ >= kRingCopyShare * last_ring_copy_;
        if ((event_started && copy_affordable) || o.dynamics_time >= next_ring_time_) remember_now();
      }
      if (ui_.follow >= 0) {
        const auto& p = runner_->simulation().particles();
        if (ui_.follow < p.size()) tui::update_track(ui_, p.x[ui_.follow], p.y[ui_.follow]);
      }
      if (!more || runner_->status() != RunStatus::kRunning) {
        if (runner_->status() == RunStatus::kCompleted)
          note(tui::LogEntry::Kind::kInfo, lane_b_ ? "lane A completed" : "run completed");
      }
    }
    push_history(history_, *runner_);
    if (lane_b_) {
      Runner& b = *lane_b_->runner;
      if (lane_b_running()) {
        substep_start = Clock::now();
        b.step(draw_if_due);
        if (b.status() == RunStatus::kCompleted) note_b(tui::LogEntry::Kind::kInfo, "lane B completed");
      }
      push_history(lane_b_->history, b);
    }
    ++steps_in_window_;
    fork_when_planned();
    if (runner_->take_next_avalanche_request() ||
        (lane_b_ && lane_b_->runner->take_next_avalanche_request()))
      start_chase();
    follow_chase();
    take_pause();
    take_restore();
    take_fork();
    if (!any_running()) {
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

  // The view's notes go through the run's log, so DIR/log.txt has them too.
  void note(tui::LogEntry::Kind kind, std::string text) {
    runner_->log(kind, std::move(text));
    sync_log();
  }

  // Copies the run's new lines (by sequence number: none skipped when the run's log drops old
  // ones) into the view's log, without the details meant for log.txt only.
  // With two lanes each line carries its lane's tag.
  void sync_log() {
    std::size_t added = copy_log(*runner_, runner_log_seen_, lane_b_ ? "[A] " : "");
    if (lane_b_) added += copy_log(*lane_b_->runner, lane_b_->log_seen, "[B] ");
    // Scrolled back: keep the lines being read in place while new ones arrive.
    if (ui_.log_scroll > 0) ui_.log_scroll = std::min(ui_.log_scroll + added, log_.size() - 1);
  }

  std::size_t copy_log(const Runner& runner, std::size_t& seen, const std::string& tag) {
    const tui::LogBuffer& lines = runner.log();
    std::size_t added = 0;
    for (seen = std::max(seen, lines.first()); seen < lines.end(); ++seen) {
      const LogLine& l = lines.at(seen);
      if (l.kind == LogLine::Kind::kDetail) continue;
      log_.push(tag.empty() ? l : LogLine{l.kind, l.rain_time, tag + l.text});
      ++added;
    }
    return added;
  }

  void note_b(tui::LogEntry::Kind kind, std::string text) {
    lane_b_->runner->log(kind, std::move(text));
    sync_log();
  }

  // N / next_avalanche(): full speed until the next event starts, then a speed a class can
  // follow (5x, or slower if the view already ran slower), then a pause when it ends.
  void start_chase() {
    if (!any_running()) return note(tui::LogEntry::Kind::kInfo, "the run is over: R restarts it");
    if (chase_ == Chase::kOff) chase_speed_ = ui_.speed_index;
    chase_ = Chase::kToStart;
    for (int k = 0; k < lane_count(); ++k) chase_from_[static_cast<std::size_t>(k)] = lane_simulation(k).events().size();
    ui_.speed_index = static_cast<int>(tui::kSpeeds.size()) - 1;
    ui_.paused = false;
    debt_ = 0;
    note(tui::LogEntry::Kind::kInfo, "running at full speed to the next avalanche (it slows down to "
                                     "watch it and pauses when it ends)");
  }

  void follow_chase() {
    if (chase_ == Chase::kOff) return;
    if (chase_ == Chase::kToStart)  // the first lane whose next avalanche starts
      for (int k = 0; k < lane_count(); ++k)
        if (lane_simulation(k).events().size() > chase_from_[static_cast<std::size_t>(k)]) {
          chase_lane_ = k;
          chase_event_ = chase_from_[static_cast<std::size_t>(k)];
          break;
        }
    if (chase_lane_ >= lane_count()) chase_lane_ = 0;
    const auto& events = lane_simulation(chase_lane_).events();
    const std::string lane = lane_b_ ? std::string("lane ") + "AB"[chase_lane_] + ": " : "";
    if (chase_ == Chase::kToStart && events.size() > chase_event_) {
      chase_ = Chase::kToEnd;
      ui_.speed_index = std::min(chase_speed_, kWatchSpeedIndex);
      debt_ = 0;
      note(tui::LogEntry::Kind::kInfo,
           lane + "avalanche " + std::to_string(events[chase_event_].id) + " started: watching at " +
               speed_text(ui_.speed()) + ", it pauses when it ends");
    }
    if (chase_ == Chase::kToEnd && chase_event_ < events.size() && !events[chase_event_].ongoing()) {
      chase_ = Chase::kOff;
      ui_.paused = true;
      debt_ = 0;
      const auto& e = events[chase_event_];
      note(tui::LogEntry::Kind::kInfo,
           lane + "avalanche " + std::to_string(e.id) + " ended (" + std::to_string(e.particles) +
               (e.particles == 1 ? " particle" : " particles") + "): paused; N runs to the next");
    }
  }

  static std::string speed_text(double speed) {
    char text[32];
    std::snprintf(text, sizeof text, "%gx", speed);
    return text;
  }

  void cancel_chase(const char* why) {
    if (chase_ == Chase::kOff) return;
    chase_ = Chase::kOff;
    note(tui::LogEntry::Kind::kInfo, std::string("run to the next avalanche cancelled: ") + why);
  }

  // Acts on a pause the run asked for (pause(), a script error).
  void take_pause() {
    PauseRequest request = runner_->take_pause_request();
    if (lane_b_)
      if (const PauseRequest b = lane_b_->runner->take_pause_request(); b != PauseRequest::kNone)
        request = request == PauseRequest::kNone ? b : request;
    switch (request) {
      case PauseRequest::kNone: return;
      case PauseRequest::kScript: note(tui::LogEntry::Kind::kInfo, "paused by the scenario (space resumes)"); break;
      case PauseRequest::kScriptError: break;  // the runner said why and what to do
    }
    ui_.paused = true;
    debt_ = 0;
  }

  // Returns an exit code when the input asks to quit.
  std::optional<int> handle(const tui::InputEvent& event) {
    if (event.key == tui::keys::kResize) terminal_.force_redraw();
    const tui::Layout layout = screen_layout();
    const tui::Response r = tui::handle_input(ui_, event, snapshot_, layout);
    if (!r.text.empty() && r.request != tui::Request::kRunLua) note(tui::LogEntry::Kind::kInfo, r.text);
    switch (r.request) {
      case tui::Request::kNone: break;
      case tui::Request::kQuit: return 0;
      case tui::Request::kStep:
        if (any_running()) step_once();
        else note(tui::LogEntry::Kind::kInfo, "the run is over: R restarts it");
        break;
      case tui::Request::kToggleRain: toggle_rain(); break;
      case tui::Request::kRainUp:
      case tui::Request::kRainDown: step_rain(r.request == tui::Request::kRainUp); break;
      case tui::Request::kSlopeUp:
      case tui::Request::kSlopeDown: step_slope(r.request == tui::Request::kSlopeUp ? kSlopeStep : -kSlopeStep); break;
      case tui::Request::kExport: export_now(); break;
      case tui::Request::kReload: reload(); break;
      case tui::Request::kRedraw: terminal_.force_redraw(); break;
      case tui::Request::kRewind: rewind(); break;
      case tui::Request::kRewindEvent: rewind_to_event(); break;
      case tui::Request::kBookmark: bookmark(); break;
      case tui::Request::kListBookmarks: list_bookmarks(); break;
      case tui::Request::kNextAvalanche: start_chase(); break;
      case tui::Request::kFork: fork_rain_switched(); break;
      case tui::Request::kCloseLane: close_lane_b("closed"); break;
      case tui::Request::kSaveSnapshot: save_snapshot(); break;
      case tui::Request::kSaveClip: save_clip(); break;
      case tui::Request::kRunLua:
        note(tui::LogEntry::Kind::kScript, ":" + r.text);
        // Both lanes run it: after a fork the one difference between them stays the branch.
        for (Runner* lane : lanes()) {
          try {
            lane->run_lua(r.text);
          } catch (const std::exception& e) {
            note(tui::LogEntry::Kind::kError, e.what());
          }
        }
        sync_log();
        take_pause();
        take_restore();
        take_fork();
        break;
      case tui::Request::kSpeedChanged:
      case tui::Request::kPauseChanged:
        debt_ = 0;  // the lag is measured from the last change
        cancel_chase("the speed or pause changed by hand");
        if (!ui_.paused && !any_running())
          note(tui::LogEntry::Kind::kInfo, "the run is over: R restarts it");
        break;
    }
    return std::nullopt;
  }

  // The lanes on screen: A, then B if there is one.
  [[nodiscard]] std::vector<Runner*> lanes() {
    std::vector<Runner*> out{runner_};
    if (lane_b_running()) out.push_back(lane_b_->runner.get());
    return out;
  }

  // Keys act on every lane: r switches the rain as lane A's is (off in both, or on in both);
  // I/i and A/a step each lane's own value.
  void toggle_rain() {
    const double now = runner_->simulation().params().rain_intensity;
    const std::string both = lane_b_ ? " in both lanes" : "";
    try {
      if (now > 0) {
        rain_before_off_ = now;
        for (Runner* lane : lanes()) lane->apply(engine::SetRainIntensity{0});
        note(tui::LogEntry::Kind::kInfo, "rain off" + both + " (r turns it back on)");
      } else {
        const double on = rain_before_off_ > 0 ? rain_before_off_ : 1.0;
        for (Runner* lane : lanes()) lane->apply(engine::SetRainIntensity{on});
        note(tui::LogEntry::Kind::kInfo, "rain on" + both + ", I = " + tui::format_number(on));
      }
    } catch (const std::exception& e) {
      note(tui::LogEntry::Kind::kError, e.what());
    }
  }

  void step_rain(bool up) {
    if (!any_running()) return note(tui::LogEntry::Kind::kWarning, "the run is over: R restarts it");
    for (Runner* lane : lanes()) {
      const double before = lane->simulation().params().rain_intensity;
      const double after = next_rain(before, up);
      lane->apply(engine::SetRainIntensity{after});
      if (lane->simulation().params().rain_intensity != after) continue;  // rejected: logged
      if (after > 0 && lane == runner_) rain_before_off_ = after;
      lane->log(tui::LogEntry::Kind::kInfo, "rain I = " + setting(after) + " (was " + setting(before) + ")");
    }
    sync_log();
  }

  void step_slope(double change) {
    if (!any_running()) return note(tui::LogEntry::Kind::kWarning, "the run is over: R restarts it");
    for (Runner* lane : lanes()) {
      const double before = lane->simulation().params().slope_angle;
      const double after = before + change;
      lane->apply(engine::SetParam{"slope_angle", after});  // the path of set{slope_angle = ...}
      if (lane->simulation().params().slope_angle != after) continue;  // rejected: logged
      lane->log(tui::LogEntry::Kind::kInfo,
                "slope angle " + setting(after) + " deg (was " + setting(before) + " deg)");
    }
    sync_log();
  }

  // F: lane B, where the rain is switched from here (stopped if it rains, else started).
  void fork_rain_switched() {
    if (!running()) return note(tui::LogEntry::Kind::kWarning, "the run is over: R restarts it");
    const double now = runner_->simulation().params().rain_intensity;
    const double other = now > 0 ? 0 : (rain_before_off_ > 0 ? rain_before_off_ : 1.0);
    const std::string t = tui::format_number(runner_->simulation().observables().rain_time);
    const engine::Command change{engine::SetRainIntensity{other}};
    fork_lane([&](const Runner::Progress& p) { return runner_->fork(Runner::Change{change}, p); },
              other == 0 ? "rain stopped at t = " + t : "rain I = " + setting(other) + " from t = " + t);
  }

  // --branch-at T --branch CODE in the view: lane B forks when lane A's rain clock reaches T.
  void fork_when_planned() {
    if (branch_done_ || options_.branch_at < 0 || !running()) return;
    const double t = runner_->simulation().observables().rain_time;
    if (t < options_.branch_at) return;
    branch_done_ = true;
    const LuaLine line{options_.branch_code};
    fork_lane([&](const Runner::Progress& p) { return runner_->fork(Runner::Change{line}, p); },
              options_.branch_code + " from t = " + tui::format_number(t));
  }

  // A branch(fn) the scenario or the ':' line called.
  void take_fork() {
    if (lane_b_ && lane_b_->runner->take_fork_request())
      note_b(tui::LogEntry::Kind::kWarning, "branch(): two lanes at most; X closes lane B first");
    const auto request = runner_->take_fork_request();
    if (!request) return;
    if (lane_b_)
      return note(tui::LogEntry::Kind::kWarning, "branch(): two lanes at most; X closes lane B first");
    const std::string t = tui::format_number(runner_->simulation().observables().rain_time);
    const std::string what = !request->label.empty() ? request->label
                             : request->line         ? ":" + *request->line
                                                     : "branch() call " + std::to_string(request->ordinal);
    fork_lane([&](const Runner::Progress& p) { return runner_->fork(*request, p); }, what + " from t = " + t);
  }

  void fork_lane(const std::function<std::unique_ptr<Runner>(const Runner::Progress&)>& make,
                 const std::string& label) {
    if (lane_b_)
      return note(tui::LogEntry::Kind::kWarning, "two lanes already: X closes lane B, then fork again");
    std::unique_ptr<Runner> b;
    try {
      b = make(progress_line("forking"));
    } catch (const std::exception& e) {
      rewinding_.clear();
      ui_.paused = true;
      return note(tui::LogEntry::Kind::kError, std::string("fork failed, the run goes on: ") + e.what());
    }
    rewinding_.clear();
    cancel_chase("a lane forked");
    note(tui::LogEntry::Kind::kInfo, "lane A goes on as it was; lane B: " + label);
    lane_b_.emplace();
    lane_b_->runner = std::move(b);
    lane_b_->label = label;
    lane_b_->history = history_;  // the same past
    ui_.lanes = true;
    const auto& dir = lane_b_->runner->options().out_dir;
    note_b(tui::LogEntry::Kind::kInfo, label + (dir.empty() ? std::string() : "; files in " + dir.string()) +
                                           " (X closes it)");
  }

  void close_lane_b(const std::string& why) {
    if (!lane_b_) return note(tui::LogEntry::Kind::kInfo, "one lane only: F forks a second");
    finish_lane_b();
    const auto dir = lane_b_->runner->options().out_dir;
    const auto dir_a = runner_->options().out_dir;
    note_b(tui::LogEntry::Kind::kInfo,
           "lane B " + why + (dir.empty() ? std::string() : "; its files are complete in " + dir.string() +
                                                                 " (compare: rainslide plot " + dir_a.string() +
                                                                 " " + dir.string() + ")"));
    lane_b_.reset();
    ui_.lanes = false;
    cancel_chase("lane B closed");
  }

  // The view's progress line while a replay runs for more than a second (a rewind, a fork).
  Runner::Progress progress_line(std::string what) {
    const auto started = Clock::now();
    auto last_frame = std::make_shared<Clock::time_point>(started);
    return [this, started, last_frame, what](std::int64_t done, std::int64_t total) {
      const auto now = Clock::now();
      if (now - started < kQuietRewind || now - *last_frame < kFrame || total <= 0) return;
      *last_frame = now;
      rewinding_ = what + " " + std::to_string(done * 100 / total) + "%";
      draw();
    };
  }

  // Takes a snapshot of the run for the ring, timing the copy (kRingCopyShare).
  void remember_now() {
    const auto start = Clock::now();
    RunSnapshot snapshot = runner_->snapshot();
    last_ring_copy_end_ = Clock::now();
    last_ring_copy_ = last_ring_copy_end_ - start;
    remember(std::move(snapshot));
  }

  // Keeps a snapshot in the ring, dropping the oldest beyond the ring's bounds.
  void remember(RunSnapshot snapshot) {
    next_ring_time_ = snapshot.dynamics_time + kRingInterval;
    const std::size_t bytes = std::max<std::size_t>(snapshot.bytes(), 1);
    const std::size_t keep = std::clamp<std::size_t>(kRingBytes / bytes, 2, kRingSize);
    ring_.push_back(std::move(snapshot));
    while (ring_.size() > keep) ring_.pop_front();
  }

  [[nodiscard]] std::int64_t current_step() const { return runner_->simulation().observables().step; }

  // The newest ring snapshot at or before `step`, if any.
  [[nodiscard]] const RunSnapshot* ring_at_or_before(std::int64_t step) const {
    for (auto it = ring_.rbegin(); it != ring_.rend(); ++it)
      if (it->step <= step) return &*it;
    return nullptr;
  }

  void rewind() {
    const std::int64_t now = current_step();
    const RunSnapshot* target = now > 0 ? ring_at_or_before(now - 1) : nullptr;
    if (!target) return note(tui::LogEntry::Kind::kInfo, "rewind: no earlier snapshot (the ring keeps the last " + std::to_string(kRingSize) + ")");
    restore(*target, target->step, "rewound to");
  }

  // Just before the latest event that started before now: the ring snapshot before it, then
  // on to the step before its first trigger.
  void rewind_to_event() {
    const std::int64_t now = current_step();
    for (auto it = event_steps_.rbegin(); it != event_steps_.rend(); ++it) {
      const std::int64_t before = *it - 1;
      if (before >= now) continue;
      const RunSnapshot* from = ring_at_or_before(before);
      if (!from) break;
      restore(*from, before, "back to just before the avalanche of step " + std::to_string(*it) + ":");
      return;
    }
    note(tui::LogEntry::Kind::kInfo, "rewind: no avalanche started before now (in the ring's reach)");
  }

  void bookmark() {
    if (!running()) return note(tui::LogEntry::Kind::kWarning, "the run is over: R restarts it");
    std::string name;
    for (int n = static_cast<int>(runner_->bookmarks().size()) + 1;; ++n) {
      name = 'b';  // (not "b" + ...: GCC 12 warns falsely, -Wrestrict)
      name += std::to_string(n);
      if (!runner_->find_bookmark(name)) break;
    }
    runner_->bookmark(name);
    note(tui::LogEntry::Kind::kInfo, "bookmark " + name + " at t = " +
                                         tui::format_number(runner_->simulation().observables().rain_time) +
                                         " (:restore(\"" + name + "\") goes back; B lists them)");
  }

  void list_bookmarks() {
    if (runner_->bookmarks().empty())
      return note(tui::LogEntry::Kind::kInfo, "no bookmarks yet: b sets one, or :snapshot(\"name\")");
    for (const RunSnapshot& b : runner_->bookmarks())
      note(tui::LogEntry::Kind::kInfo, "bookmark " + b.name + ": t = " + tui::format_number(b.rain_time) +
                                           ", dynamics " + tui::format_number(b.dynamics_time) +
                                           ", step " + std::to_string(b.step) + "  (:restore(\"" +
                                           b.name + "\"))");
  }

  // A restore(name) the scenario or the ':' line asked for.
  void take_restore() {
    const std::optional<std::string> name = runner_->take_restore_request();
    if (!name) return;
    const RunSnapshot* bookmark = runner_->find_bookmark(*name);
    if (!bookmark) return note(tui::LogEntry::Kind::kWarning, "restore: no bookmark " + *name);
    const RunSnapshot copy = *bookmark;  // the runner holding it is about to be replaced
    restore(copy, copy.step, "restored " + *name + ":");
  }

  // Replaces the run by one restored from `from` (replayed from the start, then stepped on to
  // `step`), paused there; the old run's folder is flushed and kept.
  void restore(const RunSnapshot& from, std::int64_t step, const std::string& what) {
    const Runner::Progress progress = progress_line("rewinding");
    std::unique_ptr<Runner> fresh;
    try {
      fresh = runner_->restore(from, progress, step);
    } catch (const std::exception& e) {
      rewinding_.clear();
      ui_.paused = true;
      return note(tui::LogEntry::Kind::kError, std::string("rewind failed, the run goes on: ") + e.what());
    }
    rewinding_.clear();
    if (lane_b_) close_lane_b("ended by the rewind (lane A went back)");
    finish();  // the old run's files are complete and stay where they are
    owned_ = std::move(fresh);
    runner_ = owned_.get();
    chase_ = Chase::kOff;
    runner_log_seen_ = runner_->log().end();  // the replay's lines are log.txt's only
    finished_ = false;
    const auto& o = runner_->simulation().observables();
    // The future after the restored step is rewritten: forget what the view kept of it.
    history_.truncate(o.dynamics_time);
    clip_.clear();
    while (!ring_.empty() && ring_.back().step > o.step) ring_.pop_back();
    while (!event_steps_.empty() && event_steps_.back() > o.step) event_steps_.pop_back();
    next_ring_time_ = ring_.empty() ? 0 : ring_.back().dynamics_time + kRingInterval;
    if (ui_.follow >= 0) tui::set_follow(ui_, ui_.follow);  // same particle, a fresh track
    ui_.paused = true;
    debt_ = 0;
    note(tui::LogEntry::Kind::kInfo, what + " t = " + tui::format_number(o.rain_time) + " (step " +
                                         std::to_string(o.step) + "), paused; space plays on" +
                                         (runner_->options().out_dir.empty()
                                              ? std::string()
                                              : ", files in " + runner_->options().out_dir.string()));
  }

  // W: the run now as a snapshot file in its folder, to go on with tomorrow.
  void save_snapshot() {
    const auto& dir = runner_->options().out_dir;
    if (dir.empty()) return note(tui::LogEntry::Kind::kWarning, "save: no output folder (start with --out DIR)");
    const auto file = dir / ("step" + std::to_string(current_step()) + ".snapshot");
    try {
      save_snapshot_file(file, *runner_);
      note(tui::LogEntry::Kind::kInfo, "saved " + file.string() + " (rainslide --resume " + file.string() + " goes on from here)");
    } catch (const std::exception& e) {
      note(tui::LogEntry::Kind::kError, std::string("save failed, the run goes on: ") + e.what());
    }
  }

  // G: the map's last seconds as a GIF (app/animate.hpp), in the view's view where a frame
  // carries its data (the state view otherwise).
  void save_clip() {
    const tui::Snapshot& s = snapshot_;
    const auto view = ui_.view == tui::View::kWater          ? AnimationView::kWater
                      : ui_.view == tui::View::kPorePressure ? AnimationView::kPorePressure
                      : ui_.view == tui::View::kSafety       ? AnimationView::kSafety
                                                             : AnimationView::kState;
    note(tui::LogEntry::Kind::kInfo,
         clip_.save(runner_->options().out_dir, "clip_step" + std::to_string(s.observables.step),
                    view, clip_run(s)));
  }

  void export_now() {
    try {
      note(tui::LogEntry::Kind::kInfo,
           options_.export_now ? options_.export_now(*runner_)
                               : runner_->export_now(Runner::ExportMode::kBackground));
      if (!lane_b_) return;
      Runner& b = *lane_b_->runner;
      note_b(tui::LogEntry::Kind::kInfo, options_.export_now ? options_.export_now(b)
                                                             : b.export_now(Runner::ExportMode::kBackground));
      if (!runner_->options().out_dir.empty() && !b.options().out_dir.empty())
        note(tui::LogEntry::Kind::kInfo, "compare the lanes: rainslide plot " +
                                             runner_->options().out_dir.string() + " " +
                                             b.options().out_dir.string());
    } catch (const std::exception& e) {
      note(tui::LogEntry::Kind::kError, std::string("export failed: ") + e.what());
    }
  }

  [[nodiscard]] tui::Layout screen_layout() const {
    const int w = terminal_.width(), h = terminal_.height();
    return lane_b_ ? tui::compute_lane_layout(w, h).base : tui::compute_layout(w, h);
  }

  void reload() {
    if (!options_.make_runner) {
      note(tui::LogEntry::Kind::kInfo, "reload is not available in this session");
      return;
    }
    watched_mtime_ = mtime(options_.scenario_file);  // the next save is tried again
    try {
      // A file that does not load leaves the run on screen exactly as it was.
      Runner::check(runner_->options());
    } catch (const std::exception& e) {
      note(tui::LogEntry::Kind::kError,
           std::string("reload failed, the current run goes on: ") + e.what());
      return;
    }
    if (lane_b_) close_lane_b("ended by the reload");
    finish();  // flush the old run's files before the new run opens the folder
    branch_done_ = false;
    try {
      std::unique_ptr<Runner> fresh = options_.make_runner();
      owned_ = std::move(fresh);  // the previous owned runner (if any) is released here
      runner_ = owned_.get();
      chase_ = Chase::kOff;
      runner_log_seen_ = 0;
      finished_ = false;
      history_.clear();
      clip_.clear();
      tui::set_follow(ui_, -1);
      ring_.clear();
      event_steps_.clear();
      runner_->accept_restore_requests(true);
      remember(runner_->snapshot());
      debt_ = 0;
      note(tui::LogEntry::Kind::kInfo, "reloaded " + runner_->scenario_name() + ", restarted at t = 0");
      take_pause();  // its start may have failed
    } catch (const std::exception& e) {
      ui_.paused = true;
      note(tui::LogEntry::Kind::kError, std::string("reload failed: ") + e.what());
    }
  }

  void draw() {
    runner_->poll();  // a background export may have finished
    if (lane_b_) lane_b_->runner->poll();
    sync_log();
    tui::RunInfo info;
    info.scenario = runner_->scenario_name();
    info.seed = runner_->seed();
    info.until = runner_->until();
    info.paused = ui_.paused;
    info.state = !rewinding_.empty() ? rewinding_
                 : finished_ && runner_->status() == RunStatus::kRunning
                     ? "stopped"
                     : state_text(runner_->status(), ui_.paused);
    info.speed = ui_.speed();
    info.behind = tui::is_max_speed(ui_.speed()) ? 0 : debt_ / ui_.speed();
    info.steps_per_second = steps_per_second_;
    info.frames_per_second = stepping() ? frames_per_second_ : 0;  // paused: redraws on demand
    // A window of the view's log ending log_scroll lines before the newest.
    ui_.log_scroll = std::min(ui_.log_scroll, log_.empty() ? 0 : log_.size() - 1);
    const std::size_t end = log_.end() - ui_.log_scroll;
    const std::size_t begin = std::max(log_.first(), end > kLogWindow ? end - kLogWindow : 0);
    for (std::size_t k = begin; k < end; ++k) info.log.push_back(log_.at(k));
    info.log_older = begin - log_.first();
    info.log_newer = ui_.log_scroll;
    tui::fill_snapshot(snapshot_, runner_->simulation(), std::move(info));
    clip_.offer(snapshot_, Clock::now());
    if (const auto done = clip_.poll())
      note(done->ok ? tui::LogEntry::Kind::kInfo : tui::LogEntry::Kind::kError, done->message);

    const int w = terminal_.width(), h = terminal_.height();
    if (buffer_.width() != w || buffer_.height() != h) buffer_.resize(w, h);
    const tui::Layout layout = screen_layout();
    if (!layout.too_small) follow_in_view(layout);
    const tui::Glyphs& glyphs = tui::glyphs_for(terminal_.unicode());
    if (lane_b_) {
      const Runner& b = *lane_b_->runner;
      tui::RunInfo lane;
      lane.state = lane_b_->finished && b.status() == RunStatus::kRunning ? "stopped"
                                                                          : state_text(b.status(), ui_.paused);
      tui::fill_snapshot(lane_b_->snapshot, b.simulation(), std::move(lane));
      tui::draw_lane_screen(buffer_, {'A', "as it was", &snapshot_, &history_},
                            {'B', lane_b_->label, &lane_b_->snapshot, &lane_b_->history}, ui_, glyphs);
    } else {
      tui::draw_screen(buffer_, snapshot_, ui_, history_, glyphs);
    }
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
  tui::LogBuffer log_{kViewLog};   // the view's log: every run's lines, reloads included
  std::size_t runner_log_seen_ = 0;  // sequence number of the run's next line to copy
  double debt_ = 0;               // [sim time] owed to the requested speed
  bool finished_ = false;         // runner_->finish() was called
  // Running to the next avalanche (N): waiting for it to start, then for it to end.
  enum class Chase { kOff, kToStart, kToEnd } chase_ = Chase::kOff;
  std::size_t chase_event_ = 0;   // index in events() of the avalanche awaited or watched
  int chase_lane_ = 0;            // ... in this lane's (0: A, 1: B)
  std::array<std::size_t, 2> chase_from_{};  // each lane's events when the chase began
  int chase_speed_ = 0;           // the speed index before the chase
  double rain_before_off_ = 0;
  std::deque<RunSnapshot> ring_;       // the automatic snapshots, oldest first
  double next_ring_time_ = 0;          // [time] dynamics clock of the next ring snapshot
  Clock::duration last_ring_copy_{};   // what taking the last ring snapshot took
  Clock::time_point last_ring_copy_end_{};
  std::vector<std::int64_t> event_steps_;  // the step in which each event seen so far started
  std::string rewinding_;              // the header's state while a rewind or a fork replays
  std::optional<LaneB> lane_b_;
  ClipRing clip_;                      // the map's last seconds, for G
  bool branch_done_ = false;           // the --branch-at fork happened (or A ended first)
  std::optional<std::filesystem::file_time_type> watched_mtime_;
  Clock::time_point rate_start_ = Clock::now();
  long steps_in_window_ = 0;
  long frames_in_window_ = 0;
  Clock::time_point last_draw_{}, last_frame_start_{};  // the last frame's end and start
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
