// Reading an integer out of JSON that may come from anywhere (a hand-edited or damaged
// run.json or sweep.json). nlohmann's get<unsigned>() of 7.8e117 or of -1 is undefined
// behaviour or a silent wrap; this refuses anything that is not an integer in T's range.
#pragma once

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace rainslide::exporter {

// The integer in v as a T. Throws std::runtime_error "expected an integer in [lo, hi], not V"
// when v is a float, a string, or an integer outside T (the caller adds the file and field).
template <class T>
T json_integer(const nlohmann::json& v) {
  static_assert(std::is_integral_v<T> && !std::is_same_v<T, bool>);
  const auto refuse = [&v]() -> T {
    throw std::runtime_error(
        "expected an integer in [" + std::to_string(std::numeric_limits<T>::min()) + ", " +
        std::to_string(std::numeric_limits<T>::max()) + "], not " +
        v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  };
  if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(std::numeric_limits<T>::max())) return refuse();
    return static_cast<T>(u);
  }
  if (v.is_number_integer()) {  // signed and negative here: unsigned ones were taken above
    const auto s = v.get<std::int64_t>();
    if constexpr (std::is_unsigned_v<T>) {
      if (s < 0) return refuse();
    } else {
      if (s < static_cast<std::int64_t>(std::numeric_limits<T>::min()) ||
          s > static_cast<std::int64_t>(std::numeric_limits<T>::max()))
        return refuse();
    }
    return static_cast<T>(s);
  }
  return refuse();
}

}  // namespace rainslide::exporter
