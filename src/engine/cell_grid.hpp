// Linked cells kept up to date particle by particle, for neighbour queries around the few
// particles that move (the full pair loop in cell_list.hpp serves when many move).
#pragma once

#include <vector>

#include "engine/cell_list.hpp"
#include "engine/heap_bytes.hpp"
#include "engine/params.hpp"

namespace rainslide::engine {

class CellGrid {
 public:
  // Cells of side >= cutoff over the domain; n particle slots, all initially absent.
  void reset(const Domain& domain, Real cutoff, int n);
  void insert(int i, Real x, Real y);
  void remove(int i);
  void move(int i, Real x, Real y);  // re-files i if it changed cell

  // Calls fn(j, dx, dy, r2) for every particle j != i within the cutoff of (x, y), with
  // (dx, dy) = r_j - (x, y) under the minimum image.
  template <class Fn>
  void for_each_neighbour(int i, Real x, Real y, const RealArray& px, const RealArray& py,
                          Fn&& fn) const {
    const int cx = cell_index_x(x), cy = cell_index_y(y);
    for (int ox = -1; ox <= 1; ++ox) {
      int nx = cx + ox;
      Real shift_x = 0;
      if (nx < 0 || nx >= ncx_) {
        if (!domain_.periodic_x || ncx_ < 3) continue;
        shift_x = nx < 0 ? -domain_.length : domain_.length;
        nx = nx < 0 ? nx + ncx_ : nx - ncx_;
      }
      for (int oy = -1; oy <= 1; ++oy) {
        int ny = cy + oy;
        Real shift_y = 0;
        if (ny < 0 || ny >= ncy_) {
          if (!domain_.periodic_y || ncy_ < 3) continue;
          shift_y = ny < 0 ? -domain_.width : domain_.width;
          ny = ny < 0 ? ny + ncy_ : ny - ncy_;
        }
        for (int j = head_[nx * ncy_ + ny]; j >= 0; j = next_[j]) {
          if (j == i) continue;
          const Real dx = px[j] + shift_x - x, dy = py[j] + shift_y - y;
          const Real r2 = dx * dx + dy * dy;
          if (r2 < cutoff2_) fn(j, dx, dy, r2);
        }
      }
    }
  }

  // What a copy allocates.
  [[nodiscard]] std::size_t heap_bytes() const { return engine::heap_bytes_of(head_, next_, prev_, cell_); }

 private:
  [[nodiscard]] int cell_index_x(Real x) const;
  [[nodiscard]] int cell_index_y(Real y) const;
  [[nodiscard]] int cell_of_position(Real x, Real y) const;
  Domain domain_;
  Real cutoff2_ = 1, inv_cell_x_ = 1, inv_cell_y_ = 1;
  int ncx_ = 1, ncy_ = 1;
  std::vector<int> head_, next_, prev_, cell_;
};

}  // namespace rainslide::engine
