// CSV reading for run folders: split, count, parse numbers with std::from_chars.
#include "export/csv_table.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace rainslide::exporter {

namespace {

std::vector<std::string> split_fields(std::string_view line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      fields.emplace_back(line.substr(start));
      break;
    }
    fields.emplace_back(line.substr(start, comma - start));
    start = comma + 1;
  }
  // Surrounding blanks are not data ("1, 2" is fine).
  for (auto& f : fields) {
    const auto first = f.find_first_not_of(" \t");
    const auto last = f.find_last_not_of(" \t");
    f = first == std::string::npos ? std::string() : f.substr(first, last - first + 1);
  }
  return fields;
}

}  // namespace

CsvTable CsvTable::read(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot open for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw std::runtime_error(file.string() + ": read error");
  return parse(buffer.str(), file.string());
}

CsvTable CsvTable::parse(std::string_view text, std::string name) {
  CsvTable table;
  table.name_ = std::move(name);
  std::size_t line_number = 0;
  std::size_t pos = 0;
  bool have_header = false;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.find_first_not_of(" \t") == std::string_view::npos) {
      if (end == text.size()) break;
      continue;
    }
    // The writer ends every line: one without its '\n' at the end of the file was cut by a
    // crash or a kill mid-write, and even a well-formed prefix may hold a truncated number.
    if (have_header && end == text.size()) {
      table.warnings_.push_back(table.name_ + ":" + std::to_string(line_number) +
                                ": the last line is incomplete (the writer stopped mid-line): "
                                "dropped, the rows before it are read");
      break;
    }
    auto fields = split_fields(line);
    if (!have_header) {
      for (std::size_t i = 0; i < fields.size(); ++i) {
        if (fields[i].empty())
          throw std::runtime_error(table.name_ + ":" + std::to_string(line_number) +
                                   ": empty column name in the header (column " +
                                   std::to_string(i + 1) + ")");
        if (std::find(fields.begin(), fields.begin() + static_cast<std::ptrdiff_t>(i),
                      fields[i]) != fields.begin() + static_cast<std::ptrdiff_t>(i))
          throw std::runtime_error(table.name_ + ":" + std::to_string(line_number) +
                                   ": duplicated column '" + fields[i] + "'");
      }
      table.header_ = std::move(fields);
      have_header = true;
    } else {
      if (fields.size() != table.header_.size())
        throw std::runtime_error(table.name_ + ":" + std::to_string(line_number) + ": " +
                                 std::to_string(fields.size()) + " fields, the header has " +
                                 std::to_string(table.header_.size()));
      table.records_.push_back(Record{line_number, std::move(fields)});
    }
    if (end == text.size()) break;
  }
  if (!have_header) throw std::runtime_error(table.name_ + ":1: empty file, expected a header row");
  return table;
}

bool CsvTable::has_column(std::string_view name) const {
  return std::find(header_.begin(), header_.end(), name) != header_.end();
}

std::size_t CsvTable::column(std::string_view name) const {
  const auto it = std::find(header_.begin(), header_.end(), name);
  if (it == header_.end())
    throw std::runtime_error(name_ + ":1: missing column '" + std::string(name) + "'");
  return static_cast<std::size_t>(it - header_.begin());
}

std::string CsvTable::where(std::size_t row) const {
  return name_ + ":" + std::to_string(records_.at(row).line) + ": ";
}

const std::string& CsvTable::text(std::size_t row, std::size_t col) const {
  return records_.at(row).fields.at(col);
}

double CsvTable::real(std::size_t row, std::size_t col) const {
  const std::string& f = text(row, col);
  double value = 0;
  const char* first = f.data();
  const char* last = f.data() + f.size();
  if (!f.empty() && *first == '+') ++first;  // from_chars rejects a leading '+'
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (f.empty() || ec != std::errc() || ptr != last)
    throw std::runtime_error(where(row) + "column '" + header_[col] + "': '" + f +
                             "' is not a number");
  return value;
}

std::int64_t CsvTable::integer(std::size_t row, std::size_t col) const {
  const std::string& f = text(row, col);
  std::int64_t value = 0;
  const char* first = f.data();
  const char* last = f.data() + f.size();
  if (!f.empty() && *first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (f.empty() || ec != std::errc() || ptr != last)
    throw std::runtime_error(where(row) + "column '" + header_[col] + "': '" + f +
                             "' is not an integer");
  return value;
}

}  // namespace rainslide::exporter
