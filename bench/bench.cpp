// Engine benchmark: particle-steps per second and bytes per particle.
//   bench CASE N STEPS [THREADS]
//                          CASE: sliding (everything slides), sim1 (Table 1 as it runs),
//                          gas (2D WCA Lennard-Jones gas, for comparison with MD codes),
//                          stream (the memory ceiling: a STREAM triad over 288 bytes per
//                          particle, the footprint of the gas at N),
//                          log (a copy of a trigger log of N records, as a snapshot takes it,
//                          against a copy of the vector of them),
//                          band (4 sqrt(N) grains, a band across the slope, set sliding at
//                          the start on a slope that holds the others: a small avalanche that
//                          never ends, on the movers' neighbourhood path),
//                          snapshot (a copy of the engine of N grains once STEPS triggers are
//                          logged: grains on a 60 degree slope without cohesion that stop at
//                          once and trigger again)
//                          THREADS: the step's threads (default 1; 0: the engine's choice)
// Prints one line per run: case N steps seconds particle_steps_per_s substeps bytes_per_particle
// threads (for stream: case N steps seconds bytes_per_s, counting 24 bytes per element and pass;
// for log: case N steps vector_copy_ms log_copy_ms, medians of STEPS copies; for snapshot: case
// N triggers snapshot_bytes copy_ms, the median of 7 copies)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/rng.hpp"
#include "engine/simulation.hpp"

namespace engine = rainslide::engine;

namespace {

long resident_kib() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:") {
      long kib = 0;
      status >> kib;
      return kib;
    }
    status.ignore(1 << 12, '\n');
  }
  return 0;
}

// The gas and sliding cases under the paper's reading (g = 9.81 and eps given, no runout zone);
// sim1 under the default one.
engine::Params square_grid(int n, double box_factor,
                           std::string_view reading = "paper") {
  engine::Params p = engine::preset("sim1", reading);
  p.grid_nx = p.grid_ny = static_cast<int>(std::lround(std::sqrt(static_cast<double>(n))));
  p.slope_length = box_factor * p.grid_nx;
  p.slope_width = p.grid_ny;
  return p;
}

// Everything triggers at the first step and keeps sliding in a periodic box (nothing leaves).
engine::Simulation make_sliding(int n, int threads) {
  engine::Params p = square_grid(n, 1);
  p.downslope = engine::DownslopeBoundary::kPeriodic;
  p.lateral = engine::LateralBoundary::kPeriodic;
  p.slope_angle = 30;  // tan 30 = 0.577 > mu_s: every particle goes
  p.static_friction_dry = p.static_friction_wet = 0.5;
  p.dynamic_friction_dry = p.dynamic_friction_wet = 0.5;
  p.cohesion = p.cohesion_noise = 0;
  p.friction_spread = 0;
  p.velocity_threshold = 0;
  p.threads = threads;
  return engine::Simulation(p);
}

// Table 1's Simulation 1 as it runs by default; the runout zone starts 1.2 grid lengths down.
engine::Simulation make_sim1(int n, int threads) {
  engine::Params p = square_grid(n, 2, engine::kDefaultReading);
  p.toe = 1.2 * p.grid_nx;
  p.threads = threads;
  return engine::Simulation(p);
}

// Table 1's Simulation 1 under the paper's literal reading (Eq. 5 unbounded, eps = 1e-3).
engine::Simulation make_sim1_paper(int n, int threads) {
  engine::Params p = square_grid(n, 2, "paper");
  p.threads = threads;
  return engine::Simulation(p);
}

// Quiet steps only: rain on a slope that cannot move (cohesion far above any weight), so each
// step is the one pass over the particles: the water, the strength, Eq. 2.
engine::Simulation make_quiet(int n, std::string_view reading, int threads) {
  engine::Params p = square_grid(n, 2, reading);
  p.toe = -1;
  p.cohesion = 1e9;
  p.threads = threads;
  return engine::Simulation(p);
}

// WCA gas: sigma 2^(-1/6), cutoff 1, mass 1, eps 1, lattice spacing 1, periodic, T = 1, dt 0.01.
engine::Simulation make_gas(int n, int threads) {
  engine::Params p = square_grid(n, 1);
  p.downslope = engine::DownslopeBoundary::kPeriodic;
  p.lateral = engine::LateralBoundary::kPeriodic;
  p.gravity = 0;
  p.static_friction_dry = p.static_friction_wet = 0;
  p.dynamic_friction_dry = p.dynamic_friction_wet = 0;
  p.cohesion = p.cohesion_noise = 0;
  p.friction_spread = 0;
  p.rain_intensity = 0;
  p.velocity_threshold = 0;
  p.mass = 1;
  p.epsilon = 1;
  p.sigma = std::pow(2.0, -1.0 / 6);
  p.cutoff = 1;
  p.dt = 0.01;
  p.max_displacement = 1e9;  // fixed dt, as MD codes run it
  p.threads = threads;
  const int count = p.grid_nx * p.grid_ny;
  engine::Particles particles;
  particles.resize(count);
  engine::Rng rng(p.seed, engine::kInitialStream);
  for (int i = 0; i < count; ++i) {
    particles.x[i] = i / p.grid_ny + 0.5;
    particles.y[i] = i % p.grid_ny + 0.5;
    // Box-Muller: unit-variance Gaussian components, kT = 1 with m = 1.
    const double r = std::sqrt(-2 * std::log(1 - rng.uniform()));
    const double phi = 2 * std::acos(-1.0) * rng.uniform();
    particles.vx[i] = r * std::cos(phi);
    particles.vy[i] = r * std::sin(phi);
    particles.dry_mass[i] = 1;
    particles.status[i] = engine::ParticleStatus::kMoving;
  }
  return engine::Simulation(p, particles);
}

// a = b + s c over three arrays of 12 N doubles, STEPS times; the fastest pass counts.
int stream(int n, long steps) {
  const std::size_t m = 12 * static_cast<std::size_t>(n);
  std::vector<double> a(m, 0), b(m, 1), c(m, 2);
  double best = 1e300, total = 0;
  for (long s = 0; s < steps; ++s) {
    const auto start = std::chrono::steady_clock::now();
    const double k = 1.0 + 1e-9 * static_cast<double>(s);
    for (std::size_t i = 0; i < m; ++i) a[i] = b[i] + k * c[i];
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    best = std::min(best, seconds);
    total += seconds;
    std::swap(a, b);
  }
  volatile double sink = a[m / 2];  // keeps the loop
  (void)sink;
  std::printf("stream %d %ld %.4f %.4g\n", n, steps, total, 24.0 * static_cast<double>(m) / best);
  return 0;
}

// The median time of `copies` copies of source [ms].
template <class T>
double median_copy_ms(const T& source, long copies) {
  std::vector<double> ms;
  for (long c = 0; c < copies; ++c) {
    const auto start = std::chrono::steady_clock::now();
    const T copy = source;  // NOLINT(performance-unnecessary-copy-initialization)
    asm volatile("" : : "g"(&copy) : "memory");  // the copy is made and kept
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

// Copies of a trigger log of n records and of a vector of the same, the median of each.
int trigger_log(int n, long copies) {
  engine::TriggerLog log;
  std::vector<engine::TriggerRecord> vector;
  for (int k = 0; k < n; ++k) {
    const engine::TriggerRecord r{0.01 * k, 0.01 * k, k % 250000, k / 100, 0.5 * k, 0.25 * k};
    log.push_back(r);
    vector.push_back(r);
  }
  const double vector_ms = median_copy_ms(vector, copies), log_ms = median_copy_ms(log, copies);
  std::printf("log %d %ld %.3f %.4f\n", n, copies, vector_ms, log_ms);
  return 0;
}

// A small avalanche that does not end: the 60 degree slope's grains are held by cohesion but
// for a band of four columns across it (8 long at the grid's x spacing of 2) at 0.4 of its
// length, set sliding at the start, which never stops (no velocity threshold) and presses on
// the grains below.
engine::Simulation make_band(int n, int threads) {
  engine::Params p = square_grid(n, 2);
  p.slope_angle = 60;
  p.cohesion = 1e6;
  p.velocity_threshold = 0;
  p.threads = threads;
  engine::Particles start = engine::Simulation(p).particles();
  const double from = 0.4 * p.slope_length;
  for (int i = 0; i < start.size(); ++i)
    if (start.x[i] >= from && start.x[i] < from + 8) start.status[i] = engine::ParticleStatus::kMoving;
  return engine::Simulation(p, start);
}

// Grains that cannot rest (60 degrees, no cohesion) and stop at once (a threshold above any
// speed they reach in a step): every step logs about one trigger per grain.
engine::Simulation make_retriggering(int n, int threads) {
  engine::Params p = square_grid(n, 2);
  p.cohesion = p.cohesion_noise = 0;
  p.slope_angle = 60;
  p.velocity_threshold = 1e3;
  p.threads = threads;
  return engine::Simulation(p);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4 && argc != 5) {
    std::fprintf(stderr,
                 "usage: %s sliding|sim1|sim1_paper|quiet|quiet_paper|gas|band|stream|log|snapshot N STEPS "
                 "[THREADS]\n",
                 argv[0]);
    return 2;
  }
  const std::string which = argv[1];
  const int n = std::atoi(argv[2]);
  const long steps = std::atol(argv[3]);
  const int threads = argc == 5 ? std::atoi(argv[4]) : 1;
  if (threads < 0 || threads > engine::kMaxThreads) {
    std::fprintf(stderr, "bench: THREADS must be in [0, %d]\n", engine::kMaxThreads);
    return 2;
  }
  const std::vector<std::string> cases = {"sliding", "sim1", "sim1_paper", "quiet",
                                           "quiet_paper", "gas", "stream", "log",
                                           "snapshot", "band"};
  if (n < 1 || steps < 1 || std::find(cases.begin(), cases.end(), which) == cases.end()) {
    std::fprintf(stderr, "bench: bad arguments (case sliding|sim1|sim1_paper|quiet|quiet_paper|"
                         "gas|band|stream|log|snapshot, N >= 1, STEPS >= 1)\n");
    return 2;
  }
  if (which == "stream") return stream(n, steps);
  if (which == "log") return trigger_log(n, steps);
  if (which == "snapshot") {
    engine::Simulation sim = make_retriggering(n, threads);
    while (static_cast<long>(sim.triggers().size()) < steps) sim.step();
    std::printf("snapshot %d %zu %zu %.1f\n", n, sim.triggers().size(), sim.snapshot_bytes(),
                median_copy_ms(sim, 7));
    return 0;
  }
  const long before = resident_kib();
  engine::Simulation sim = which == "sliding"       ? make_sliding(n, threads)
                           : which == "sim1"        ? make_sim1(n, threads)
                           : which == "sim1_paper"  ? make_sim1_paper(n, threads)
                           : which == "quiet"       ? make_quiet(n, engine::kDefaultReading, threads)
                           : which == "quiet_paper" ? make_quiet(n, "paper", threads)
                           : which == "band"        ? make_band(n, threads)
                                                    : make_gas(n, threads);
  sim.step();  // first step allocates the scratch buffers
  const long after = resident_kib();
  long substeps = 0;
  const auto start = std::chrono::steady_clock::now();
  for (long s = 0; s < steps; ++s) {
    sim.step();
    substeps += sim.observables().substeps;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double particles = sim.particles().size();
  std::printf("%s %d %ld %.4f %.4g %ld %.0f %d\n", which.c_str(), sim.particles().size(), steps,
              seconds, particles * static_cast<double>(steps) / seconds, substeps,
              static_cast<double>(after - before) * 1024 / particles, sim.threads());
  return 0;
}
