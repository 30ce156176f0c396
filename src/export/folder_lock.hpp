// An exclusive lock on a run folder, so two runs never write into the same one at once.
#pragma once

#include <filesystem>

namespace rainslide::exporter {

// flock(2) on DIR/.lock, which holds the holder's pid. The kernel drops the lock when the
// process ends, however it ends (SIGKILL included), so a stale .lock file never blocks a run.
class FolderLock {
 public:
  FolderLock() = default;
  // Takes the lock or throws OutputError naming the folder and the pid that holds it.
  explicit FolderLock(const std::filesystem::path& dir);
  ~FolderLock();
  FolderLock(FolderLock&& other) noexcept;
  FolderLock& operator=(FolderLock&& other) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  // Lets the folder go (a finished run: another may start in it).
  void release() noexcept;
  [[nodiscard]] bool held() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

}  // namespace rainslide::exporter
