// The run folder's lock: flock on DIR/.lock, with the holder's pid written in it for messages.
#include "export/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <utility>

#include "export/run_writer.hpp"

namespace rainslide::exporter {

FolderLock::FolderLock(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / ".lock";
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw OutputError("cannot open " + file.string() + ": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    char pid[32] = {};
    const ssize_t got = ::pread(fd_, pid, sizeof pid - 1, 0);
    ::close(fd_);
    fd_ = -1;
    if (error != EWOULDBLOCK)
      throw OutputError("cannot lock " + file.string() + ": " + std::strerror(error));
    std::string holder = got > 0 ? std::string(pid, static_cast<std::size_t>(got)) : "";
    holder = holder.substr(0, holder.find_first_of("\n"));
    throw OutputError("output folder " + dir.string() + " is in use by another run (pid " +
                      (holder.empty() ? "unknown" : holder) +
                      "): wait for it to end or choose another --out");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  // The pid is only for the message of a refused run: a failure here does not stop this one.
  if (::ftruncate(fd_, 0) == 0) {
    [[maybe_unused]] const ssize_t written = ::pwrite(fd_, pid.data(), pid.size(), 0);
  }
}

FolderLock::~FolderLock() { release(); }

FolderLock::FolderLock(FolderLock&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

FolderLock& FolderLock::operator=(FolderLock&& other) noexcept {
  if (this != &other) {
    release();
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

void FolderLock::release() noexcept {
  if (fd_ < 0) return;
  ::close(fd_);  // closing the only descriptor drops the flock
  fd_ = -1;
}

}  // namespace rainslide::exporter
