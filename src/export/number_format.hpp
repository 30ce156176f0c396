// Shortest round-trip text for numbers, so CSV files are compact and exact.
#pragma once

#include <charconv>
#include <ostream>

namespace rainslide::exporter {

inline void put_number(std::ostream& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.write(buffer, result.ptr - buffer);
}

}  // namespace rainslide::exporter
