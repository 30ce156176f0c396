// Snapshot files (`--save-at T FILE`, `--resume FILE`, W in the live view): a run saved to disk
// so that a lesson resumes tomorrow. The file holds the run's session.lua (recipe and journal),
// the step and a digest of the engine there; resuming replays the session to that step (the
// resumed folder holds the whole run) and checks the digest. Layout: docs/architecture.md.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "app/runner.hpp"

namespace rainslide::app {

inline constexpr int kSnapshotFormat = 1;  // the layout this build writes and reads

// A snapshot file that cannot be resumed: what() names the file and what is wrong with it
// (not a snapshot file, another format version, truncated, changed, or a replay that does
// not reach the saved state). The command line exits 2 with it.
class SnapshotFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SnapshotFile {
  std::string app_version;    // the rainslide that wrote it
  std::int64_t step = 0;      // steps taken when it was saved
  double rain_time = 0;       // [time] then (for messages)
  std::uint64_t digest = 0;   // state_digest() of the engine then
  std::string session;        // session.lua of the run then: recipe and journal up to step
};

// The run now, as a snapshot file holds it.
SnapshotFile snapshot_file(const Runner& runner);
// The bytes of the file (magic, format, checksum, header, session).
std::string encode(const SnapshotFile& file);
// Reads and checks what encode() wrote; `name` (the file's path) goes into every message.
SnapshotFile decode(const std::string& bytes, const std::string& name);

// Writes atomically (FILE.tmp, renamed). Throws std::runtime_error naming the file.
void save_snapshot_file(const std::filesystem::path& path, const Runner& runner);
// Throws SnapshotFileError.
SnapshotFile load_snapshot_file(const std::filesystem::path& path);

// A run resumed from a snapshot file: built from the file's session (on top of `options`: its
// out_dir, version, lua_dir; --until and --frames too; without an out_dir, runs/<scenario>, or
// the next free runs/<scenario>.N when that exists) and stepped to the saved step, each
// journal entry at its step, so its folder holds the whole run; progress(done, total) as it
// goes. Throws SnapshotFileError when the file is unusable or the replay ends early or does
// not reproduce the saved digest; what the Runner constructor throws otherwise.
std::unique_ptr<Runner> resume(const std::filesystem::path& path, RunOptions options,
                               const Runner::Progress& progress = {});

}  // namespace rainslide::app
