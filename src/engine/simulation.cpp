// One step of the model: rain (Eq. 5), lubrication (Eq. 9), forces (Eqs. 3-7), the Mohr-Coulomb
// trigger (Eqs. 1, 2, 8), dynamic friction (Eqs. 10-12) and velocity Verlet (Eqs. 13-14).
#include "engine/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "engine/analytic.hpp"
#include "engine/motion.hpp"

namespace rainslide::engine {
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
  initialise();
}

Simulation::Simulation(const Params& params, const Particles& initial)
    : params_(params), particles_(initial) {
  validate(params_);
  const int n = particles_.size();
  for (const RealArray* a : {&particles_.y, &particles_.vx, &particles_.vy, &particles_.fx,
                             &particles_.fy, &particles_.dry_mass, &particles_.water}) {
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
    if (!(particles_.dry_mass[i] > 0) || !(particles_.water[i] >= 0) ||
        !std::isfinite(particles_.vx[i]) || !std::isfinite(particles_.vy[i]))
      throw std::invalid_argument("initial particle " + std::to_string(i) +
                                  ": mass must be > 0, water >= 0 and velocity finite");
  }
  initialise();
}

void Simulation::initialise() {
  derive();
  surface_ = make_surface(params_, params_.seed);
  rain_key_ = Rng(params_.seed, kRainStream).next();
  const int n = particles_.size();
  for (RealArray* a : {&factor_, &cohesion_, &g_sin_, &g_cos_, &rest_fx_, &rest_fy_})
    a->setZero(n);
  for (RealArray* a : {&box_x_lo_, &box_x_hi_, &box_y_lo_, &box_y_hi_, &total_mass_,
                       &inverse_mass_})
    a->setZero(n);
  perturbed_flag_.assign(static_cast<std::size_t>(n), 0);
  movers_.clear();
  left_count_ = 0;
  for (int i = 0; i < n; ++i) {
    refresh_local(i);
    refresh_mass(i);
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
  derived_.sigma = effective_sigma(params_);
  derived_.g_sin = params_.gravity * std::sin(alpha);
  derived_.g_cos = params_.gravity * std::cos(alpha);
  const Real wetting = observables_.wetting;
  derived_.static_friction = lubricated_friction(
      params_.static_friction_dry, params_.static_friction_wet, params_.lubrication_rate, wetting);
  derived_.dynamic_friction = lubricated_friction(
      params_.dynamic_friction_dry, params_.dynamic_friction_wet, params_.lubrication_rate, wetting);
  potential_ = {params_.potential, params_.epsilon, derived_.sigma, params_.cutoff,
                params_.shift_potential};
}

// What the surface and the slope give under particle i: beyond the toe the ground is flat.
// Also records the box around i within which all of that stays the same (its surface cell,
// cut at the toe), so a move inside it needs no look-up.
void Simulation::refresh_local(int i) {
  const Real x = particles_.x[i], y = particles_.y[i];
  const int cx = surface_.cell_x(x), cy = surface_.cell_y(y);
  const Real factor = surface_.friction_factor(cx, cy);
  if (factor != factor_[i]) mean_friction_factor_ = -1;  // the mean over the slope moved
  factor_[i] = factor;
  cohesion_[i] = surface_.cohesion(cx, cy);
  const bool flat = params_.toe >= 0 && x > params_.toe;
  g_sin_[i] = flat ? 0 : derived_.g_sin;
  g_cos_[i] = flat ? params_.gravity : derived_.g_cos;
  Real lo = cx * surface_.cell, hi = (cx + 1) * surface_.cell;
  if (params_.toe >= 0 && params_.toe >= lo && params_.toe < hi) {
    if (flat) lo = std::nextafter(params_.toe, hi);  // flat means x > toe
    else hi = std::nextafter(params_.toe, hi);       // sloped means x <= toe
  }
  box_x_lo_[i] = lo;
  box_x_hi_[i] = hi;
  box_y_lo_[i] = cy * surface_.cell;
  box_y_hi_[i] = (cy + 1) * surface_.cell;
}

// After a move: look up again only when the particle left its box.
void Simulation::refresh_local_if_moved(int i) {
  const Real x = particles_.x[i], y = particles_.y[i];
  if (x < box_x_lo_[i] || x >= box_x_hi_[i] || y < box_y_lo_[i] || y >= box_y_hi_[i])
    refresh_local(i);
}

void Simulation::refresh_mass(int i) {
  total_mass_[i] = particles_.dry_mass[i] + particles_.water[i];
  inverse_mass_[i] = 1.0 / total_mass_[i];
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
    if (particles_.status[i] == ParticleStatus::kResting) recompute_rest_force(i);
  all_perturbed_ = true;
  compute_forces_sparse();
  if (movers_.empty()) restore_perturbed();
  forces_valid_ = true;
}

void Simulation::recompute_rest_force(int i) {
  Real fx = 0, fy = 0;
  grid_.for_each_neighbour(i, particles_.x[i], particles_.y[i], particles_.x, particles_.y,
                           [&](int j, Real dx, Real dy, Real r2) {
                             if (particles_.status[j] != ParticleStatus::kResting) return;
                             const Real f = potential_.force_over_r(r2);
                             fx -= f * dx;
                             fy -= f * dy;
                           });
  rest_fx_[i] = fx;
  rest_fy_[i] = fy;
}

void Simulation::mark_perturbed(int i) {
  if (perturbed_flag_[i]) return;
  perturbed_flag_[i] = 1;
  perturbed_.push_back(i);
}

// Resting particles go back to their rest force (invariant: unperturbed => force = rest force).
void Simulation::restore_perturbed() {
  if (all_perturbed_) {
    for (int i = 0; i < particles_.size(); ++i) {
      if (particles_.status[i] != ParticleStatus::kResting) continue;
      particles_.fx[i] = rest_fx_[i];
      particles_.fy[i] = rest_fy_[i];
    }
    all_perturbed_ = false;
  } else {
    for (int i : perturbed_) {
      if (particles_.status[i] != ParticleStatus::kResting) continue;
      particles_.fx[i] = rest_fx_[i];
      particles_.fy[i] = rest_fy_[i];
    }
  }
  for (int i : perturbed_) perturbed_flag_[i] = 0;
  perturbed_.clear();
}

// Forces at the current positions, Eqs. 6-7, for pairs that involve a moving particle.
void Simulation::compute_forces_sparse() {
  ensure_grid();
  restore_perturbed();
  for (int i : movers_) particles_.fx[i] = particles_.fy[i] = 0;
  for (int i : movers_) {
    Real fx = 0, fy = 0;
    grid_.for_each_neighbour(i, particles_.x[i], particles_.y[i], particles_.x, particles_.y,
                             [&](int j, Real dx, Real dy, Real r2) {
                               const bool resting = particles_.status[j] == ParticleStatus::kResting;
                               if (!resting && j < i) return;  // that pair was done from j
                               const Real f = potential_.force_over_r(r2);
                               fx -= f * dx;
                               fy -= f * dy;
                               particles_.fx[j] += f * dx;
                               particles_.fy[j] += f * dy;
                               if (resting) mark_perturbed(j);
                             });
    particles_.fx[i] += fx;
    particles_.fy[i] += fy;
  }
}

bool Simulation::bulk_motion() const {
  return movers_.size() * 8 > static_cast<std::size_t>(particles_.size() - left_count_);
}

void Simulation::compute_forces() {
  // Many movers: one half-shell pass over all pairs beats neighbourhood queries.
  if (bulk_motion()) {
    cells_.compute_forces(particles_, potential_, domain(), false);
    for (int i : perturbed_) perturbed_flag_[i] = 0;
    perturbed_.clear();
    all_perturbed_ = true;
  } else {
    compute_forces_sparse();
  }
}

Real Simulation::static_friction() const { return derived_.static_friction; }
Real Simulation::dynamic_friction() const { return derived_.dynamic_friction; }
Real Simulation::static_friction_at(int i) const { return derived_.static_friction * factor_[i]; }
Real Simulation::dynamic_friction_at(int i) const { return derived_.dynamic_friction * factor_[i]; }
Real Simulation::cohesion_at(int i) const { return cohesion_[i]; }

// Eq. 8 plus cohesion: F^(s) + c' = mu_s (m + w) g cos(alpha) + c'.
Real Simulation::static_threshold(int i, Real total_mass) const {
  return derived_.static_friction * factor_[i] * total_mass * g_cos_[i] + cohesion_[i];
}

// |F^(a)|^2 with F^(a) = F^(g) + F^(i) (Eqs. 3, 4).
Real Simulation::active_force_squared(int i, Real total_mass) const {
  const Real ax = total_mass * g_sin_[i] + particles_.fx[i];
  const Real ay = particles_.fy[i];
  return ax * ax + ay * ay;
}

Real Simulation::factor_of_safety(int i) const {
  if (particles_.status[i] == ParticleStatus::kLeft) return std::numeric_limits<Real>::quiet_NaN();
  const Real total_mass = particles_.dry_mass[i] + particles_.water[i];
  const Real active = std::sqrt(active_force_squared(i, total_mass));
  if (active == 0) return std::numeric_limits<Real>::infinity();
  return static_threshold(i, total_mass) / active;
}

void Simulation::record_trigger(int i) {
  if (events_.empty() || !events_.back().ongoing()) {
    EventRecord e;
    e.id = static_cast<std::int64_t>(events_.size());
    e.trigger_time = observables_.rain_time;
    e.start_dynamics_time = observables_.dynamics_time + elapsed_in_step_;
    e.first_particle = i;
    e.first_x = particles_.x[i];
    e.first_y = particles_.y[i];
    events_.push_back(e);
  }
  EventRecord& event = events_.back();
  if (particles_.last_event[i] != event.id) {
    particles_.last_event[i] = event.id;
    ++event.particles;
  }
  triggers_.push_back({observables_.rain_time, observables_.dynamics_time + elapsed_in_step_, i,
                       event.id, particles_.x[i], particles_.y[i]});
  ++observables_.triggered;
}

// Eq. 2: a resting particle starts to move when |F^(a)| > F^(s) + c'.
bool Simulation::try_trigger(int i) {
  const Real total_mass = particles_.dry_mass[i] + particles_.water[i];
  const Real threshold = static_threshold(i, total_mass);
  if (active_force_squared(i, total_mass) <= threshold * threshold) return false;
  particles_.status[i] = ParticleStatus::kMoving;
  refresh_mass(i);
  changed_.push_back(i);
  record_trigger(i);
  return true;
}

void Simulation::rain_and_check(bool rain, bool check) {
  const int n = particles_.size();
  const Real intensity = params_.rain_intensity;
  rain = rain && intensity > 0;
  // Eq. 5 with a random intake per particle and step, sigma_i = I u (docs/model.md).
  const bool multiplicative = params_.rain_mode == RainMode::kMultiplicative;
  const Real scale =
      intensity * params_.dt * (multiplicative ? params_.rain_rate : params_.rain_mass_rate);
  const Real mu_s = derived_.static_friction;
  Real* water = particles_.water.data();
  const Real* dry = particles_.dry_mass.data();
  const Real* fx = particles_.fx.data();
  const Real* fy = particles_.fy.data();
  const ParticleStatus* status = particles_.status.data();
  const Real* factor = factor_.data();
  const Real* cohesion = cohesion_.data();
  const Real* g_sin = g_sin_.data();
  const Real* g_cos = g_cos_.data();
  const std::uint64_t counter0 = static_cast<std::uint64_t>(rain_steps_) << 32;
  if (rain) {
    ++rain_steps_;
    summary_valid_ = false;  // masses change
  }
  changed_.clear();
  Real water_sum = 0;
  for (int i = 0; i < n; ++i) {
    if (status[i] == ParticleStatus::kLeft) continue;
    if (rain) {
      const Real u = counter_uniform(rain_key_, counter0 + static_cast<std::uint64_t>(i));
      water[i] += (multiplicative ? dry[i] + water[i] : Real{1}) * scale * u;
    }
    water_sum += water[i];
    if (!check || status[i] != ParticleStatus::kResting) continue;
    // try_trigger inlined for the quiet steps, which dominate a run.
    const Real total_mass = dry[i] + water[i];
    const Real threshold = mu_s * factor[i] * total_mass * g_cos[i] + cohesion[i];
    const Real ax = total_mass * g_sin[i] + fx[i];
    if (ax * ax + fy[i] * fy[i] > threshold * threshold) try_trigger(i);
  }
  total_water_ = water_sum;
  if (!changed_.empty()) update_status(false);
  // The movers' masses changed (those that triggered just now have theirs already); outside
  // the loop above, which the quiet steps run alone.
  if (rain)
    for (const int i : movers_) refresh_mass(i);
}

void Simulation::step() {
  if (failed_) throw NumericalError("the simulation failed earlier; restart it");
  if (!forces_valid_) rebuild_forces();
  const bool anything_moving = !movers_.empty();
  // Sec. 3.1: with time-scale separation, sliding is instantaneous on the rain clock.
  const bool rain_acts = !(params_.time_scale_separation && anything_moving);
  observables_.substeps = 0;
  observables_.rain_intensity = rain_acts ? params_.rain_intensity : 0;
  if (rain_acts) {
    // Clocks from step counts, so t = 3000 is 300000 steps of 0.01 exactly, without drift.
    ++rain_clock_steps_;
    observables_.rain_time = static_cast<Real>(rain_clock_steps_) * params_.dt;
    observables_.wetting += params_.dt * (params_.lubrication == Lubrication::kRainDriven
                                              ? params_.rain_intensity
                                              : 1);
    derive();
  }
  // Masses and friction changed if it rained: every resting particle is checked (Eq. 2).
  // A quiet step's triggers happen at its end, where the rain clock already is.
  elapsed_in_step_ = anything_moving ? 0 : params_.dt;
  if (rain_acts) rain_and_check(true, true);
  elapsed_in_step_ = 0;
  if (anything_moving) integrate(params_.dt);
  ++observables_.step;
  observables_.dynamics_time = static_cast<Real>(observables_.step) * params_.dt;
  finish_step();
}

// Largest sub-step such that no moving particle travels more than max_displacement * sigma:
// |v| h + |a| h^2 / 2 <= d.
Real Simulation::substep_limit() {
  // With the largest speed and acceleration of any mover the bound is conservative for all.
  // The last second half kick already read it off, unless something changed since.
  const MotionBound bound =
      summary_valid_ ? summary_.bound : motion_bound(motion_arrays(), mover_set());
  const Real max_v2 = bound.max_speed2, max_a2 = bound.max_acceleration2;
  const Real d = params_.max_displacement * derived_.sigma;
  const Real speed = std::sqrt(max_v2), accel = std::sqrt(max_a2);
  if (speed == 0 && accel == 0) return std::numeric_limits<Real>::infinity();
  return 2 * d / (speed + std::sqrt(speed * speed + 2 * accel * d));
}

void Simulation::integrate(Real duration) {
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
    compute_forces();
    summary_ = half_kick_and_summarise(motion_arrays(), mover_set(), derived_.dynamic_friction,
                                       h / 2, velocity_threshold2());
    summary_valid_ = true;
    elapsed_in_step_ += h;
    update_status(all_perturbed_);
    remaining -= h;
  }
  if (movers_.empty()) restore_perturbed();
  observables_.substeps = substeps;
  elapsed_in_step_ = 0;
}

MotionArrays Simulation::motion_arrays() {
  Particles& p = particles_;
  return {p.x.data(),        p.y.data(),        p.vx.data(),        p.vy.data(),
          p.fx.data(),       p.fy.data(),       total_mass_.data(), inverse_mass_.data(),
          g_sin_.data(),     g_cos_.data(),     factor_.data(),     box_x_lo_.data(),
          box_x_hi_.data(),  box_y_lo_.data(),  box_y_hi_.data()};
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
  const int looks = engine::kick_and_drift(motion_arrays(), mover_set(), derived_.dynamic_friction,
                                           h / 2, h, params_.slope_length, params_.slope_width,
                                           !grid_stale_, look_.data());
  bool someone_left = false;
  for (int k = 0; k < looks; ++k) {
    const int i = look_[k];
    apply_boundaries(i);
    someone_left = someone_left || particles_.status[i] == ParticleStatus::kLeft;
  }
  if (someone_left)
    std::erase_if(movers_, [&](int i) { return particles_.status[i] == ParticleStatus::kLeft; });
}

void Simulation::leave(int i) {
  summary_valid_ = false;
  particles_.status[i] = ParticleStatus::kLeft;
  total_water_ -= particles_.water[i];
  mean_friction_factor_ = -1;
  particles_.vx[i] = particles_.vy[i] = 0;
  particles_.fx[i] = particles_.fy[i] = 0;
  if (!grid_stale_) grid_.remove(i);
  ++left_count_;
  if (!events_.empty() && events_.back().ongoing() && particles_.last_event[i] == events_.back().id)
    ++events_.back().left;
}

void Simulation::apply_boundaries(int i) {
  Real& x = particles_.x[i];
  Real& y = particles_.y[i];
  const Real length = params_.slope_length, width = params_.slope_width;
  if (params_.downslope == DownslopeBoundary::kPeriodic) {
    if (x < 0) x += length;
    if (x >= length) x -= length;
  } else {
    if (x < 0) {  // the upper edge is a wall
      x = -x;
      particles_.vx[i] = -particles_.vx[i];
    }
    if (x >= length) return leave(i);  // runout: crossed the lower edge
  }
  switch (params_.lateral) {
    case LateralBoundary::kOpen:
      if (y < 0 || y >= width) return leave(i);
      break;
    case LateralBoundary::kWall:
      if (y < 0) {
        y = -y;
        particles_.vy[i] = -particles_.vy[i];
      }
      if (y >= width) {
        y = std::min(2 * width - y, std::nextafter(width, 0.0));
        particles_.vy[i] = -particles_.vy[i];
      }
      break;
    case LateralBoundary::kPeriodic:
      if (y < 0) y += width;
      if (y >= width) y -= width;
      break;
  }
  if (!grid_stale_) grid_.move(i, x, y);
  refresh_local_if_moved(i);
}

// After the forces at the new positions: moving particles slower than the threshold stop where
// static friction + cohesion hold them again; resting ones whose force changed may trigger
// (Eq. 2). Then the rest forces around every particle that changed status are renewed.
void Simulation::update_status(bool all_resting) {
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
        const Real total_mass = particles_.dry_mass[i] + particles_.water[i];
        const Real threshold = static_threshold(i, total_mass);
        if (active_force_squared(i, total_mass) > threshold * threshold) return;
        particles_.status[i] = ParticleStatus::kResting;
        vx[i] = vy[i] = 0;
        changed_.push_back(i);
      });
    }
    const bool anyone_resting =
        static_cast<std::size_t>(particles_.size() - left_count_) > movers_.size();
    if (all_resting && anyone_resting) {
      for (int i = 0; i < particles_.size(); ++i)
        if (particles_.status[i] == ParticleStatus::kResting) try_trigger(i);
    } else if (!all_resting) {
      for (std::size_t k = 0; k < perturbed_.size(); ++k) {
        const int i = perturbed_[k];
        if (particles_.status[i] == ParticleStatus::kResting) try_trigger(i);
      }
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
  std::vector<int> dirty;
  for (int p : changed_) {
    if (particles_.status[p] == ParticleStatus::kResting) dirty.push_back(p);
    grid_.for_each_neighbour(p, particles_.x[p], particles_.y[p], particles_.x, particles_.y,
                             [&](int j, Real, Real, Real) {
                               if (particles_.status[j] == ParticleStatus::kResting) dirty.push_back(j);
                             });
  }
  std::sort(dirty.begin(), dirty.end());
  dirty.erase(std::unique(dirty.begin(), dirty.end()), dirty.end());
  for (int j : dirty) {
    recompute_rest_force(j);
    if (!all_perturbed_) mark_perturbed(j);
  }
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
    LaneSums kinetic_sums, speed_sums;
    int k = 0;
    for_each_mover(movers_, n, [&](int i) {
      const Real v2 = vx[i] * vx[i] + vy[i] * vy[i];
      kinetic_sums.add(k, 0.5 * (dry[i] + water[i]) * v2);
      speed_sums.add(k++, std::sqrt(v2));
    });
    kinetic = kinetic_sums.total();
    speed_sum = speed_sums.total();
  }
  if (mean_friction_factor_ < 0) {  // a particle changed surface cell or left
    Real factor_sum = 0;
    for (int i = 0; i < n; ++i)
      if (particles_.status[i] != ParticleStatus::kLeft) factor_sum += factor_[i];
    const int on_slope = n - left_count_;
    mean_friction_factor_ = on_slope > 0 ? factor_sum / on_slope : 1;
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
  o.mean_static_friction = derived_.static_friction * mean_friction_factor_;
  o.mean_dynamic_friction = derived_.dynamic_friction * mean_friction_factor_;
  o.events = static_cast<std::int64_t>(events_.size());
  if (!events_.empty() && events_.back().ongoing()) {
    EventRecord& e = events_.back();
    e.peak_kinetic_energy = std::max(e.peak_kinetic_energy, kinetic);
    e.kinetic_energy_integral += kinetic * params_.dt;
    if (moving == 0) {
      e.end_dynamics_time = o.dynamics_time;
      e.duration = e.end_dynamics_time - e.start_dynamics_time;
    }
  }
}

void Simulation::apply(const Command& command) {
  summary_valid_ = false;
  if (const auto* set = std::get_if<SetParam>(&command)) {
    const ParamInfo* info = find_param(set->name);
    if (!info)
      throw std::invalid_argument("unknown parameter '" + set->name + "' (did you mean '" +
                                  nearest_param(set->name) + "'?)");
    if (!info->runtime)
      throw std::invalid_argument("parameter " + set->name +
                                  " cannot change during a run (set it before the start)");
    Params next = params_;
    set_param(next, set->name, set->value);
    validate(next);
    params_ = next;
    derive();
    for (int i = 0; i < particles_.size(); ++i) refresh_local(i);
    mean_friction_factor_ = -1;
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
    mean_friction_factor_ = -1;
  }
}

}  // namespace rainslide::engine
