// fork/exec of gnuplot with its output captured through a pipe and a timeout enforced by poll.
#include "export/gnuplot_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace rainslide::exporter {

namespace fs = std::filesystem;

namespace {

bool is_executable_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

// RAII for the pipe ends.
struct Fd {
  int fd = -1;
  Fd() = default;
  explicit Fd(int f) : fd(f) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() { reset(); }
  void reset() {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }
};

}  // namespace

std::optional<fs::path> find_program(std::string_view program, std::string_view path_list) {
  if (program.empty()) return std::nullopt;
  if (program.find('/') != std::string_view::npos) {
    const fs::path p(program);
    if (is_executable_file(p)) return p;
    return std::nullopt;
  }
  std::size_t start = 0;
  while (start <= path_list.size()) {
    std::size_t colon = path_list.find(':', start);
    if (colon == std::string_view::npos) colon = path_list.size();
    const std::string_view dir = path_list.substr(start, colon - start);
    const fs::path candidate = (dir.empty() ? fs::path(".") : fs::path(dir)) / fs::path(program);
    if (is_executable_file(candidate)) return candidate;
    start = colon + 1;
  }
  return std::nullopt;
}

std::optional<fs::path> find_gnuplot() {
  const char* path = std::getenv("PATH");
  return find_program("gnuplot", path ? path : "/usr/local/bin:/usr/bin:/bin");
}

namespace {

// `name` is what the messages call the program ("gnuplot" for any gnuplot executable).
GnuplotRun run_named(const fs::path& program, const std::string& name, const fs::path& dir,
                     const std::vector<std::string>& args, std::chrono::milliseconds timeout) {
  GnuplotRun result;
  // The messages name what ran on what: "gnuplot ... on x.gp".
  const std::string script = args.empty() ? std::string() : args.back();
  if (!is_executable_file(program)) {
    result.error = name + " executable '" + program.string() + "' not found or not executable";
    return result;
  }
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    result.error = std::string("cannot create a pipe for " + name + ": ") + std::strerror(errno);
    return result;
  }
  Fd read_end(fds[0]), write_end(fds[1]);
  // Everything the child needs is prepared before fork: after it, only async-signal-safe calls.
  const std::string exe = program.string(), cwd = dir.string();
  std::vector<char*> argv = {const_cast<char*>(name.c_str())};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    result.error = std::string("cannot start " + name + ": fork failed: ") + std::strerror(errno);
    return result;
  }
  if (pid == 0) {
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) ::dup2(devnull, STDIN_FILENO);
    ::dup2(write_end.fd, STDOUT_FILENO);
    ::dup2(write_end.fd, STDERR_FILENO);
    if (::chdir(cwd.c_str()) != 0) ::_exit(126);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  write_end.reset();
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  bool timed_out = false;
  char buffer[4096];
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{read_end.fd, POLLIN, 0};
    const int r = ::poll(&p, 1, static_cast<int>(left.count()));
    if (r < 0 && errno == EINTR) continue;
    if (r == 0) {
      timed_out = true;
      break;
    }
    const ssize_t n = ::read(read_end.fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // EOF: gnuplot closed its output, i.e. it is exiting
    if (result.output.size() < 65536) result.output.append(buffer, static_cast<std::size_t>(n));
  }
  if (timed_out) ::kill(pid, SIGKILL);  // our own child, by its pid
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (timed_out) {
    result.error = name + " did not finish " + script + " within " +
                   std::to_string(timeout.count()) + " ms and was stopped";
  } else if (WIFEXITED(status)) {
    result.exit_status = WEXITSTATUS(status);
    if (result.exit_status == 0) {
      result.ok = true;
    } else if (result.exit_status == 127) {
      result.error = "could not execute '" + exe + "'";
    } else if (result.exit_status == 126) {
      result.error = "could not enter folder '" + cwd + "'";
    } else {
      result.error = name + " failed on " + script + " (exit status " +
                     std::to_string(result.exit_status) + ")";
    }
  } else if (WIFSIGNALED(status)) {
    result.error = name + " was killed by signal " + std::to_string(WTERMSIG(status)) + " on " +
                   script;
  }
  return result;
}

}  // namespace

GnuplotRun run_program(const fs::path& program, const fs::path& dir,
                       const std::vector<std::string>& args, std::chrono::milliseconds timeout) {
  return run_named(program, program.filename().string(), dir, args, timeout);
}

GnuplotRun run_gnuplot(const fs::path& gnuplot, const fs::path& dir, const std::string& script,
                       std::chrono::milliseconds timeout) {
  return run_named(gnuplot, "gnuplot", dir, {script}, timeout);
}

}  // namespace rainslide::exporter
