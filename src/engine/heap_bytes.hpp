// Bytes a container holds on the heap: what a copy of it allocates (snapshot cost estimates).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace rainslide::engine {

template <class T>
[[nodiscard]] std::size_t heap_bytes(const std::vector<T>& v) {
  return v.size() * sizeof(T);  // a copy allocates size(), not capacity()
}

template <class T, int Rows, int Cols, int Options, int MaxRows, int MaxCols>
[[nodiscard]] std::size_t heap_bytes(const Eigen::Array<T, Rows, Cols, Options, MaxRows, MaxCols>& a) {
  return static_cast<std::size_t>(a.size()) * sizeof(T);
}

template <class... Ts>
[[nodiscard]] std::size_t heap_bytes_of(const Ts&... containers) {
  return (heap_bytes(containers) + ...);
}

}  // namespace rainslide::engine
