// Writing gnuplot .dat files at full (round-trip) precision.
#include "export/dat_file.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>

namespace rainslide::exporter {

std::string format_number(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "Inf" : "-Inf";
  char buffer[64];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (ec != std::errc()) throw std::logic_error("format_number: to_chars failed");
  return std::string(buffer, ptr);
}

void DatFile::header(std::string_view line) {
  std::size_t start = 0;
  while (true) {
    const std::size_t nl = line.find('\n', start);
    header_.emplace_back(line.substr(start, nl == std::string_view::npos ? nl : nl - start));
    if (nl == std::string_view::npos) break;
    start = nl + 1;
  }
}

int DatFile::add_block(DatBlock block) {
  if (block.columns.empty())
    throw std::invalid_argument("DatFile::add_block: block '" + block.title + "' has no column");
  const std::size_t n = block.rows();
  if (n == 0) throw std::invalid_argument("DatFile::add_block: block '" + block.title + "' is empty");
  for (const auto& c : block.columns)
    if (c.values.size() != n)
      throw std::invalid_argument("DatFile::add_block: block '" + block.title + "': column '" +
                                  c.name + "' has " + std::to_string(c.values.size()) +
                                  " rows, expected " + std::to_string(n));
  blocks_.push_back(std::move(block));
  return static_cast<int>(blocks_.size()) - 1;
}

std::string DatFile::str() const {
  std::string out;
  for (const auto& h : header_) out += "# " + h + "\n";
  for (std::size_t b = 0; b < blocks_.size(); ++b) {
    const auto& block = blocks_[b];
    if (b > 0) out += "\n\n";  // two blank lines: a new gnuplot index
    out += "# index " + std::to_string(b) + ": " + block.title + " (" +
           std::to_string(block.rows()) + " rows)\n#";
    for (std::size_t c = 0; c < block.columns.size(); ++c)
      // Appended piecewise: "lit" + std::string trips GCC 12's false -Wrestrict (PR 105651).
      out.append(" ").append(std::to_string(c + 1)).append(":").append(block.columns[c].name);
    out += "\n";
    for (std::size_t r = 0; r < block.rows(); ++r) {
      for (std::size_t c = 0; c < block.columns.size(); ++c) {
        if (c > 0) out += ' ';
        out += format_number(block.columns[c].values[r]);
      }
      out += '\n';
    }
  }
  return out;
}

void DatFile::write(const std::filesystem::path& file) const {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(file.string() + ": cannot open for writing");
  const std::string text = str();
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw std::runtime_error(file.string() + ": write failed");
}

}  // namespace rainslide::exporter
