// A CSV file with a header row, read into named columns, with typed access that names file:line.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace rainslide::exporter {

// Plain comma-separated values as the run writer produces them: a header row, then one record per
// line, no quoting, no comment lines; a trailing '\r' (CRLF files) and blank lines are ignored.
// A last record without its final '\n' (torn by a crash mid-write) is dropped with a warning.
// Every error is a std::runtime_error whose message starts "FILE:LINE: ".
class CsvTable {
 public:
  // Throws when the file cannot be opened, is empty, has an empty or duplicated column name, or a
  // record with a field count different from the header's.
  static CsvTable read(const std::filesystem::path& file);
  // Same, from text (tests, in-memory data); `name` stands for the file in messages.
  static CsvTable parse(std::string_view text, std::string name);

  [[nodiscard]] std::size_t rows() const { return records_.size(); }
  [[nodiscard]] const std::vector<std::string>& header() const { return header_; }
  [[nodiscard]] const std::string& name() const { return name_; }
  // "FILE:LINE: ..." for what was read around (a torn last line).
  [[nodiscard]] const std::vector<std::string>& warnings() const { return warnings_; }

  // Index of a column; throws "FILE:1: missing column 'NAME'" when absent.
  [[nodiscard]] std::size_t column(std::string_view name) const;
  [[nodiscard]] bool has_column(std::string_view name) const;

  // Field of record `row` (0-based) in column `col`, parsed. Numbers are read locale-independently
  // (nan and inf accepted for reals); a malformed field throws "FILE:LINE: column 'C': 'TEXT' is
  // not a number" (or "not an integer"), LINE being the 1-based line in the file.
  [[nodiscard]] double real(std::size_t row, std::size_t col) const;
  [[nodiscard]] std::int64_t integer(std::size_t row, std::size_t col) const;
  [[nodiscard]] const std::string& text(std::size_t row, std::size_t col) const;
  // 1-based file line of a record, for callers' own messages.
  [[nodiscard]] std::size_t line_of(std::size_t row) const { return records_[row].line; }
  // "FILE:LINE: " prefix for record `row`.
  [[nodiscard]] std::string where(std::size_t row) const;

 private:
  struct Record {
    std::size_t line = 0;
    std::vector<std::string> fields;
  };
  std::string name_;
  std::vector<std::string> header_;
  std::vector<Record> records_;
  std::vector<std::string> warnings_;
};

}  // namespace rainslide::exporter
