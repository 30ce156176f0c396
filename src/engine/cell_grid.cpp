// Linked cells: O(1) insert, remove and move of one particle.
#include "engine/cell_grid.hpp"

#include <algorithm>
#include <cmath>

namespace rainslide::engine {

void CellGrid::reset(const Domain& domain, Real cutoff, int n) {
  domain_ = domain;
  cutoff2_ = cutoff * cutoff;
  ncx_ = std::max(1, static_cast<int>(std::floor(domain.length / cutoff)));
  ncy_ = std::max(1, static_cast<int>(std::floor(domain.width / cutoff)));
  inv_cell_x_ = ncx_ / domain.length;
  inv_cell_y_ = ncy_ / domain.width;
  head_.assign(static_cast<std::size_t>(ncx_) * ncy_, -1);
  next_.assign(static_cast<std::size_t>(n), -1);
  prev_.assign(static_cast<std::size_t>(n), -1);
  cell_.assign(static_cast<std::size_t>(n), -1);
}

int CellGrid::cell_index_x(Real x) const {
  return std::clamp(static_cast<int>(std::floor(x * inv_cell_x_)), 0, ncx_ - 1);
}
int CellGrid::cell_index_y(Real y) const {
  return std::clamp(static_cast<int>(std::floor(y * inv_cell_y_)), 0, ncy_ - 1);
}
int CellGrid::cell_of_position(Real x, Real y) const {
  return cell_index_x(x) * ncy_ + cell_index_y(y);
}

void CellGrid::insert(int i, Real x, Real y) {
  const int c = cell_of_position(x, y);
  cell_[i] = c;
  prev_[i] = -1;
  next_[i] = head_[c];
  if (head_[c] >= 0) prev_[head_[c]] = i;
  head_[c] = i;
}

void CellGrid::remove(int i) {
  const int c = cell_[i];
  if (c < 0) return;
  if (prev_[i] >= 0) next_[prev_[i]] = next_[i];
  else head_[c] = next_[i];
  if (next_[i] >= 0) prev_[next_[i]] = prev_[i];
  cell_[i] = next_[i] = prev_[i] = -1;
}

void CellGrid::move(int i, Real x, Real y) {
  if (cell_of_position(x, y) == cell_[i]) return;
  remove(i);
  insert(i, x, y);
}

}  // namespace rainslide::engine
