// One step of the model: rain (Eq. 5), lubrication (Eq. 9), forces (Eqs. 3-7), the Mohr-Coulomb
// trigger (Eqs. 1, 2, 8), dynamic friction (Eqs. 10-12) and velocity Verlet (Eqs. 13-14).
#include "engine/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "engine/analytic.hpp"

namespace rainslide::engine {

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
  rain_rng_ = Rng(params_.seed, kRainStream);
  const int n = particles_.size();
  surface_index_.assign(static_cast<std::size_t>(n), 0);
  moving_count_ = left_count_ = 0;
  for (int i = 0; i < n; ++i) {
    update_surface_index(i);
    if (particles_.status[i] == ParticleStatus::kMoving) ++moving_count_;
    if (particles_.status[i] == ParticleStatus::kLeft) ++left_count_;
  }
  compute_forces();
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
}

PairPotential Simulation::pair_potential() const {
  return {params_.potential, params_.epsilon, derived_.sigma, params_.cutoff,
          params_.shift_potential};
}

Domain Simulation::domain() const {
  return {params_.slope_length, params_.slope_width,
          params_.downslope == DownslopeBoundary::kPeriodic,
          params_.lateral == LateralBoundary::kPeriodic};
}

void Simulation::compute_forces() {
  cells_.compute_forces(particles_, pair_potential(), domain(), false);
  forces_valid_ = true;
}

Real Simulation::potential_energy() const {
  Particles copy = particles_;
  CellList cells;
  return cells.compute_forces(copy, pair_potential(), domain(), true);
}

bool Simulation::in_runout(int i) const {
  return params_.toe >= 0 && particles_.x[i] > params_.toe;
}

void Simulation::update_surface_index(int i) {
  surface_index_[i] =
      surface_.cell_x(particles_.x[i]) * surface_.ny() + surface_.cell_y(particles_.y[i]);
}

Real Simulation::static_friction() const { return derived_.static_friction; }
Real Simulation::dynamic_friction() const { return derived_.dynamic_friction; }

Real Simulation::static_friction_at(int i) const {
  return derived_.static_friction * surface_.friction_factor.data()[surface_index_[i]];
}
Real Simulation::dynamic_friction_at(int i) const {
  return derived_.dynamic_friction * surface_.friction_factor.data()[surface_index_[i]];
}
Real Simulation::cohesion_at(int i) const { return surface_.cohesion.data()[surface_index_[i]]; }

// Eq. 8 plus cohesion: F^(s) + c' = mu_s (m + w) g cos(alpha) + c'.
Real Simulation::static_threshold(int i, Real total_mass) const {
  const Real g_cos = in_runout(i) ? params_.gravity : derived_.g_cos;
  return static_friction_at(i) * total_mass * g_cos + cohesion_at(i);
}

// |F^(a)|^2 with F^(a) = F^(g) + F^(i) (Eqs. 3, 4).
Real Simulation::active_force_squared(int i, Real total_mass) const {
  const Real g_sin = in_runout(i) ? 0 : derived_.g_sin;
  const Real ax = total_mass * g_sin + particles_.fx[i];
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
  triggers_.push_back({observables_.rain_time, observables_.dynamics_time + elapsed_in_step_, i, event.id,
                       particles_.x[i], particles_.y[i]});
  ++observables_.triggered;
}

// Eq. 2: a resting particle starts to move when |F^(a)| > F^(s) + c'.
void Simulation::try_trigger(int i) {
  const Real total_mass = particles_.dry_mass[i] + particles_.water[i];
  const Real threshold = static_threshold(i, total_mass);
  if (active_force_squared(i, total_mass) <= threshold * threshold) return;
  particles_.status[i] = ParticleStatus::kMoving;
  ++moving_count_;
  record_trigger(i);
}

void Simulation::rain_and_check(bool rain, bool check) {
  const int n = particles_.size();
  const Real intensity = params_.rain_intensity;
  rain = rain && intensity > 0;
  // Eq. 5 with a per-particle, per-step random intake sigma_i = I u (docs/model.md).
  const bool multiplicative = params_.rain_mode == RainMode::kMultiplicative;
  const Real scale = intensity * params_.dt *
                     (multiplicative ? params_.rain_rate : params_.rain_mass_rate);
  for (int i = 0; i < n; ++i) {
    const ParticleStatus status = particles_.status[i];
    if (status == ParticleStatus::kLeft) continue;
    if (rain) {
      const Real u = rain_rng_.uniform();
      const Real mass = multiplicative ? particles_.dry_mass[i] + particles_.water[i] : 1;
      particles_.water[i] += mass * scale * u;
    }
    if (check && status == ParticleStatus::kResting) try_trigger(i);
  }
}

void Simulation::step() {
  if (failed_) throw NumericalError("the simulation failed earlier; restart it");
  if (!forces_valid_) compute_forces();
  const bool anything_moving = moving_count_ > 0;
  // Sec. 3.1: with time-scale separation, sliding is instantaneous on the rain clock.
  const bool rain_acts = !(params_.time_scale_separation && anything_moving);
  observables_.substeps = 0;
  observables_.rain_intensity = rain_acts ? params_.rain_intensity : 0;
  if (rain_acts) {
    observables_.rain_time += params_.dt;
    observables_.wetting += params_.dt * (params_.lubrication == Lubrication::kRainDriven
                                              ? params_.rain_intensity
                                              : 1);
    derive();
  }
  if (anything_moving) {
    rain_and_check(rain_acts, false);
    integrate(params_.dt);
  } else {
    // Quiet step: nobody moves, so the interaction forces are still those cached.
    rain_and_check(rain_acts, true);
  }
  observables_.dynamics_time += params_.dt;
  ++observables_.step;
  finish_step();
}

// Largest sub-step such that no moving particle travels more than max_displacement * sigma:
// |v| h + |a| h^2 / 2 <= d.
Real Simulation::substep_limit() const {
  const Real d = params_.max_displacement * derived_.sigma;
  Real limit = std::numeric_limits<Real>::infinity();
  for (int i = 0; i < particles_.size(); ++i) {
    if (particles_.status[i] != ParticleStatus::kMoving) continue;
    const Real total_mass = particles_.dry_mass[i] + particles_.water[i];
    const Real speed = std::hypot(particles_.vx[i], particles_.vy[i]);
    const Real accel = std::sqrt(active_force_squared(i, total_mass)) / total_mass;
    const Real h = 2 * d / (speed + std::sqrt(speed * speed + 2 * accel * d));
    limit = std::min(limit, h);
  }
  return limit;
}

void Simulation::integrate(Real duration) {
  Real remaining = duration;
  const Real tolerance = duration * 1e-12;
  int substeps = 0;
  while (remaining > tolerance && moving_count_ > 0) {
    const Real limit = substep_limit();
    if (!(limit > 0)) {
      failed_ = true;
      throw NumericalError("non-finite motion at t = " + std::to_string(observables_.dynamics_time) +
                           ": a force or velocity became NaN/inf (lower dt or epsilon)");
    }
    // Equal sub-steps for what remains, so the step ends exactly on the output grid.
    const auto pieces = static_cast<Real>(std::ceil(remaining / limit - 1e-9));
    const Real h = remaining / std::max<Real>(1, pieces);
    if (++substeps > params_.max_substeps) {
      failed_ = true;
      std::ostringstream m;
      m << "step at dynamics time " << observables_.dynamics_time << " needs more than "
        << params_.max_substeps << " sub-steps (sub-step " << h
        << "): particles move too fast for dt; lower dt, epsilon or raise max_substeps";
      throw NumericalError(m.str());
    }
    // Velocity Verlet, Eqs. 13-14, with dynamic friction inside each half kick.
    kick(h / 2);
    drift(h);
    compute_forces();
    kick(h / 2);
    elapsed_in_step_ += h;
    update_status();
    remaining -= h;
  }
  observables_.substeps = substeps;
  elapsed_in_step_ = 0;
  mean_friction_factor_ = -1;  // positions changed: refresh in finish_step
}

// Half kick v += (F^(a)/M - mu_d g cos(alpha) v_hat) h/2 (Eqs. 10-12); friction stops the
// particle rather than reversing it.
void Simulation::kick(Real half_step) {
  for (int i = 0; i < particles_.size(); ++i) {
    if (particles_.status[i] != ParticleStatus::kMoving) continue;
    const Real total_mass = particles_.dry_mass[i] + particles_.water[i];
    const bool flat = in_runout(i);
    const Real g_sin = flat ? 0 : derived_.g_sin;
    const Real g_cos = flat ? params_.gravity : derived_.g_cos;
    Real vx = particles_.vx[i] + (g_sin + particles_.fx[i] / total_mass) * half_step;
    Real vy = particles_.vy[i] + (particles_.fy[i] / total_mass) * half_step;
    const Real speed = std::hypot(vx, vy);
    const Real friction_dv = dynamic_friction_at(i) * g_cos * half_step;
    if (speed > friction_dv) {
      const Real keep = 1 - friction_dv / speed;
      vx *= keep;
      vy *= keep;
    } else {
      vx = vy = 0;
    }
    particles_.vx[i] = vx;
    particles_.vy[i] = vy;
  }
}

void Simulation::drift(Real step) {
  for (int i = 0; i < particles_.size(); ++i) {
    if (particles_.status[i] != ParticleStatus::kMoving) continue;
    particles_.x[i] += particles_.vx[i] * step;
    particles_.y[i] += particles_.vy[i] * step;
    apply_boundaries(i);
  }
}

void Simulation::leave(int i) {
  if (particles_.status[i] == ParticleStatus::kMoving) --moving_count_;
  particles_.status[i] = ParticleStatus::kLeft;
  particles_.vx[i] = particles_.vy[i] = 0;
  particles_.fx[i] = particles_.fy[i] = 0;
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
        y = 2 * width - y;
        if (y >= width) y = std::nextafter(width, 0.0);
        particles_.vy[i] = -particles_.vy[i];
      }
      break;
    case LateralBoundary::kPeriodic:
      if (y < 0) y += width;
      if (y >= width) y -= width;
      break;
  }
  update_surface_index(i);
}

// After the forces at the new positions: resting particles may trigger (Eq. 2); moving ones
// slower than the threshold stop where static friction + cohesion hold them again.
void Simulation::update_status() {
  const Real v2_threshold = params_.velocity_threshold * params_.velocity_threshold;
  for (int i = 0; i < particles_.size(); ++i) {
    const ParticleStatus status = particles_.status[i];
    if (status == ParticleStatus::kResting) {
      try_trigger(i);
    } else if (status == ParticleStatus::kMoving) {
      const Real vx = particles_.vx[i], vy = particles_.vy[i];
      if (vx * vx + vy * vy >= v2_threshold) continue;
      const Real total_mass = particles_.dry_mass[i] + particles_.water[i];
      const Real threshold = static_threshold(i, total_mass);
      if (active_force_squared(i, total_mass) > threshold * threshold) continue;
      particles_.status[i] = ParticleStatus::kResting;
      particles_.vx[i] = particles_.vy[i] = 0;
      --moving_count_;
    }
  }
}

void Simulation::finish_step() {
  Observables& o = observables_;
  const int n = particles_.size();
  Real kinetic = 0, speed_sum = 0, water = 0;
  const bool refresh_factor = mean_friction_factor_ < 0;
  Real factor_sum = 0;
  for (int i = 0; i < n; ++i) {
    const ParticleStatus status = particles_.status[i];
    if (status == ParticleStatus::kLeft) continue;
    water += particles_.water[i];
    if (refresh_factor) factor_sum += surface_.friction_factor.data()[surface_index_[i]];
    if (status != ParticleStatus::kMoving) continue;
    const Real v2 = particles_.vx[i] * particles_.vx[i] + particles_.vy[i] * particles_.vy[i];
    kinetic += 0.5 * (particles_.dry_mass[i] + particles_.water[i]) * v2;
    speed_sum += std::sqrt(v2);
  }
  o.on_slope = n - left_count_;
  if (refresh_factor) mean_friction_factor_ = o.on_slope > 0 ? factor_sum / o.on_slope : 1;
  if (!std::isfinite(kinetic)) {
    failed_ = true;
    throw NumericalError("kinetic energy became non-finite at dynamics time " +
                         std::to_string(o.dynamics_time));
  }
  o.kinetic_energy = kinetic;
  o.moving = moving_count_;
  o.left = left_count_;
  o.mean_speed_moving = moving_count_ > 0 ? speed_sum / moving_count_ : 0;
  o.total_water = water;
  o.mean_static_friction = derived_.static_friction * mean_friction_factor_;
  o.mean_dynamic_friction = derived_.dynamic_friction * mean_friction_factor_;
  o.events = static_cast<std::int64_t>(events_.size());
  if (!events_.empty() && events_.back().ongoing()) {
    EventRecord& e = events_.back();
    e.peak_kinetic_energy = std::max(e.peak_kinetic_energy, kinetic);
    e.kinetic_energy_integral += kinetic * params_.dt;
    if (moving_count_ == 0) {
      e.end_dynamics_time = o.dynamics_time;
      e.duration = e.end_dynamics_time - e.start_dynamics_time;
    }
  }
}

void Simulation::apply(const Command& command) {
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
    forces_valid_ = false;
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
    if (!(paint->values >= 0).all() || !paint->values.isFinite().all())
      throw std::invalid_argument(std::string("painting ") + name +
                                  ": every value must be finite and >= 0");
    field = paint->values;
    mean_friction_factor_ = -1;
  }
}

}  // namespace rainslide::engine
