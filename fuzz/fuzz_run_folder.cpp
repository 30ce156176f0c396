// Fuzz target: the run-folder reader (rainslide plot). An input is several files: a line
// "=== NAME" starts the file NAME (one of the run folder's), what follows up to the next such
// line is its text.
#include <unistd.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "export/run_folder.hpp"

using namespace rainslide;
namespace fs = std::filesystem;

namespace {

constexpr std::array<std::string_view, 6> kFiles = {"run.json",      "timeseries.csv",
                                                    "events.csv",    "triggers.csv",
                                                    "particles.csv", "trigger_vs_slope.csv"};

// One folder per process, emptied of the known files before each input, removed at exit.
struct ScratchFolder {
  fs::path path =
      fs::temp_directory_path() / ("rainslide-fuzz-run-folder." + std::to_string(getpid()));
  ScratchFolder() { fs::create_directories(path); }
  ~ScratchFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
};

const fs::path& folder() {
  static const ScratchFolder scratch;
  return scratch.path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const fs::path& dir = folder();
  for (const auto name : kFiles) fs::remove(dir / name);
  std::ofstream out;
  std::size_t at = 0;
  while (at < input.size()) {
    std::size_t end = input.find('\n', at);
    const bool last = end == std::string_view::npos;
    if (last) end = input.size();
    const std::string_view line = input.substr(at, end - at);
    if (line.substr(0, 4) == "=== ") {
      out.close();
      const std::string_view name = line.substr(4);
      for (const auto known : kFiles)
        if (name == known) out.open(dir / known, std::ios::binary | std::ios::trunc);
    } else if (out.is_open()) {
      out << line;
      if (!last) out << '\n';  // a last line without its '\n' stays torn
    }
    at = end + 1;
  }
  out.close();
  // What rainslide plot may answer: std::runtime_error naming the file and line. Anything else
  // escaping (a JSON library exception, bad_alloc, a crash) is a finding.
  try {
    const exporter::RunData run = exporter::read_run_folder(dir);
    (void)run.scenario();
  } catch (const std::runtime_error&) {
  }
  return 0;
}
