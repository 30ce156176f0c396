// Snapshot files: a checked text layout around a run's session.lua, and resuming from one.
#include "app/snapshot_file.hpp"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <string_view>

#include "app/cli.hpp"
#include "app/session.hpp"
#include "app/snapshot.hpp"
#include "script/script_error.hpp"

namespace rainslide::app {
namespace {

constexpr std::string_view kMagic = "rainslide snapshot\n";

std::uint64_t fnv1a(std::string_view bytes) {
  std::uint64_t hash = 14695981039346656037ull;
  for (const char ch : bytes) hash = (hash ^ static_cast<unsigned char>(ch)) * 1099511628211ull;
  return hash;
}

std::string hex(std::uint64_t v) {
  char text[24];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
  return text;
}

// Reads "key value\n" lines from a position; nullopt when the bytes end first.
class Lines {
 public:
  explicit Lines(std::string_view bytes, std::size_t pos = 0) : bytes_(bytes), pos_(pos) {}
  std::optional<std::string_view> next() {
    const std::size_t end = bytes_.find('\n', pos_);
    if (end == std::string_view::npos) return std::nullopt;
    const std::string_view line = bytes_.substr(pos_, end - pos_);
    pos_ = end + 1;
    return line;
  }
  // The value of a "key value" line, or nullopt when the line is another.
  std::optional<std::string_view> value(std::string_view key, bool& ended) {
    const auto line = next();
    if (!line) {
      ended = true;
      return std::nullopt;
    }
    if (line->size() <= key.size() || line->substr(0, key.size()) != key || (*line)[key.size()] != ' ')
      return std::nullopt;
    return line->substr(key.size() + 1);
  }
  [[nodiscard]] std::size_t pos() const { return pos_; }

 private:
  std::string_view bytes_;
  std::size_t pos_;
};

template <class T>
std::optional<T> parse(std::optional<std::string_view> text, int base = 10) {
  if (!text) return std::nullopt;
  T v{};
  const auto r = std::from_chars(text->data(), text->data() + text->size(), v, base);
  if (r.ec != std::errc() || r.ptr != text->data() + text->size()) return std::nullopt;
  return v;
}

std::optional<double> parse_real(std::optional<std::string_view> text) {
  if (!text) return std::nullopt;
  double v = 0;
  const auto r = std::from_chars(text->data(), text->data() + text->size(), v);
  if (r.ec != std::errc() || r.ptr != text->data() + text->size()) return std::nullopt;
  return v;
}

std::string real(double v) {
  char text[64];
  const auto r = std::to_chars(text, text + sizeof text, v);
  return std::string(text, r.ptr);
}

}  // namespace

SnapshotFile snapshot_file(const Runner& runner) {
  const auto& o = runner.simulation().observables();
  return {runner.options().version, o.step, o.rain_time, state_digest(runner.simulation()),
          session_lua(runner)};
}

std::string encode(const SnapshotFile& file) {
  std::string body = "app " + file.app_version + "\nstep " + std::to_string(file.step) +
                     "\nrain_time " + real(file.rain_time) + "\ndigest " + hex(file.digest) +
                     "\nsession_bytes " + std::to_string(file.session.size()) + "\n\n" + file.session;
  return std::string(kMagic) + "format " + std::to_string(kSnapshotFormat) + "\nchecksum " +
         hex(fnv1a(body)) + "\n" + body;
}

SnapshotFile decode(const std::string& bytes, const std::string& name) {
  const auto fail = [&](const std::string& what) { return SnapshotFileError(name + ": " + what); };
  const auto truncated = [&] {
    return fail("truncated (" + std::to_string(bytes.size()) +
                " bytes): the file ends before its end; save it again");
  };
  if (bytes.compare(0, kMagic.size(), kMagic) != 0) {
    if (bytes.size() < kMagic.size() && kMagic.substr(0, bytes.size()) == bytes) throw truncated();
    throw fail("not a rainslide snapshot file (it does not start with \"rainslide snapshot\")");
  }
  Lines lines(bytes, kMagic.size());
  bool ended = false;
  const auto format_text = lines.value("format", ended);
  if (ended) throw truncated();
  const auto format = parse<int>(format_text);
  if (!format) throw fail("no format line after the first (the file was changed or damaged)");
  if (*format != kSnapshotFormat)
    throw fail("snapshot format " + std::to_string(*format) + ": this rainslide reads format " +
               std::to_string(kSnapshotFormat) + " (written by another version; resume it with that one)");
  const auto checksum = parse<std::uint64_t>(lines.value("checksum", ended), 16);
  if (ended) throw truncated();
  if (!checksum) throw fail("no checksum line (the file was changed or damaged)");
  const std::size_t body_start = lines.pos();
  SnapshotFile file;
  const auto app = lines.value("app", ended);
  const auto step = parse<std::int64_t>(lines.value("step", ended));
  const auto rain_time = parse_real(lines.value("rain_time", ended));
  const auto digest = parse<std::uint64_t>(lines.value("digest", ended), 16);
  const auto size = parse<std::size_t>(lines.value("session_bytes", ended));
  const auto blank = lines.next();
  if (ended || !blank) throw truncated();
  const std::size_t session_start = lines.pos();
  if (size && bytes.size() - session_start < *size)
    throw fail("truncated: the session holds " + std::to_string(bytes.size() - session_start) +
               " of its " + std::to_string(*size) + " bytes; save it again");
  if (fnv1a(std::string_view(bytes).substr(body_start)) != *checksum)
    throw fail("the checksum does not match its contents: the file was changed or damaged "
               "after it was written");
  if (!app || !step || *step < 0 || !rain_time || !digest || !size || !blank->empty() ||
      bytes.size() - session_start != *size)
    throw fail("a malformed header (app, step, rain_time, digest, session_bytes)");
  file.app_version = std::string(*app);
  file.step = *step;
  file.rain_time = *rain_time;
  file.digest = *digest;
  file.session = bytes.substr(session_start);
  return file;
}

void save_snapshot_file(const std::filesystem::path& path, const Runner& runner) {
  write_file_atomically(path, encode(snapshot_file(runner)));
}

SnapshotFile load_snapshot_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SnapshotFileError(path.string() + ": cannot open the snapshot file");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) throw SnapshotFileError(path.string() + ": cannot read the snapshot file");
  return decode(bytes.str(), path.string());
}

std::unique_ptr<Runner> resume(const std::filesystem::path& path, RunOptions options,
                               const Runner::Progress& progress) {
  const SnapshotFile file = load_snapshot_file(path);
  const std::string name = path.string();
  RunOptions resumed;
  try {
    resumed = open_session_text(std::move(options), file.session, name + " (session)");
  } catch (const std::invalid_argument& error) {
    throw SnapshotFileError(name + ": its session does not load: " + error.what());
  } catch (const script::ScriptError& error) {
    throw SnapshotFileError(name + ": its session does not load: " + error.what());
  }
  if (resumed.out_dir.empty()) {  // never over the folder of the run that was saved
    resumed.out_dir = default_out_dir(resumed.scenario);
    if (std::filesystem::exists(resumed.out_dir)) resumed.out_dir = next_free_folder(resumed.out_dir);
  }
  auto runner = std::make_unique<Runner>(std::move(resumed));
  constexpr std::int64_t kChunk = 200;  // steps between progress calls
  for (;;) {
    const std::int64_t done = runner->simulation().observables().step;
    if (done >= file.step) break;
    if (progress && done % kChunk == 0) progress(done, file.step);
    if (!runner->step())
      throw SnapshotFileError(name + ": the replay ended (" + status_name(runner->status()) +
                              ") at step " + std::to_string(runner->simulation().observables().step) +
                              ", before the saved step " + std::to_string(file.step));
  }
  runner->replay_due();
  if (progress) progress(file.step, file.step);
  const std::uint64_t digest = state_digest(runner->simulation());
  if (digest != file.digest)
    throw SnapshotFileError(
        name + ": the replay to step " + std::to_string(file.step) +
        " does not reproduce the saved state (digest " + hex(digest) + ", saved " + hex(file.digest) +
        "; written by rainslide " + file.app_version + ", this is " + runner->options().version +
        ": another version or machine may compute other bits)");
  (void)runner->take_pause_request();  // pauses of the replayed part are history
  return runner;
}

}  // namespace rainslide::app
