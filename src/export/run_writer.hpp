// Writes a run folder as the run goes: timeseries, events, triggers, particles, frames, run.json.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/simulation.hpp"
#include "export/folder_lock.hpp"
#include "export/vtk.hpp"

namespace rainslide::exporter {

// A file of the run folder could not be written (a full disk, a removed folder): the message
// names the file and the system's reason. What was flushed before stays valid.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunWriterConfig {
  std::string scenario;            // preset name or scenario file
  std::string version;             // rainslide version
  double until = 0;                // [time] rain-clock horizon
  int quiet_stride = 10;           // a timeseries row every this many quiet steps (>= 1)
  double frame_interval = -1;      // [time] frames.xyz every this (rain clock); < 0: no frames
  std::string reading;             // how the paper's numbers are read ("effective", "paper", ...);
                                   // run.json's "reading", left out when empty
  double event_frame_interval = -1;  // [time] also every this on the dynamics clock while an
                                     // event runs (the rain clock stands still); < 0: none
  bool vtk = false;                  // each frame also as VTK (frames/*.vtp + frames.pvd)
};

// Files (CSV with a header row; columns in docs/plots.md "The run folder"):
//   timeseries.csv  every step with motion or triggers, plus every quiet_stride-th quiet step
//   events.csv      one row per finished event, appended as it ends (ongoing ones at finish())
//   triggers.csv    every static -> dynamic transition, appended as it happens
//   particles.csv   final state with initial positions, saturation and r_u (written by finish())
//   frames.xyz      extended XYZ frames (optional): the first step, then every frame_interval of
//                   rain time, and while an event runs every event_frame_interval of dynamics
//                   time from the event's start
//   frames.pvd      with vtk: each frame also as frames/frame_NNNNNN.vtp (VTK XML PolyData),
//                   frames.pvd lists them with their dynamics time (rewritten at each flush)
//   run.json        every parameter, seed, version, reading, units, status, wall time (at start
//                   and at finish())
// Rows are flushed about once a second of wall time, so an interrupted run keeps what it computed;
// every flush is checked (OutputError naming the file). particles.csv and run.json are written
// whole to FILE.tmp and renamed over FILE, so a reader sees the previous version or the new one,
// never a torn one; run.json's strings are made valid UTF-8 (U+FFFD for a bad byte) first.
class RunWriter {
 public:
  // Creates the folder, locks it (FolderLock: until finish()) and the files (headers flushed);
  // throws OutputError naming the folder or file when it cannot be written, or the pid of the
  // run that holds the folder.
  RunWriter(const std::filesystem::path& dir, RunWriterConfig info, const engine::Simulation& sim);
  void write_step(const engine::Simulation& sim);
  // particles.csv and run.json as of now, everything flushed (an export during a run).
  void snapshot(const engine::Simulation& sim, const std::string& status, const std::string& message,
                double wall_seconds);
  // The end: ongoing events too, then snapshot(). status: "completed", "interrupted",
  // "script_error", "numerical_error"; message may be empty.
  void finish(const engine::Simulation& sim, const std::string& status, const std::string& message,
              double wall_seconds);
  void flush();
  [[nodiscard]] const std::filesystem::path& dir() const { return dir_; }

 private:
  void write_run_json(const engine::Simulation& sim, const std::string& status,
                      const std::string& message, double wall_seconds);
  void write_frame(const engine::Simulation& sim);
  void write_due_frame(const engine::Simulation& sim);  // frames.xyz when a frame falls due
  // Throws OutputError naming `file` when `stream` failed (checked after each flush).
  void check(const std::ofstream& stream, const char* file);

  std::filesystem::path dir_;
  FolderLock lock_;  // before the files: they are opened (truncated) only once it is held
  RunWriterConfig info_;
  std::ofstream timeseries_, events_, triggers_, frames_;
  engine::Params initial_params_;  // run.json records the parameters the run started with
  engine::RealArray x0_, y0_;
  std::size_t events_written_ = 0, triggers_written_ = 0;
  std::int64_t quiet_since_row_ = 0;
  std::int64_t last_triggered_ = 0;
  double next_frame_ = 0;
  double next_event_frame_ = 0;   // [time] dynamics clock
  std::size_t framed_event_ = 0;  // events whose frames have begun (the one running included)
  std::int64_t last_flush_ns_ = 0;
  std::map<std::string, std::string> failures_;  // file -> its first write failure
  std::vector<PvdEntry> vtk_frames_;  // what frames.pvd lists (a short line a frame)
  bool pvd_stale_ = false;
};

}  // namespace rainslide::exporter
