// Interaction forces (Eqs. 6-7) on a cell list with the half-shell of Fig. 2b.
#include "engine/cell_list.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "engine/cell_grid.hpp"
#include "engine/pair_kernels.hpp"
#include "engine/pair_loop.hpp"

namespace rainslide::engine {
namespace {
// [length] Far enough that a padding pair is never within the cutoff, near enough that its
// kernel stays clear of subnormal numbers.
constexpr Real kSentinelDistance = 1e6;
// Pair slots the list builder fills with a particle's index at once (see make_pairs).
constexpr std::size_t kFillWidth = 8;
}  // namespace

Real PairPotential::energy(Real r2) const {
  return detail::with_kernel(*this, [r2](const auto& k) { return k.energy(r2); });
}

Real PairPotential::force_over_r(Real r2) const {
  // The Verlet path's kernels with only the constants a force needs (the energy shift is not
  // among them), so both force paths compute Eq. 7 with the same operations and bits.
  if (kind == Potential::kLennardJones12_6)
    return detail::Kernel12_6{sigma * sigma, 0, 24 * epsilon, 0, 0}.force_over_r(r2);
  return detail::Kernel2_1{sigma, 4 * epsilon, 0, 0}.force_over_r(r2);
}

Real PairPotential::stiffness(Real r) const {
  const Real s = sigma / r;
  if (kind == Potential::kLennardJones12_6) {  // f = 24 eps (2 s^12 - s^6) / R
    const Real s6 = s * s * s * s * s * s;
    return 24 * epsilon * (26 * s6 * s6 - 7 * s6) / (r * r);
  }
  return 4 * epsilon * (6 * s * s - 2 * s) / (r * r);  // f = 4 eps (2 s^2 - s) / R
}

std::size_t CellList::heap_bytes() const {
  std::size_t bytes = engine::heap_bytes_of(cell_start_, order_, position_, force_, slot_of_, fill_,
                                            position_built_) +
                      strips_.size() * sizeof(Strip);
  for (const Strip& s : strips_)
    bytes += engine::heap_bytes_of(s.inner.a, s.inner.b, s.outgoing.a, s.outgoing.b, s.wrapped.a,
                                   s.wrapped.b);
  return bytes;
}

// A counting sort into cells, stable in id: the ids are cut into `chunks` ranges (one task each
// on the workers) that count their cells and then place their particles after the counts of the
// cells before and of the lower ranges in the same cell, so the order is the same for any count.
void CellList::build(const Particles& particles, const Domain& domain, Real cutoff, int strips,
                     Workers* workers) {
  ncx_ = std::max(1, static_cast<int>(std::floor(domain.length / cutoff)));
  ncy_ = std::max(1, static_cast<int>(std::floor(domain.width / cutoff)));
  cell_x_ = domain.length / ncx_;
  cell_y_ = domain.width / ncy_;
  const int n = particles.size();
  // 64-bit: validate() bounds the count (kSizeLimits.cells), this keeps the product exact.
  const std::size_t ncell = static_cast<std::size_t>(ncx_) * static_cast<std::size_t>(ncy_);
  const int chunks = workers == nullptr ? 1 : std::clamp(workers->threads(), 1, std::max(1, n));
  const auto chunk_begin = [&](int k) { return run_begin(n, k, chunks); };
  // fill_[k * ncell + c]: range k's particles in cell c, then where the next of them goes (a
  // row per range, so the ranges' tasks never write the same cache line).
  fill_.assign(ncell * static_cast<std::size_t>(chunks), 0);
  slot_of_.resize(static_cast<std::size_t>(n));
  const Real inv_x = 1 / cell_x_, inv_y = 1 / cell_y_;
  // Locals: the int stores below could otherwise alias ncx_ and ncy_.
  const int ncx = ncx_, ncy = ncy_;
  const ParticleStatus* status = particles.status.data();
  const Real* px = particles.x.data();
  const Real* py = particles.y.data();
  int* slot_of = slot_of_.data();  // the particle's cell until it is placed
  int* fill = fill_.data();
  const auto count_cells = [&](int k) {
    int* its_fill = fill + static_cast<std::size_t>(k) * ncell;
    for (int i = chunk_begin(k), end = chunk_begin(k + 1); i < end; ++i) {
      if (status[i] == ParticleStatus::kLeft) {
        slot_of[i] = -1;
        continue;
      }
      // Truncation, not floor: they differ only below 0, where the clamp gives 0 either way.
      const int cx = std::clamp(static_cast<int>(px[i] * inv_x), 0, ncx - 1);
      const int cy = std::clamp(static_cast<int>(py[i] * inv_y), 0, ncy - 1);
      const int c = cx * ncy + cy;
      slot_of[i] = c;
      ++its_fill[c];
    }
  };
  if (chunks > 1) workers->run(chunks, count_cells);
  else count_cells(0);
  cell_start_.resize(ncell + 1);
  int active = 0;
  for (std::size_t c = 0; c < ncell; ++c) {
    cell_start_[c] = active;
    for (int k = 0; k < chunks; ++k) {
      int& slot = fill[static_cast<std::size_t>(k) * ncell + c];
      const int here = slot;
      slot = active;
      active += here;
    }
  }
  cell_start_[ncell] = active;
  order_.resize(static_cast<std::size_t>(active));
  cut_strips(strips);
  // Four sentinels per strip after the particles, far apart and far away: the ends of the
  // padding pairs of its inner and outgoing lists. The particles' force rows are zeroed with
  // their strip's pairs (compute_forces).
  const std::size_t sentinels = 4 * strips_.size();
  position_.resize(2 * (order_.size() + sentinels));
  force_.resize(position_.size());
  for (std::size_t k = 0; k < sentinels; ++k) {
    const std::size_t at = 2 * (order_.size() + k);
    position_[at] = k % 2 == 0 ? -kSentinelDistance : kSentinelDistance;
    position_[at + 1] = 0;
    force_[at] = force_[at + 1] = 0;
  }
  int* order = order_.data();
  Real* position = position_.data();
  const auto place = [&](int k) {
    int* its_fill = fill + static_cast<std::size_t>(k) * ncell;
    for (int i = chunk_begin(k), end = chunk_begin(k + 1); i < end; ++i) {
      const int c = slot_of[i];
      if (c < 0) continue;
      const int at = its_fill[c]++;
      order[at] = i;
      slot_of[i] = at;
      position[2 * at] = px[i];
      position[2 * at + 1] = py[i];
    }
  };
  if (chunks > 1) workers->run(chunks, place);
  else place(0);
}

// Columns into about `strips` strips of equal particle counts (fewer when columns are few or
// empty); the bits do not depend on where the cuts fall.
void CellList::cut_strips(int strips) {
  strips = std::clamp(strips, 1, ncx_);
  const auto column_start = [&](int cx) {
    return cell_start_[static_cast<std::size_t>(cx) * static_cast<std::size_t>(ncy_)];
  };
  const auto active = static_cast<std::int64_t>(order_.size());
  std::vector<int> firsts{0};
  for (int s = 1, cx = 0; s < strips; ++s) {
    const std::int64_t target = active * s / strips;
    while (cx < ncx_ && column_start(cx) < target) ++cx;
    if (cx > firsts.back() && cx < ncx_) firsts.push_back(cx);
  }
  strips_.resize(firsts.size());
  for (std::size_t s = 0; s < firsts.size(); ++s) {
    Strip& strip = strips_[s];
    strip.first_column = firsts[s];
    strip.end_column = s + 1 < firsts.size() ? firsts[s + 1] : ncx_;
    strip.begin = column_start(strip.first_column);
    strip.end = column_start(strip.end_column);
  }
}

// Verlet list (Verlet 1967) over the cell list: every pair closer than cutoff + skin, found
// with the half shell of Fig. 2b, kept until some particle has moved half a skin. Pairs seen
// across a periodic edge go to a list of their own, so the loop over all the others needs no
// minimum image (see gather_if_valid for why that stays true while the list is kept). One
// strip's pairs; strips are independent of each other.
void CellList::make_pairs(Strip& strip, int index, const Domain& domain, Real reach) {
  // (0, 1) first: away from the edges it follows the cell itself in memory, and (1, -1),
  // (1, 0), (1, 1) follow each other, so most cells scan two contiguous runs, not five.
  constexpr int kShell[4][2] = {{0, 1}, {1, -1}, {1, 0}, {1, 1}};
  const Real reach2 = reach * reach;
  const int ncx = ncx_, ncy = ncy_;  // locals: the int stores below could alias the members
  const int n = static_cast<int>(order_.size());
  const int last_column = strip.end_column - 1;
  // The next column belongs to the next strip (not for the last strip: beyond it there is
  // only the periodic edge, whose pairs are wrapped).
  const bool has_next_strip = strip.end_column < ncx;
  PairBuffer& inner = strip.inner;
  PairBuffer& outgoing = strip.outgoing;
  PairBuffer& wrapped = strip.wrapped;
  inner.make_room(static_cast<std::size_t>(4 * (strip.end - strip.begin)));
  const Real* position = position_.data();
  const int* cell_start = cell_start_.data();
  std::size_t count = 0, out_count = 0, wrapped_count = 0;
  // Flat pairs (a, b) in gathered indices (stored doubled, see PairList), grouped by a.
  enum Target { kInner, kOutgoing, kWrapped };
  struct Run {  // candidates b in [begin, end), seen across the edges shifted by (x, y)
    int begin, end;
    Real shift_x, shift_y;
    Target target;
  };
  for (int cx = strip.first_column; cx < strip.end_column; ++cx) {
    const Target next_column = cx == last_column && has_next_strip ? kOutgoing : kInner;
    for (int cy = 0; cy < ncy; ++cy) {
      const int c = cx * ncy + cy;
      const int begin = cell_start[c], end = cell_start[c + 1];
      if (begin == end) continue;
      Run runs[5];  // not value-initialised: this runs once per cell
      runs[0] = {begin, end, 0, 0, kInner};  // the cell itself: b > a there
      int run_count = 1;
      const bool interior = cy > 0 && cy + 1 < ncy && cx + 1 < ncx;
      if (interior) {  // the common case: the two contiguous runs, directly
        runs[0].end = cell_start[c + 2];
        runs[1] = {cell_start[c + ncy - 1], cell_start[c + ncy + 2], 0, 0, next_column};
        run_count = 2;
      }
      for (const auto& offset : kShell) {
        if (interior) break;
        int nx = cx + offset[0], ny = cy + offset[1];
        Real shift_x = 0, shift_y = 0;
        if (nx >= ncx) {
          if (!domain.periodic_x) continue;
          nx -= ncx;
          shift_x = domain.length;
        }
        if (ny < 0 || ny >= ncy) {
          if (!domain.periodic_y) continue;
          shift_y = ny < 0 ? -domain.width : domain.width;
          ny = ny < 0 ? ny + ncy : ny - ncy;
        }
        const Target target = shift_x != 0 || shift_y != 0 ? kWrapped
                              : offset[0] == 1            ? next_column
                                                          : kInner;
        const int d = nx * ncy + ny;
        Run& last = runs[run_count - 1];
        if (cell_start[d] == last.end && shift_x == last.shift_x && shift_y == last.shift_y &&
            target == last.target)
          last.end = cell_start[d + 1];
        else
          runs[run_count++] = {cell_start[d], cell_start[d + 1], shift_x, shift_y, target};
      }
      std::size_t candidates[3] = {0, 0, 0};
      for (int k = 0; k < run_count; ++k)
        candidates[runs[k].target] += static_cast<std::size_t>(runs[k].end - runs[k].begin);
      // Room for every candidate of this cell (and the a-fill's overhang), so the loops below
      // write without checks.
      const auto particles = static_cast<std::size_t>(end - begin);
      inner.make_room(count + particles * candidates[kInner] + kFillWidth + kPairBlock);
      outgoing.make_room(out_count + particles * candidates[kOutgoing] + kFillWidth + kPairBlock);
      wrapped.make_room(wrapped_count + particles * candidates[kWrapped] + kPairBlock);
      int* out_a[3] = {inner.a.data(), outgoing.a.data(), wrapped.a.data()};
      int* out_b[3] = {inner.b.data(), outgoing.b.data(), wrapped.b.data()};
      std::size_t* counts[3] = {&count, &out_count, &wrapped_count};
      // Branch-free compaction: write every candidate b of [from, to), keep those within
      // reach; returns the new count of out.
      const auto scan = [&](int* out, std::size_t at, int from, int to, Real sx, Real sy)
                            __attribute__((always_inline)) {
        for (int b = from; b < to; ++b) {
          const Real dx = position[2 * b] + sx, dy = position[2 * b + 1] + sy;
          out[at] = 2 * b;
          at += dx * dx + dy * dy < reach2;
        }
        return at;
      };
      for (int a = begin; a < end; ++a) {
        const Real xa = position[2 * a], ya = position[2 * a + 1];
        const std::size_t first = count, out_first = out_count, wrapped_first = wrapped_count;
        if (interior) {  // two direct runs
          count = scan(out_b[kInner], count, a + 1, runs[0].end, -xa, -ya);
          std::size_t& next = *counts[next_column];
          next = scan(out_b[next_column], next, runs[1].begin, runs[1].end, -xa, -ya);
        } else {
          for (int k = 0; k < run_count; ++k) {
            const Run& run = runs[k];
            const int from = k == 0 ? a + 1 : run.begin;
            std::size_t& at = *counts[run.target];
            at = scan(out_b[run.target], at, from, run.end, run.shift_x - xa, run.shift_y - ya);
          }
          for (std::size_t q = wrapped_first; q < wrapped_count; ++q) out_a[kWrapped][q] = 2 * a;
        }
        // The a of those pairs: a fixed-width fill (one store per candidate less, and no loop
        // exit to mispredict), the rare longer run finished one by one.
        std::fill_n(out_a[kInner] + first, kFillWidth, 2 * a);
        for (std::size_t q = first + kFillWidth; q < count; ++q) out_a[kInner][q] = 2 * a;
        if (next_column == kOutgoing)
          for (std::size_t q = out_first; q < out_count; ++q) out_a[kOutgoing][q] = 2 * a;
      }
    }
  }
  const int sentinel = n + 4 * index;
  inner.finish(count, sentinel);
  outgoing.finish(out_count, sentinel + 2);
  wrapped.finish(wrapped_count, sentinel);
}

void CellList::PairBuffer::make_room(std::size_t size) {
  if (b.size() >= size) return;
  const std::size_t grown = std::max(size, 2 * b.size());
  a.resize(grown);
  b.resize(grown);
}

// Pads to whole blocks with a pair of sentinels (slots after the n particles).
void CellList::PairBuffer::finish(std::size_t pairs, int sentinel) {
  make_room(pairs + kPairBlock);
  while (pairs % kPairBlock != 0) {
    a[pairs] = 2 * sentinel;
    b[pairs] = 2 * (sentinel + 1);
    ++pairs;
  }
  count = pairs;
}

// Gathers the positions of gathered indices [from, to) and says whether the list still holds
// for them: nobody there left or moved more than half a skin since it was built.
bool CellList::gather_range(const Particles& particles, const Domain& domain, std::size_t from,
                            std::size_t to) {
  const Real limit2 = 0.25 * skin_ * skin_;
  // Raw pointers in locals: the stores could otherwise alias the vectors' own fields.
  const int* order = order_.data();
  const ParticleStatus* status = particles.status.data();
  const Real* px = particles.x.data();
  const Real* py = particles.y.data();
  const Real* built = position_built_.data();
  Real* position = position_.data();
  Real* force = force_.data();
  const bool periodic_x = domain.periodic_x, periodic_y = domain.periodic_y;
  const Real length = domain.length, width = domain.width;
  const Real half_length = length / 2, half_width = width / 2;
  for (std::size_t k = from; k < to; ++k) {
    const int i = order[k];
    if (status[i] == ParticleStatus::kLeft) return false;
    Real x = px[i], y = py[i];
    const Real x_built = built[2 * k], y_built = built[2 * k + 1];
    Real dx = x - x_built, dy = y - y_built;
    // Unwrapped: a particle that crossed a periodic edge since the build is put back on the
    // side it was built on, so every pair of the direct list is still seen without a minimum
    // image (its separation is the build's plus two half skins at most, far below half a box).
    if (periodic_x) {
      x = dx > half_length ? x - length : dx < -half_length ? x + length : x;
      dx = x - x_built;
    }
    if (periodic_y) {
      y = dy > half_width ? y - width : dy < -half_width ? y + width : y;
      dy = y - y_built;
    }
    position[2 * k] = x;
    position[2 * k + 1] = y;
    force[2 * k] = force[2 * k + 1] = 0;  // here rather than in a pass of its own
    if (dx * dx + dy * dy > limit2) return false;
  }
  return true;
}

// Gathers the positions in list order and says whether the list still holds: same set of
// particles, same geometry, nobody moved more than half a skin since it was built.
bool CellList::gather_if_valid(const Particles& particles, const Domain& domain, Real cutoff,
                               Workers* workers) {
  if (order_.empty() || cutoff != cutoff_ || domain.length != domain_.length ||
      domain.width != domain_.width || domain.periodic_x != domain_.periodic_x ||
      domain.periodic_y != domain_.periodic_y)
    return false;
  if (workers == nullptr || strips_.size() == 1)
    return gather_range(particles, domain, 0, order_.size());
  std::vector<char> valid(strips_.size(), 0);
  workers->run(static_cast<int>(strips_.size()), [&](int s) {
    const Strip& strip = strips_[static_cast<std::size_t>(s)];
    valid[static_cast<std::size_t>(s)] = gather_range(
        particles, domain, static_cast<std::size_t>(strip.begin), static_cast<std::size_t>(strip.end));
  });
  return std::all_of(valid.begin(), valid.end(), [](char v) { return v != 0; });
}

// Strip `index`'s pair forces into its own particles (see the class comment): the previous
// strip's outgoing pairs on their b side, its inner pairs, its outgoing pairs on their a side.
Real CellList::add_strip_forces(int index, const PairPotential& potential, const Domain& open) {
  const auto s = static_cast<std::size_t>(index);
  const Strip& strip = strips_[s];
  Real* force = force_.data();
  const Real* position = position_.data();
  Real closest = std::numeric_limits<Real>::infinity();
  if (index > 0)
    closest = accumulate_pair_forces(potential, open, strips_[s - 1].outgoing.list(), position,
                                     force, simd_path_, PairSides::kOnlyB);
  closest = std::min(closest, accumulate_pair_forces(potential, open, strip.inner.list(), position,
                                                     force, simd_path_, PairSides::kBoth));
  if (strip.outgoing.count > 0)
    closest = std::min(closest, accumulate_pair_forces(potential, open, strip.outgoing.list(),
                                                       position, force, simd_path_,
                                                       PairSides::kOnlyA));
  return closest;
}

Real CellList::compute_forces(Particles& particles, const PairPotential& potential,
                              const Domain& domain, bool want_energy, Workers* workers,
                              bool scatter) {
  // The energy is summed over the one-strip list; four strips per thread balance the load.
  const int strips = workers == nullptr || want_energy ? 1 : 4 * workers->threads();
  if (strips != requested_strips_ || !gather_if_valid(particles, domain, potential.cutoff, workers)) {
    requested_strips_ = strips;
    // The skin must leave three cells per periodic direction for the half shell.
    skin_ = 0.3 * potential.cutoff;
    const Real reach = potential.cutoff + skin_;
    if ((domain.periodic_x && domain.length < 3 * reach) ||
        (domain.periodic_y && domain.width < 3 * reach))
      skin_ = 0;
    build(particles, domain, potential.cutoff + skin_, strips, workers);
    position_built_.resize(position_.size());
    const std::size_t placed = 2 * order_.size();
    std::copy(position_.begin() + static_cast<std::ptrdiff_t>(placed), position_.end(),
              position_built_.begin() + static_cast<std::ptrdiff_t>(placed));
    const auto make = [&](int s) {
      Strip& strip = strips_[static_cast<std::size_t>(s)];
      const auto from = static_cast<std::ptrdiff_t>(2 * strip.begin);
      const auto to = static_cast<std::ptrdiff_t>(2 * strip.end);
      std::fill(force_.begin() + from, force_.begin() + to, Real{0});
      std::copy(position_.begin() + from, position_.begin() + to, position_built_.begin() + from);
      make_pairs(strip, s, domain, potential.cutoff + skin_);
    };
    if (workers != nullptr) workers->run(static_cast<int>(strips_.size()), make);
    else
      for (int s = 0; s < static_cast<int>(strips_.size()); ++s) make(s);
    cutoff_ = potential.cutoff;
    domain_ = domain;
  }
  // The direct pairs without a minimum image, strip by strip, then those across a periodic edge
  // with it.
  const Domain open{domain.length, domain.width, false, false};
  const int count = static_cast<int>(strips_.size());
  const auto strip_forces = [&](int s) {
    strips_[static_cast<std::size_t>(s)].closest2 = add_strip_forces(s, potential, open);
  };
  if (workers != nullptr) workers->run(count, strip_forces);
  else
    for (int s = 0; s < count; ++s) strip_forces(s);
  closest2_ = std::numeric_limits<Real>::infinity();
  for (const Strip& strip : strips_) {
    closest2_ = std::min(closest2_, strip.closest2);
    if (strip.wrapped.count > 0)
      closest2_ = std::min(closest2_, accumulate_pair_forces(potential, domain, strip.wrapped.list(),
                                                             position_.data(), force_.data(),
                                                             simd_path_));
  }
  Real energy = 0;
  if (want_energy) {
    const Strip& only = strips_.front();  // want_energy: one strip, every pair in its lists
    energy = pair_energy(potential, open, only.inner.list(), position_.data()) +
             pair_energy(potential, domain, only.wrapped.list(), position_.data());
  }
  // Back to id order by ranges of ids: each thread writes its own stretch of fx and fy.
  if (!scatter) return energy;
  const int n = particles.size();
  const auto scatter_range = [&](int s) {
    scatter_forces(particles, run_begin(n, s, count), run_begin(n, s + 1, count));
  };
  if (workers != nullptr) workers->run(count, scatter_range);
  else
    for (int s = 0; s < count; ++s) scatter_range(s);
  return energy;
}

void CellList::scatter_forces(Particles& particles, int begin, int end) const {
  const int* slot_of = slot_of_.data();
  const Real* force = force_.data();
  Real* fx = particles.fx.data();
  Real* fy = particles.fy.data();
  for (int i = begin; i < end; ++i) {
    const int k = slot_of[i];
    fx[i] = k < 0 ? 0 : force[2 * k];
    fy[i] = k < 0 ? 0 : force[2 * k + 1];
  }
}

ClosestPair closest_pair(const Particles& particles, const Domain& domain, Real reach) {
  CellGrid grid;
  const int n = particles.size();
  grid.reset(domain, reach, n);
  for (int i = 0; i < n; ++i)
    if (particles.status[i] != ParticleStatus::kLeft) grid.insert(i, particles.x[i], particles.y[i]);
  ClosestPair best{std::numeric_limits<Real>::infinity(), -1, -1};
  Real best2 = best.distance;
  for (int i = 0; i < n; ++i) {
    if (particles.status[i] == ParticleStatus::kLeft) continue;
    grid.for_each_neighbour(i, particles.x[i], particles.y[i], particles.x, particles.y,
                            [&](int j, Real, Real, Real r2) {
                              if (j > i && r2 < best2) {
                                best2 = r2;
                                best = {0, i, j};
                              }
                            });
  }
  if (best.a >= 0) best.distance = std::sqrt(best2);
  return best;
}

Real brute_force_forces(Particles& particles, const PairPotential& potential, const Domain& domain,
                        bool want_energy) {
  const int n = particles.size();
  const Real rc2 = potential.cutoff * potential.cutoff;
  particles.fx.setZero();
  particles.fy.setZero();
  Real energy = 0;
  for (int i = 0; i < n; ++i) {
    if (particles.status[i] == ParticleStatus::kLeft) continue;
    for (int j = i + 1; j < n; ++j) {
      if (particles.status[j] == ParticleStatus::kLeft) continue;
      Real dx = particles.x[j] - particles.x[i];
      Real dy = particles.y[j] - particles.y[i];
      if (domain.periodic_x) dx -= domain.length * std::round(dx / domain.length);
      if (domain.periodic_y) dy -= domain.width * std::round(dy / domain.width);
      const Real r2 = dx * dx + dy * dy;
      if (r2 >= rc2) continue;
      const Real f = potential.force_over_r(r2);
      particles.fx[i] -= f * dx;
      particles.fy[i] -= f * dy;
      particles.fx[j] += f * dx;
      particles.fy[j] += f * dy;
      if (want_energy) energy += potential.energy(r2);
    }
  }
  return energy;
}

}  // namespace rainslide::engine
