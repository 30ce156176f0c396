// The order of one step: rain and the water in the soil (Eq. 5, hydrology.hpp), strength
// (Eqs. 8, 9, strength.hpp), forces (Eqs. 3-7), the Mohr-Coulomb trigger (Eqs. 1, 2,
// trigger.hpp), dynamic friction (Eqs. 10-12), velocity Verlet (Eqs. 13-14), the edges
// (boundaries.hpp) and the event catalog (catalog.hpp).
#include "engine/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <type_traits>

#include "engine/analytic.hpp"
#include "engine/boundaries.hpp"
#include "engine/hydrology.hpp"
#include "engine/motion.hpp"
#include "engine/pair_kernels.hpp"
#include "engine/trigger.hpp"

namespace rainslide::engine {

std::size_t Simulation::snapshot_bytes() const {
  const Particles& p = particles_;
  return sizeof(*this) +
         heap_bytes_of(p.x, p.y, p.vx, p.vy, p.fx, p.fy, p.dry_mass, p.water, p.pore_pressure_ratio,
                       p.status, p.last_event, surface_.cohesion, surface_.friction_factor) +
         cells_.heap_bytes() + grid_.heap_bytes() + rest_.heap_bytes() + catalog_.heap_bytes() +
         heap_bytes_of(factor_, cohesion_, g_sin_, g_cos_, box_x_lo_, box_x_hi_, box_y_lo_,
                       box_y_hi_, total_mass_, inverse_mass_, mover_friction_factor_, movers_,
                       changed_, look_) +
         heap_bytes_of(walls_, drain_level_, held_, asset_, hit_event_, hit_asset_,
                       slope_blocks_, slope_block_stale_) +
         heap_bytes_of(slope_factor_, slope_saturation_, slope_fs_, slope_block_kept_,
                       slope_particle_stale_) +
         interventions_heap_bytes(interventions_);
}
namespace {

// body(i) for every mover i, ascending. When everyone moves (the bulk of an avalanche, the
// gas benchmark) the loop runs over 0..n-1 directly, which the compiler can vectorise.
template <class Body>
[[gnu::always_inline]] inline void for_each_mover(const std::vector<int>& movers, int n,
                                                  Body&& body) {
  if (static_cast<int>(movers.size()) == n) {
    for (int i = 0; i < n; ++i) body(i);
  } else {
    for (const int i : movers) body(i);
  }
}

}  // namespace

Simulation::Simulation(const Params& params) : params_(params) {
  validate(params_);
  const int nx = params_.grid_nx, ny = params_.grid_ny;
  particles_.resize(nx * ny);
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      const int id = i * ny + j;
      particles_.x[id] = (i + 0.5) * params_.grid_spacing;
      particles_.y[id] = (j + 0.5) * params_.grid_spacing;
    }
  }
  particles_.dry_mass.setConstant(params_.mass);
  if (params_.initial_saturation > 0) {  // a soil wet for long: pore pressure in equilibrium
    particles_.water.setConstant(params_.initial_saturation * params_.water_capacity *
                                 params_.mass);
    particles_.pore_pressure_ratio.setConstant(params_.initial_saturation *
                                               params_.saturated_pore_pressure_ratio);
  }
  initialise();
}

Simulation::Simulation(const Params& params, const Particles& initial)
    : params_(params), particles_(initial) {
  validate(params_);
  const int n = particles_.size();
  for (const RealArray* a : {&particles_.y, &particles_.vx, &particles_.vy, &particles_.fx,
                             &particles_.fy, &particles_.dry_mass, &particles_.water,
                             &particles_.pore_pressure_ratio}) {
    if (a->size() != n) throw std::invalid_argument("initial particles: arrays of unequal size");
  }
  if (particles_.status.size() != n || particles_.last_event.size() != n)
    throw std::invalid_argument("initial particles: arrays of unequal size");
  for (int i = 0; i < n; ++i) {
    if (particles_.status[i] == ParticleStatus::kLeft) continue;
    const bool inside = particles_.x[i] >= 0 && particles_.x[i] < params_.slope_length &&
                        particles_.y[i] >= 0 && particles_.y[i] < params_.slope_width;
    if (!inside) {
      std::ostringstream m;
      m << "initial particle " << i << " at (" << particles_.x[i] << ", " << particles_.y[i]
        << ") lies outside the slope [0, " << params_.slope_length << ") x [0, "
        << params_.slope_width << ")";
      throw std::invalid_argument(m.str());
    }
    const Real r_u = particles_.pore_pressure_ratio[i];
    if (!(particles_.dry_mass[i] > 0) || !std::isfinite(particles_.dry_mass[i]) ||
        !(particles_.water[i] >= 0) ||
        !std::isfinite(particles_.water[i]) || !(r_u >= 0 && r_u < 1) ||
        !std::isfinite(particles_.vx[i]) || !std::isfinite(particles_.vy[i]))
      throw std::invalid_argument("initial particle " + std::to_string(i) +
                                  ": mass must be finite and > 0, water finite and >= 0, pore "
                                  "pressure ratio in [0, 1) and velocity finite");
    // A number that is finite but overflows once the step works with it (the total mass, the
    // kinetic energy) is a numerical failure of the input, as a non-finite one would be.
    const Real total_mass = particles_.dry_mass[i] + particles_.water[i];
    const Real speed2 = particles_.vx[i] * particles_.vx[i] + particles_.vy[i] * particles_.vy[i];
    if (!std::isfinite(total_mass * speed2) || !std::isfinite(total_mass * params_.gravity)) {
      std::ostringstream m;
      m << "initial particle " << i << ": mass " << particles_.dry_mass[i] << ", water "
        << particles_.water[i] << ", velocity (" << particles_.vx[i] << ", " << particles_.vy[i]
        << ") overflow its weight or kinetic energy";
      throw NumericalError(m.str());
    }
    if (particles_.status[i] == ParticleStatus::kResting && speed2 != 0) {
      std::ostringstream m;
      m << "initial particle " << i << " is resting (moving = 0) with velocity ("
        << particles_.vx[i] << ", " << particles_.vy[i] << "): a resting particle has v = 0";
      throw std::invalid_argument(m.str());
    }
    if (params_.hydrology == Hydrology::kReservoir &&
        particles_.water[i] > params_.water_capacity * particles_.dry_mass[i] * (1 + 1e-12))
      throw std::invalid_argument("initial particle " + std::to_string(i) + ": water " +
                                  std::to_string(particles_.water[i]) +
                                  " exceeds water_capacity x its dry mass");
  }
  initialise();
  // Two particles on (or all but on) the same spot give a pair force of 0/0 or past a double:
  // the grid never has them, a frame from another tool can (found by fuzzing --from).
  for (int i = 0; i < n; ++i)
    if (particles_.status[i] != ParticleStatus::kLeft &&
        !(std::isfinite(particles_.fx[i]) && std::isfinite(particles_.fy[i]))) {
      std::ostringstream m;
      m << "initial particle " << i << " at (" << particles_.x[i] << ", " << particles_.y[i]
        << "): its force is not finite; another particle lies on (or all but on) the same spot";
      throw NumericalError(m.str());
    }
}

void Simulation::initialise() {
  lightest_ = particles_.size() > 0 ? particles_.dry_mass.minCoeff() : 0;
  derive();
  surface_ = make_surface(params_, params_.seed);
  rain_key_ = Rng(params_.seed, kRainStream).next();
  const int n = particles_.size();
  for (RealArray* a : {&factor_, &cohesion_, &g_sin_, &g_cos_}) a->setZero(n);
  for (RealArray* a : {&box_x_lo_, &box_x_hi_, &box_y_lo_, &box_y_hi_, &total_mass_,
                       &inverse_mass_, &mover_friction_factor_})
    a->setZero(n);
  rest_.reset(n);
  const int threads = threads_for(params_.threads, n);
  workers_ = threads > 1 ? std::make_shared<Workers>(threads) : nullptr;
  movers_.clear();
  left_count_ = 0;
  for (int i = 0; i < n; ++i) {
    refresh_local(i);
    refresh_mover(i);
    if (particles_.status[i] == ParticleStatus::kMoving) movers_.push_back(i);
    if (particles_.status[i] == ParticleStatus::kLeft) ++left_count_;
  }
  total_water_ = 0;
  for (int i = 0; i < n; ++i)
    if (particles_.status[i] != ParticleStatus::kLeft) total_water_ += particles_.water[i];
  rebuild_forces();
  finish_step();
}

void Simulation::derive() {
  const Real alpha = degrees_to_radians(params_.slope_angle);
  sigma_ = effective_sigma(params_);
  g_sin_slope_ = params_.gravity * std::sin(alpha);
  g_cos_slope_ = params_.gravity * std::cos(alpha);
  strength_ = strength_now(params_, observables_.wetting);
  potential_ = {params_.potential, effective_epsilon(params_), sigma_, params_.cutoff,
                params_.shift_potential};
  // Velocity Verlet is stable for h omega < 2; a contact at 2r has omega^2 = k / m, and the
  // closest contact allowed (0.8 x 2r, docs/model.md) is about 40 times stiffer.
  const Real k = potential_.stiffness(2 * params_.radius);
  contact_substep_ = k > 0 && lightest_ > 0
                         ? 2 * std::numbers::pi * std::sqrt(lightest_ / k) /
                               params_.substeps_per_contact_period
                         : std::numeric_limits<Real>::infinity();
  slope_state_valid_ = false;
  slope_changed();
}

// What the surface and the slope give under particle i: beyond the toe the ground is flat.
// Also records the box around i within which all of that stays the same (its surface cell,
// cut at the toe), so a move inside it needs no look-up.
void Simulation::refresh_local(int i) {
  slope_changed_at(i);
  const Real x = particles_.x[i], y = particles_.y[i];
  const int cx = surface_.cell_x(x), cy = surface_.cell_y(y);
  factor_[i] = surface_.friction_factor(cx, cy);
  mover_friction_factor_[i] =
      factor_[i] * strength_.effective_fraction(particles_.pore_pressure_ratio[i]);
  cohesion_[i] = surface_.cohesion(cx, cy);
  const bool flat = params_.toe >= 0 && x > params_.toe;
  g_sin_[i] = flat ? 0 : g_sin_slope_;
  g_cos_[i] = flat ? params_.gravity : g_cos_slope_;
  Real lo = cx * surface_.cell, hi = (cx + 1) * surface_.cell;
  if (params_.toe >= 0 && params_.toe >= lo && params_.toe < hi) {
    if (flat) lo = std::nextafter(params_.toe, hi);  // flat means x > toe
    else hi = std::nextafter(params_.toe, hi);       // sloped means x <= toe
  }
  box_x_lo_[i] = lo;
  box_x_hi_[i] = hi;
  box_y_lo_[i] = cy * surface_.cell;
  box_y_hi_[i] = (cy + 1) * surface_.cell;
  if (spatial_) {
    const Spot spot = spot_at(interventions_, params_.radius, x, y, box_x_lo_[i], box_x_hi_[i],
                              box_y_lo_[i], box_y_hi_[i]);
    drain_level_[i] = spot.drain_level;
    held_[i] = spot.held ? 1 : 0;
    asset_[i] = spot.asset;
  }
}

// After a move: look up again only when the particle left its box.
void Simulation::refresh_local_if_moved(int i) {
  const Real x = particles_.x[i], y = particles_.y[i];
  if (x < box_x_lo_[i] || x >= box_x_hi_[i] || y < box_y_lo_[i] || y >= box_y_hi_[i])
    refresh_local(i);
}

void Simulation::refresh_mover(int i) {
  total_mass_[i] = particles_.dry_mass[i] + particles_.water[i];
  inverse_mass_[i] = 1.0 / total_mass_[i];
  mover_friction_factor_[i] =
      factor_[i] * strength_.effective_fraction(particles_.pore_pressure_ratio[i]);
}

PairPotential Simulation::pair_potential() const { return potential_; }

Domain Simulation::domain() const {
  return {params_.slope_length, params_.slope_width,
          params_.downslope == DownslopeBoundary::kPeriodic,
          params_.lateral == LateralBoundary::kPeriodic};
}

Real Simulation::potential_energy() const {
  Particles copy = particles_;
  CellList cells;
  return cells.compute_forces(copy, potential_, domain(), true);
}

// The linked cells are not maintained while most particles move (the full pair loop does not
// need them); they are rebuilt on first use after that.
void Simulation::ensure_grid() {
  if (!grid_stale_) return;
  const int n = particles_.size();
  grid_.reset(domain(), params_.cutoff, n);
  for (int i = 0; i < n; ++i)
    if (particles_.status[i] != ParticleStatus::kLeft) grid_.insert(i, particles_.x[i], particles_.y[i]);
  grid_stale_ = false;
}

// From scratch: the grid, every resting particle's rest force, then the moving contributions.
void Simulation::rebuild_forces() {
  summary_valid_ = false;
  const int n = particles_.size();
  grid_stale_ = true;
  ensure_grid();
  for (int i = 0; i < n; ++i)
    if (particles_.status[i] == ParticleStatus::kResting)
      rest_.recompute(i, grid_, particles_, potential_);
  rest_.mark_all_perturbed();
  compute_forces_sparse();
  if (movers_.empty()) rest_.restore(particles_);
  forces_valid_ = true;
}

// Forces at the current positions, Eqs. 6-7, for pairs that involve a moving particle: mover
// by mover in ascending id, each pair once (with a resting neighbour, or the other mover when
// it has the higher id), its force added to the neighbour as it is met and to the mover after
// its last pair. The rest forces' perturbed list takes the resting neighbours in that order.
void Simulation::compute_forces_sparse() {
  ensure_grid();
  rest_.restore(particles_);
  for (int i : movers_) particles_.fx[i] = particles_.fy[i] = 0;
  // The kernel inlined, with the constants PairPotential::force_over_r has (the same bits).
  detail::with_kernel(potential_, [&](const auto& kernel) { sparse_forces(kernel); });
}

template <class Kernel>
void Simulation::sparse_forces(const Kernel& kernel) {
  for (int i : movers_) {
    Real fx = 0, fy = 0;
    grid_.for_each_neighbour(i, particles_.x[i], particles_.y[i], particles_.x, particles_.y,
                             [&](int j, Real dx, Real dy, Real r2) {
                               const bool resting = particles_.status[j] == ParticleStatus::kResting;
                               if (!resting && j < i) return;  // that pair was done from j
                               closest2_ = std::min(closest2_, r2);
                               const Real f = kernel.force_over_r(r2);
                               fx -= f * dx;
                               fy -= f * dy;
                               particles_.fx[j] += f * dx;
                               particles_.fy[j] += f * dy;
                               if (resting) rest_.mark_perturbed(j);
                             });
    particles_.fx[i] += fx;
    particles_.fy[i] += fy;
  }
}

bool Simulation::bulk_motion() const {
  return movers_.size() * 8 > static_cast<std::size_t>(particles_.size() - left_count_);
}

bool Simulation::compute_forces() {
  // Many movers: one half-shell pass over all pairs beats neighbourhood queries.
  if (bulk_motion()) {
    const bool deferred = mover_set().ids == nullptr;
    cells_.compute_forces(particles_, potential_, domain(), false, workers_.get(), !deferred);
    closest2_ = std::min(closest2_, cells_.closest2());
    rest_.mark_all_perturbed();
    return deferred;
  }
  compute_forces_sparse();
  return false;
}

Real Simulation::static_friction() const { return strength_.static_friction; }
Real Simulation::dynamic_friction() const { return strength_.dynamic_friction; }
Real Simulation::static_friction_at(int i) const {
  return strength_.static_friction * factor_[i] *
         strength_.effective_fraction(particles_.pore_pressure_ratio[i]);
}
Real Simulation::dynamic_friction_at(int i) const {
  return strength_.dynamic_friction * factor_[i] *
         strength_.effective_fraction(particles_.pore_pressure_ratio[i]);
}
Real Simulation::cohesion_at(int i) const {
  return cohesion_[i] + strength_.suction_cohesion * (1 - saturation_at(i));
}
Real Simulation::saturation_at(int i) const {
  return saturation_of(params_, particles_.dry_mass[i], particles_.water[i]);
}

// F^(s) + c' of particle i as it stands (Eqs. 1, 8; strength.hpp).
Real Simulation::static_resistance(int i) const {
  const Real total_mass = particles_.dry_mass[i] + particles_.water[i];
  return strength_.static_resistance(factor_[i], particles_.pore_pressure_ratio[i], total_mass,
                                     g_cos_[i], cohesion_[i], saturation_at(i));
}

// The downslope component of F^(a) = F^(g) + F^(i) (Eqs. 3, 4); against a wall's face the wall
// takes whatever pushes downslope.
Real Simulation::active_force_x(int i, Real total_mass) const {
  const Real ax = total_mass * g_sin_[i] + particles_.fx[i];
  return spatial_ && held_[i] != 0 ? std::min<Real>(ax, 0) : ax;
}

// Eq. 2 with F^(a) = F^(g) + F^(i) (Eqs. 3, 4).
bool Simulation::overcomes_resistance(int i) const {
  const Real total_mass = particles_.dry_mass[i] + particles_.water[i];
  return overcomes(active_force_x(i, total_mass), particles_.fy[i], static_resistance(i));
}

Real Simulation::factor_of_safety(int i) const {
  if (particles_.status[i] == ParticleStatus::kLeft) return std::numeric_limits<Real>::quiet_NaN();
  return force_balance(i).factor_of_safety;
}

Real Simulation::infinite_slope_factor_of_safety(int i) const {
  if (particles_.status[i] == ParticleStatus::kLeft) return std::numeric_limits<Real>::quiet_NaN();
  return infinite_slope_factor_of_safety(i, saturation_at(i));
}

// The same for a particle on the slope whose saturation is already known.
Real Simulation::infinite_slope_factor_of_safety(int i, Real saturation) const {
  const Real total_mass = particles_.dry_mass[i] + particles_.water[i];
  return engine::factor_of_safety(
      strength_.static_resistance(factor_[i], particles_.pore_pressure_ratio[i], total_mass,
                                  g_cos_[i], cohesion_[i], saturation),
      total_mass * g_sin_[i]);
}

// In blocks of kMoverBlock particles on the step's threads, the blocks' sums added in order:
// the same bits for any number of threads, and for one block those of a plain loop. Only the
// blocks marked since the last call are summed again (slope_blocks_), and in those only the
// marked particles computed again when the block's values are kept (slope_factor_ ...).
const SlopeState& Simulation::slope_state() const {
  if (slope_state_valid_) return slope_state_;
  const int n = particles_.size();
  const std::size_t block_count = static_cast<std::size_t>((n + kMoverBlock - 1) / kMoverBlock);
  std::vector<SlopeBlock>& blocks = slope_blocks_;
  if (blocks.size() != block_count) slope_blocks_stale_ = true;
  blocks.resize(block_count);
  slope_block_stale_.resize(block_count);
  slope_block_kept_.resize(block_count);
  slope_particle_stale_.resize(static_cast<std::size_t>(n));
  if (slope_factor_.size() != n) {
    slope_factor_.resize(n);
    slope_saturation_.resize(n);
    slope_fs_.resize(n);
  }
  const bool every_block = slope_blocks_stale_;
  std::vector<int> stale;
  for (std::size_t k = 0; k < block_count; ++k)
    if (every_block || slope_block_stale_[k] != 0) stale.push_back(static_cast<int>(k));
  const RealArray& r_u = particles_.pore_pressure_ratio;
  // One particle's terms added to its block's sums, in id order.
  const auto add = [](SlopeBlock& b, int i, Real pressure, bool sloped, Real factor,
                      Real saturation, Real fs) __attribute__((always_inline)) {
    ++b.on_slope;
    b.factor_sum += factor;
    b.saturation_sum += saturation;
    b.pressure_sum += pressure;
    b.max_pressure = std::max(b.max_pressure, pressure);
    if (!sloped) return;  // the flat runout, where nothing drives
    ++b.sloped;
    b.fs_sum += fs;
    b.below_one += fs < 1;
    if (fs < b.fs_min) {
      b.fs_min = fs;
      b.weakest = i;
    }
  };
  const auto sum_block = [&](int task) {
    const auto k = static_cast<std::size_t>(stale[static_cast<std::size_t>(task)]);
    const int from = static_cast<int>(k) * kMoverBlock, to = std::min(n, from + kMoverBlock);
    const ParticleStatus* status = particles_.status.data();
    const Real* pressure = r_u.data();
    const Real* g_sin = g_sin_.data();
    Real* kept_factor = slope_factor_.data();
    Real* kept_saturation = slope_saturation_.data();
    Real* kept_fs = slope_fs_.data();
    std::uint8_t* marked = slope_particle_stale_.data();
    // Particle i's terms, as a new pass computes them.
    const auto terms = [&](int i, Real& factor, Real& saturation, Real& fs) {
      factor = factor_[i] * strength_.effective_fraction(pressure[i]);
      saturation = saturation_at(i);
      fs = g_sin[i] > 0 ? infinite_slope_factor_of_safety(i, saturation) : 0;
    };
    // Keep the terms when only some blocks are summed: the next calls will likely sum this one
    // again for a few of its particles.
    const bool keep = !every_block;
    SlopeBlock b;
    if (keep && slope_block_kept_[k] != 0) {
      for (int i = from; i < to; ++i)
        if (marked[i] != 0 && status[i] != ParticleStatus::kLeft)
          terms(i, kept_factor[i], kept_saturation[i], kept_fs[i]);
      // A loop without calls or stores, so the sums stay in registers.
      SlopeBlock sums;
      for (int i = from; i < to; ++i)
        if (status[i] != ParticleStatus::kLeft)
          add(sums, i, pressure[i], g_sin[i] > 0, kept_factor[i], kept_saturation[i], kept_fs[i]);
      b = sums;
    } else {
      for (int i = from; i < to; ++i) {
        if (status[i] == ParticleStatus::kLeft) continue;
        Real factor = 0, saturation = 0, fs = 0;
        terms(i, factor, saturation, fs);
        if (keep) {
          kept_factor[i] = factor;
          kept_saturation[i] = saturation;
          kept_fs[i] = fs;
        }
        add(b, i, pressure[i], g_sin[i] > 0, factor, saturation, fs);
      }
    }
    std::fill(marked + from, marked + to, std::uint8_t{0});
    slope_block_kept_[k] = keep ? 1 : 0;
    blocks[k] = b;
  };
  const int tasks = static_cast<int>(stale.size());
  if (workers_ && tasks > 1) workers_->run(tasks, sum_block);
  else
    for (int t = 0; t < tasks; ++t) sum_block(t);
  std::fill(slope_block_stale_.begin(), slope_block_stale_.end(), std::uint8_t{0});
  slope_blocks_stale_ = false;
  SlopeState s;
  SlopeBlock all;
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const SlopeBlock& b = blocks[k];
    const bool first = k == 0;
    all.factor_sum = first ? b.factor_sum : all.factor_sum + b.factor_sum;
    all.saturation_sum = first ? b.saturation_sum : all.saturation_sum + b.saturation_sum;
    all.pressure_sum = first ? b.pressure_sum : all.pressure_sum + b.pressure_sum;
    all.fs_sum = first ? b.fs_sum : all.fs_sum + b.fs_sum;
    all.on_slope += b.on_slope;
    all.sloped += b.sloped;
    all.below_one += b.below_one;
    all.max_pressure = std::max(all.max_pressure, b.max_pressure);
    if (b.fs_min < all.fs_min) {  // strictly: the lowest id among equal minima, as one loop
      all.fs_min = b.fs_min;
      all.weakest = b.weakest;
    }
  }
  const Real mean_factor = all.on_slope > 0 ? all.factor_sum / all.on_slope : 1;
  s.mean_static_friction = strength_.static_friction * mean_factor;
  s.mean_dynamic_friction = strength_.dynamic_friction * mean_factor;
  s.mean_saturation = all.on_slope > 0 ? all.saturation_sum / all.on_slope : 0;
  s.mean_pore_pressure_ratio = all.on_slope > 0 ? all.pressure_sum / all.on_slope : 0;
  s.max_pore_pressure_ratio = all.max_pressure;
  const Real nan = std::numeric_limits<Real>::quiet_NaN();
  s.min_factor_of_safety = all.sloped > 0 ? all.fs_min : nan;
  s.mean_factor_of_safety = all.sloped > 0 ? all.fs_sum / all.sloped : nan;
  s.weakest_particle = all.weakest;
  s.below_one = all.below_one;
  slope_state_ = s;
  slope_state_valid_ = true;
  return slope_state_;
}

void Simulation::parallel_for(int count, const std::function<void(int, int)>& fn) const {
  const int blocks = (count + kMoverBlock - 1) / kMoverBlock;
  const auto block = [&](int k) {
    const int from = k * kMoverBlock;
    fn(from, std::min(count, from + kMoverBlock));
  };
  if (workers_) workers_->run(blocks, block);
  else
    for (int k = 0; k < blocks; ++k) block(k);
}

Simulation::LocalState Simulation::local_state(int i) const {
  LocalState l;
  l.saturation = saturation_at(i);
  if (particles_.status[i] == ParticleStatus::kLeft) {
    l.factor_of_safety = l.infinite_slope_factor_of_safety = std::numeric_limits<Real>::quiet_NaN();
    return l;
  }
  // The accessors' formulas, with F^(s) + c' computed once (in force_balance).
  l.balance = force_balance(i);
  l.factor_of_safety = l.balance.factor_of_safety;
  const Real total_mass = particles_.dry_mass[i] + particles_.water[i];
  l.infinite_slope_factor_of_safety =
      engine::factor_of_safety(l.balance.resisting, total_mass * g_sin_[i]);
  l.static_friction = static_friction_at(i);
  l.cohesion = cohesion_[i] + strength_.suction_cohesion * (1 - l.saturation);
  l.held = held_by_wall(i);
  return l;
}

// Eq. 2: a resting particle starts to move when |F^(a)| > F^(s) + c'.
bool Simulation::try_trigger(int i) {
  if (!overcomes_resistance(i)) return false;
  particles_.status[i] = ParticleStatus::kMoving;
  refresh_mover(i);
  changed_.push_back(i);
  catalog_.record_trigger(i, particles_.x[i], particles_.y[i], observables_.rain_time,
                          observables_.dynamics_time + elapsed_in_step_, particles_);
  ++observables_.triggered;
  if (spatial_ && asset_[i] >= 0) note_hit(i);
  return true;
}

// One rain-clock step of the water (hydrology.hpp) and the check of every resting particle
// against Eq. 2 under the strength it leaves (strength.hpp): one pass over the particles.
// kSpatial: drains hold the water down, walls hold particles (interventions.hpp); a run without
// them compiles the pass as it always was.
namespace {

// What one block of the rain pass reads, by value: the pass copies it into locals that nothing
// else can reach, so the loop keeps them in registers while it stores the water.
struct RainPass {
  Real* water;
  Real* pressure;
  const Real* dry;
  const Real* fx;
  const Real* fy;
  const ParticleStatus* status;
  const Real* factor;
  const Real* cohesion;
  const Real* g_sin;
  const Real* g_cos;
  const Real* drain;           // drain level per particle (+inf: none); kSpatial only
  const std::uint8_t* held;    // 1: a wall holds it; kSpatial only
  Strength strength;
  Real capacity, saturated_ratio;
  std::uint64_t rain_key, counter0;
  bool raining, water_changes;
};

struct RainSums {
  Real water = 0, runoff = 0, drained = 0;  // [mass]
};

template <class Water, bool kSpatial>
RainSums rain_block(const RainPass pass, const Water model, int from, int to,
                    std::vector<int>& overcome) {
  Real water_sum = 0, runoff = 0;
  [[maybe_unused]] Real drained = 0;
  Real* water = pass.water;
  Real* pressure = pass.pressure;
  const Real* dry = pass.dry;
  const ParticleStatus* status = pass.status;
  for (int i = from; i < to; ++i) {
    if (status[i] == ParticleStatus::kLeft) continue;
    Real saturation = 0;
    if (pass.water_changes) {
      // Eq. 5 with a random intake per particle and step, sigma_i = I u (docs/model.md).
      const Real u = pass.raining ? counter_uniform(pass.rain_key,
                                                    pass.counter0 + static_cast<std::uint64_t>(i))
                                  : 0;
      const WaterStep w = model.step(dry[i], water[i], pressure[i], u);
      saturation = w.saturation;
      runoff += w.runoff;
    } else {
      saturation = model.saturation(dry[i], water[i]);
    }
    if constexpr (kSpatial) {
      if (std::isfinite(pass.drain[i])) {  // a drain: the water and the pore pressure held down
        const Real most = pass.drain[i] * pass.capacity * dry[i];
        if (water[i] > most) {
          drained += water[i] - most;
          water[i] = most;
          saturation = model.saturation(dry[i], water[i]);
        }
        pressure[i] = std::min(pressure[i], pass.drain[i] * pass.saturated_ratio);
      }
    }
    water_sum += water[i];
    if (status[i] != ParticleStatus::kResting) continue;
    // try_trigger's test, inlined for the quiet steps, which dominate a run.
    const Real total_mass = dry[i] + water[i];
    const Real resistance = pass.strength.static_resistance(
        pass.factor[i], pressure[i], total_mass, pass.g_cos[i], pass.cohesion[i], saturation);
    Real ax = total_mass * pass.g_sin[i] + pass.fx[i];
    if constexpr (kSpatial)
      if (pass.held[i] != 0) ax = std::min<Real>(ax, 0);  // the wall takes the downslope push
    if (overcomes(ax, pass.fy[i], resistance)) overcome.push_back(i);
  }
  return {water_sum, runoff, drained};
}

}  // namespace

// One rain-clock step of the water (hydrology.hpp) and the check of every resting particle
// against Eq. 2 under the strength it leaves (strength.hpp): one pass over the particles.
// kSpatial: drains hold the water down, walls hold particles (interventions.hpp); a run without
// them compiles the pass as it always was.
template <class Water, bool kSpatial>
void Simulation::rain_and_check(const Water& water_model, bool raining) {
  const int n = particles_.size();
  const bool water_changes = raining || Water::kDrainsWhenDry;
  const RainPass pass{particles_.water.data(),
                      particles_.pore_pressure_ratio.data(),
                      particles_.dry_mass.data(),
                      particles_.fx.data(),
                      particles_.fy.data(),
                      particles_.status.data(),
                      factor_.data(),
                      cohesion_.data(),
                      g_sin_.data(),
                      g_cos_.data(),
                      drain_level_.data(),
                      held_.data(),
                      strength_,
                      params_.water_capacity,
                      params_.saturated_pore_pressure_ratio,
                      rain_key_,
                      static_cast<std::uint64_t>(rain_steps_) << 32,
                      raining,
                      water_changes};
  if (raining) ++rain_steps_;
  if (water_changes) summary_valid_ = false;  // masses change
  changed_.clear();
  // Blocks of particles by id, one task each: a block's water and runoff are summed in id
  // order, the blocks' sums in block order, and those the check finds overcome (Eq. 2) are
  // triggered afterwards in id order; a trigger changes nothing another particle's check reads.
  const int blocks = (n + kMoverBlock - 1) / kMoverBlock;
  rain_blocks_.resize(static_cast<std::size_t>(blocks));
  const auto block = [&](int b) {
    RainBlock& out = rain_blocks_[static_cast<std::size_t>(b)];
    out.overcome.clear();
    const RainSums sums = rain_block<Water, kSpatial>(
        pass, water_model, b * kMoverBlock, std::min(n, (b + 1) * kMoverBlock), out.overcome);
    out.water_sum = sums.water;
    out.runoff = sums.runoff;
    out.drained = sums.drained;
  };
  if (workers_ && blocks > 1) workers_->run(blocks, block);
  else
    for (int b = 0; b < blocks; ++b) block(b);
  Real water_sum = 0, runoff = 0;
  [[maybe_unused]] Real drained = 0;
  for (const RainBlock& b : rain_blocks_) {
    const bool first = &b == &rain_blocks_.front();
    water_sum = first ? b.water_sum : water_sum + b.water_sum;
    runoff = first ? b.runoff : runoff + b.runoff;
    drained = first ? b.drained : drained + b.drained;
    for (const int i : b.overcome) try_trigger(i);
  }
  // Water that overflows a double (compounding multiplicative rain, an extreme frame) ends the
  // run here, before any output holds an inf; validate() bounds a step's intake, not its sum.
  if (!std::isfinite(water_sum) || !std::isfinite(observables_.runoff + runoff)) {
    failed_ = true;
    std::ostringstream m;
    m << "the water on the slope overflowed at rain time " << observables_.rain_time
      << " (total " << water_sum << ", runoff " << observables_.runoff + runoff
      << "): rain_intensity " << params_.rain_intensity << " and rain_rate " << params_.rain_rate
      << " compound beyond a double; lower them";
    throw NumericalError(m.str());
  }
  total_water_ = water_sum;
  observables_.runoff += runoff;
  if constexpr (kSpatial) interventions_.drained_water += drained;
  if (!changed_.empty()) update_status();
  // The movers' masses and pore pressures changed (those that triggered just now have theirs
  // already); outside the loop above, which the quiet steps run alone.
  if (water_changes)
    for (const int i : movers_) refresh_mover(i);
}

void Simulation::step(const BetweenSubsteps& between_substeps) {
  if (failed_) throw NumericalError("the simulation failed earlier; restart it");
  // Dropped at the step's end (or its failure), not its start: a viewer between sub-steps
  // reads the last whole step's, as it reads the observables.
  struct DropSlopeState {
    bool& valid;
    ~DropSlopeState() { valid = false; }
  } drop_slope_state{slope_state_valid_};
  if (!forces_valid_) rebuild_forces();
  const bool anything_moving = !movers_.empty();
  // Sec. 3.1: with time-scale separation, sliding is instantaneous on the rain clock.
  const bool rain_acts = !(params_.time_scale_separation && anything_moving);
  observables_.substeps = 0;
  observables_.rain_intensity = rain_acts ? params_.rain_intensity : 0;
  closest2_ = std::numeric_limits<Real>::infinity();
  if (rain_acts) {
    // Clocks from step counts, so t = 3000 is 300000 steps of 0.01 exactly, without drift.
    ++rain_clock_steps_;
    observables_.rain_time = static_cast<Real>(rain_clock_steps_) * params_.dt;
    observables_.wetting += params_.dt * (params_.friction_driver == FrictionDriver::kWetting
                                              ? params_.rain_intensity
                                              : 1);
    strength_ = strength_now(params_, observables_.wetting);  // all else derive() sets is unchanged
    slope_changed();  // strength and water (rain_and_check) change everywhere
  }
  // Water and strength changed: every resting particle is checked (Eq. 2). A quiet step's
  // triggers happen at its end, where the rain clock already is.
  elapsed_in_step_ = anything_moving ? 0 : params_.dt;
  if (rain_acts) {
    const bool raining = params_.rain_intensity > 0;
    with_water_model(params_, raining, [&](const auto& water) {
      using Water = std::decay_t<decltype(water)>;
      if (spatial_) rain_and_check<Water, true>(water, raining);
      else rain_and_check<Water, false>(water, raining);
    });
  }
  elapsed_in_step_ = 0;
  if (anything_moving) integrate(params_.dt, between_substeps);
  ++observables_.step;
  observables_.dynamics_time = static_cast<Real>(observables_.step) * params_.dt;
  finish_step();
}

// Largest sub-step such that no moving particle travels more than max_displacement * sigma,
// |v| h + |a| h^2 / 2 <= d, and a contact at 2r is resolved (contact_substep_).
Real Simulation::substep_limit() {
  // With the largest speed and acceleration of any mover the bound is conservative for all.
  // The last second half kick already read it off, unless something changed since.
  const MotionBound bound =
      summary_valid_ ? summary_.bound : motion_bound(motion_arrays(), mover_set(), workers_.get());
  const Real max_v2 = bound.max_speed2, max_a2 = bound.max_acceleration2;
  const Real d = params_.max_displacement * sigma_;
  const Real speed = std::sqrt(max_v2), accel = std::sqrt(max_a2);
  if (speed == 0 && accel == 0) return contact_substep_;
  return std::min(contact_substep_, 2 * d / (speed + std::sqrt(speed * speed + 2 * accel * d)));
}

void Simulation::integrate(Real duration, const BetweenSubsteps& between_substeps) {
  Real remaining = duration;
  const Real tolerance = duration * 1e-12;
  int substeps = 0;
  elapsed_in_step_ = 0;
  while (remaining > tolerance && !movers_.empty()) {
    const Real limit = substep_limit();
    if (!(limit > 0)) {
      failed_ = true;
      throw NumericalError("non-finite motion at dynamics time " +
                           std::to_string(observables_.dynamics_time) +
                           ": a force or velocity became NaN or infinite (lower dt or epsilon)");
    }
    // Equal sub-steps for what remains, so the step ends exactly on the output grid.
    const Real pieces = std::max<Real>(1, std::ceil(remaining / limit - 1e-9));
    const Real h = remaining / pieces;
    if (++substeps > params_.max_substeps) {
      failed_ = true;
      std::ostringstream m;
      m << "step at dynamics time " << observables_.dynamics_time << " needs more than "
        << params_.max_substeps << " sub-steps (sub-step " << h
        << "): particles move too fast for dt; lower dt or epsilon, or raise max_substeps";
      throw NumericalError(m.str());
    }
    // Velocity Verlet, Eqs. 13-14, with dynamic friction inside each half kick.
    kick_and_drift(h);
    const bool forces_in_cells = compute_forces();
    const BlockStart fetch_forces = [&](int first, int count) {
      cells_.scatter_forces(particles_, first, first + count);
    };
    summary_ = half_kick_and_summarise(motion_arrays(), mover_set(), strength_.dynamic_friction,
                                       h / 2, velocity_threshold2(), workers_.get(),
                                       forces_in_cells ? fetch_forces : BlockStart{});
    summary_valid_ = true;
    if (spatial_ && !walls_.empty()) hold_at_walls();
    elapsed_in_step_ += h;
    update_status();
    remaining -= h;
    if (between_substeps && remaining > tolerance && !movers_.empty()) between_substeps(*this);
  }
  if (movers_.empty()) {
    rest_.restore(particles_);
    // Their forces were put back (equal to the last ones but for the order of the sums): each is
    // due a look at Eq. 2 as after any change.
    changed_.clear();
    if (rest_.restored_all()) {
      for (int i = 0; i < particles_.size(); ++i)
        if (particles_.status[i] == ParticleStatus::kResting) try_trigger(i);
    } else {
      for (const int i : rest_.restored())
        if (particles_.status[i] == ParticleStatus::kResting) try_trigger(i);
    }
    if (!changed_.empty()) update_status();
  }
  observables_.substeps = substeps;
  elapsed_in_step_ = 0;
}

MotionArrays Simulation::motion_arrays() {
  Particles& p = particles_;
  return {p.x.data(),        p.y.data(),         p.vx.data(),
          p.vy.data(),       p.fx.data(),        p.fy.data(),
          total_mass_.data(), inverse_mass_.data(), g_sin_.data(),
          g_cos_.data(),     mover_friction_factor_.data(), box_x_lo_.data(),
          box_x_hi_.data(),  box_y_lo_.data(),   box_y_hi_.data()};
}

// When everyone on the slope moves the passes run over all ids, in SIMD.
MoverSet Simulation::mover_set() const {
  const int n = particles_.size();
  const int count = static_cast<int>(movers_.size());
  return {count == n ? nullptr : movers_.data(), count};
}

// Eqs. 10-13: the half kick and the move, then a closer look at those that left the domain,
// their surface cell or the toe's side, and at every mover while the linked cells are kept.
void Simulation::kick_and_drift(Real h) {
  if (bulk_motion()) grid_stale_ = true;
  look_.resize(static_cast<std::size_t>(particles_.size()) + 4);  // + lanes of the compaction
  // Without the linked cells to keep or interventions to meet, a look touches only the particle
  // itself (and its slope block's mark), so each block's task takes its own, and only those
  // leaving the slope come back for the serial part.
  const bool looks_in_blocks = grid_stale_ && !spatial_;
  const BlockLooks only_leavers = [&](int* looks, int count) {
    int leaving = 0;
    for (int k = 0; k < count; ++k) {
      const int i = looks[k];
      if (!keep_inside(params_, particles_.x[i], particles_.y[i], particles_.vx[i],
                       particles_.vy[i]))
        looks[leaving++] = i;
      else
        refresh_local_if_moved(i);
    }
    return leaving;
  };
  const int looks = engine::kick_and_drift(
      motion_arrays(), mover_set(), strength_.dynamic_friction, h / 2, h, params_.slope_length,
      params_.slope_width, !grid_stale_, look_.data(), workers_.get(),
      looks_in_blocks ? only_leavers : BlockLooks{});
  bool someone_left = false;
  for (int k = 0; k < looks; ++k) {
    const int i = look_[k];
    if (looks_in_blocks) leave(i);
    else apply_boundaries(i);
    someone_left = someone_left || particles_.status[i] == ParticleStatus::kLeft;
  }
  if (someone_left)
    std::erase_if(movers_, [&](int i) { return particles_.status[i] == ParticleStatus::kLeft; });
}

void Simulation::leave(int i) {
  summary_valid_ = false;
  slope_changed_at(i);
  particles_.status[i] = ParticleStatus::kLeft;
  total_water_ -= particles_.water[i];
  particles_.vx[i] = particles_.vy[i] = 0;
  particles_.fx[i] = particles_.fy[i] = 0;
  if (!grid_stale_) grid_.remove(i);
  ++left_count_;
  catalog_.record_leave(i, particles_);
}

void Simulation::apply_boundaries(int i) {
  Real& x = particles_.x[i];
  Real& y = particles_.y[i];
  if (spatial_ && !walls_.empty())
    interventions_.wall_impulse += stop_at_walls(walls_, box_x_lo_[i], box_x_hi_[i], x, y,
                                                 particles_.vx[i], total_mass_[i]);
  if (!keep_inside(params_, x, y, particles_.vx[i], particles_.vy[i])) return leave(i);
  if (!grid_stale_) grid_.move(i, x, y);
  refresh_local_if_moved(i);
  if (spatial_ && asset_[i] >= 0) note_hit(i);
}

// After the forces at the new positions: moving particles slower than the threshold stop where
// static friction + cohesion hold them again; resting ones whose force changed (touched by a
// mover now, put back to their rest force, or all of them after the full pair loop) may trigger
// (Eq. 2). Then the rest forces around every particle that changed status are renewed.
void Simulation::update_status() {
  const Real v2_threshold = velocity_threshold2();
  // Triggers found by rain_and_check are already in changed_.
  const std::size_t already = changed_.size();
  // The summary of the kick just made says whether anyone is slow enough to stop.
  const bool maybe_slow = !summary_valid_ || summary_.slow > 0;
  if (already == 0) {
    Real* vx = particles_.vx.data();
    Real* vy = particles_.vy.data();
    if (maybe_slow) {
      for_each_mover(movers_, particles_.size(), [&](int i) {
        if (vx[i] * vx[i] + vy[i] * vy[i] >= v2_threshold) return;
        if (overcomes_resistance(i)) return;  // Eq. 2: still overcomes it, keeps moving
        particles_.status[i] = ParticleStatus::kResting;
        vx[i] = vy[i] = 0;
        changed_.push_back(i);
      });
    }
    const auto check = [&](int i) {
      if (particles_.status[i] == ParticleStatus::kResting) try_trigger(i);
    };
    if (rest_.all_perturbed() || rest_.restored_all()) {
      const bool anyone_resting =
          static_cast<std::size_t>(particles_.size() - left_count_) > movers_.size();
      if (anyone_resting)
        for (int i = 0; i < particles_.size(); ++i) check(i);
    } else {
      const std::vector<int>& perturbed = rest_.perturbed();
      for (std::size_t k = 0; k < perturbed.size(); ++k) check(perturbed[k]);
      for (const int i : rest_.restored()) check(i);
    }
  }
  if (changed_.empty()) return;
  summary_valid_ = false;
  // Movers: drop the stopped, add the triggered, keep ascending order.
  std::erase_if(movers_, [&](int i) { return particles_.status[i] != ParticleStatus::kMoving; });
  for (int i : changed_)
    if (particles_.status[i] == ParticleStatus::kMoving) movers_.push_back(i);
  std::sort(movers_.begin(), movers_.end());
  // Rest forces: a particle that changed status adds to or leaves its resting neighbours'.
  ensure_grid();
  rest_.renew_around(changed_, grid_, particles_, potential_);
  changed_.clear();
}

void Simulation::finish_step() {
  Observables& o = observables_;
  const int n = particles_.size();
  Real kinetic = 0, speed_sum = 0;
  if (summary_valid_) {  // read off by the last half kick, with the same sums in the same order
    kinetic = summary_.kinetic_energy;
    speed_sum = summary_.speed_sum;
  } else {
    const Real* vx = particles_.vx.data();
    const Real* vy = particles_.vy.data();
    const Real* dry = particles_.dry_mass.data();
    const Real* water = particles_.water.data();
    const bool everyone = static_cast<int>(movers_.size()) == n;
    const int* ids = movers_.data();
    const auto id = [&](int k) { return everyone ? k : ids[k]; };
    const int count = static_cast<int>(movers_.size());
    kinetic = blocked_sum(count, [&](int k) {
      const int i = id(k);
      return 0.5 * (dry[i] + water[i]) * (vx[i] * vx[i] + vy[i] * vy[i]);
    });
    speed_sum = blocked_sum(count, [&](int k) {
      const int i = id(k);
      return std::sqrt(vx[i] * vx[i] + vy[i] * vy[i]);
    });
  }
  o.on_slope = n - left_count_;
  if (!std::isfinite(kinetic)) {
    failed_ = true;
    throw NumericalError("kinetic energy became non-finite at dynamics time " +
                         std::to_string(o.dynamics_time));
  }
  const int moving = static_cast<int>(movers_.size());
  o.kinetic_energy = kinetic;
  o.moving = moving;
  o.left = left_count_;
  o.mean_speed_moving = moving > 0 ? speed_sum / moving : 0;
  o.total_water = total_water_;
  o.closest_approach = std::sqrt(closest2_);
  o.events = static_cast<std::int64_t>(catalog_.events().size());
  o.removed = interventions_.removed;
  catalog_.end_step(kinetic, params_.dt, moving, o.dynamics_time);
}

void Simulation::apply(const Command& command) {
  summary_valid_ = false;
  slope_state_valid_ = false;
  slope_changed();
  if (const auto* set = std::get_if<SetParam>(&command)) {
    const ParamInfo* info = find_param(set->name);
    if (!info) throw std::invalid_argument(unknown_param_message(set->name));
    if (!info->runtime)
      throw std::invalid_argument("parameter " + set->name +
                                  " cannot change during a run (set it before the start)");
    Params next = params_;
    set_param(next, set->name, set->value);
    validate(next);
    params_ = next;
    derive();
    for (int i = 0; i < particles_.size(); ++i) refresh_local(i);
    forces_valid_ = false;  // epsilon may have changed: rest forces are renewed at the next step
  } else if (const auto* rain = std::get_if<SetRainIntensity>(&command)) {
    apply(SetParam{"rain_intensity", rain->intensity});
  } else if (const auto* paint = std::get_if<PaintSurface>(&command)) {
    auto& field =
        paint->field == SurfaceField::kCohesion ? surface_.cohesion : surface_.friction_factor;
    const char* name = paint->field == SurfaceField::kCohesion ? "cohesion" : "friction_factor";
    if (paint->values.rows() != field.rows() || paint->values.cols() != field.cols()) {
      std::ostringstream m;
      m << "painting " << name << ": expected " << field.rows() << " x " << field.cols()
        << " values, got " << paint->values.rows() << " x " << paint->values.cols();
      throw std::invalid_argument(m.str());
    }
    if (!paint->values.isFinite().all() || !(paint->values >= 0).all())
      throw std::invalid_argument(std::string("painting ") + name +
                                  ": every value must be finite and >= 0");
    field = paint->values;
    for (int i = 0; i < particles_.size(); ++i) refresh_local(i);
  } else if (const auto* iv = std::get_if<Intervene>(&command)) {
    intervene(*iv);
  } else if (std::holds_alternative<UndoIntervention>(command)) {
    undo_intervention();
  } else {
    place_asset(std::get<PlaceAsset>(command));
  }
}

}  // namespace rainslide::engine
