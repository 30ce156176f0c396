// Comparing engine states bit for bit, and where restored runs write.
#include "app/snapshot.hpp"

#include <cstdint>
#include <cstring>
#include <string_view>
#include <type_traits>
#include <variant>

#include "engine/param_table.hpp"

namespace rainslide::app {
namespace {

template <class T>
bool same(const T& a, const T& b) {
  if constexpr (std::is_floating_point_v<T>) return std::memcmp(&a, &b, sizeof(T)) == 0;
  else return a == b;
}

// The first index where two arrays differ in their bits, or -1 (-2: different sizes).
template <class A>
Eigen::Index first_index(const A& a, const A& b) {
  if (a.size() != b.size()) return -2;
  for (Eigen::Index i = 0; i < a.size(); ++i)
    if (!same(a.data()[i], b.data()[i])) return i;
  return -1;
}

struct Diff {
  std::string text;
  [[nodiscard]] bool wants_more() const { return text.empty(); }
  template <class A>
  void array(std::string_view name, const A& a, const A& b) {
    if (!text.empty()) return;
    const Eigen::Index i = first_index(a, b);
    if (i == -2) text = std::string(name) + " (sizes differ)";
    else if (i >= 0) text = std::string(name) + "[" + std::to_string(i) + "]";
  }
  template <class T>
  void value(std::string_view name, const T& a, const T& b) {
    if (text.empty() && !same(a, b)) text = std::string(name);
  }
};

// Every piece of state a snapshot must reproduce, as (name, a, b) pairs: first_difference()
// compares them, state_digest() hashes them (with a == b), so the two cannot drift apart.
template <class Visitor>
void visit_state(Visitor& d, const engine::Simulation& a, const engine::Simulation& b) {
  const auto &p = a.particles(), &q = b.particles();
  d.array("particle x", p.x, q.x);
  d.array("particle y", p.y, q.y);
  d.array("particle vx", p.vx, q.vx);
  d.array("particle vy", p.vy, q.vy);
  d.array("particle fx", p.fx, q.fx);
  d.array("particle fy", p.fy, q.fy);
  d.array("particle dry_mass", p.dry_mass, q.dry_mass);
  d.array("particle water", p.water, q.water);
  d.array("particle pore_pressure_ratio", p.pore_pressure_ratio, q.pore_pressure_ratio);
  d.array("particle status", p.status, q.status);
  d.array("particle last_event", p.last_event, q.last_event);
  d.array("surface cohesion", a.surface().cohesion, b.surface().cohesion);
  d.array("surface friction_factor", a.surface().friction_factor, b.surface().friction_factor);
  const auto &o = a.observables(), &u = b.observables();
  d.value("step", o.step, u.step);
  d.value("rain_time", o.rain_time, u.rain_time);
  d.value("dynamics_time", o.dynamics_time, u.dynamics_time);
  d.value("kinetic_energy", o.kinetic_energy, u.kinetic_energy);
  d.value("moving", o.moving, u.moving);
  d.value("triggered", o.triggered, u.triggered);
  d.value("left", o.left, u.left);
  d.value("total_water", o.total_water, u.total_water);
  d.value("runoff", o.runoff, u.runoff);
  d.value("rain_intensity", o.rain_intensity, u.rain_intensity);
  d.value("wetting", o.wetting, u.wetting);
  d.value("closest_approach", o.closest_approach, u.closest_approach);
  d.value("events", a.events().size(), b.events().size());
  for (std::size_t k = 0; d.wants_more() && k < a.events().size(); ++k) {
    const auto &e = a.events()[k], &f = b.events()[k];
    const std::string at = "event " + std::to_string(e.id) + " ";
    d.value(at + "trigger_time", e.trigger_time, f.trigger_time);
    d.value(at + "end_dynamics_time", e.end_dynamics_time, f.end_dynamics_time);
    d.value(at + "particles", e.particles, f.particles);
    d.value(at + "peak_kinetic_energy", e.peak_kinetic_energy, f.peak_kinetic_energy);
    d.value(at + "kinetic_energy_integral", e.kinetic_energy_integral, f.kinetic_energy_integral);
  }
  d.value("triggers", a.triggers().size(), b.triggers().size());
  for (std::size_t k = 0; d.wants_more() && k < a.triggers().size(); ++k) {
    const auto &t = a.triggers()[k], &v = b.triggers()[k];
    d.value("trigger " + std::to_string(k) + " particle", t.particle, v.particle);
    d.value("trigger " + std::to_string(k) + " x", t.x, v.x);
  }
  // Interventions and assets (a run without any hashes as it always did).
  const auto &iv = a.interventions(), &jv = b.interventions();
  if (!iv.applied.empty() || !jv.applied.empty() || !iv.assets.empty() || !jv.assets.empty() ||
      iv.removed != jv.removed) {
    d.value("interventions", iv.applied.size(), jv.applied.size());
    d.value("assets", iv.assets.size(), jv.assets.size());
    d.value("removed", iv.removed, jv.removed);
    d.value("drained_water", iv.drained_water, jv.drained_water);
    d.value("wall_impulse", iv.wall_impulse, jv.wall_impulse);
    d.value("hits", a.hits().size(), b.hits().size());
    for (std::size_t k = 0; d.wants_more() && k < a.hits().size(); ++k) {
      d.value("hit " + std::to_string(k) + " particles", a.hits()[k].particles,
              b.hits()[k].particles);
      d.value("hit " + std::to_string(k) + " kinetic_energy", a.hits()[k].kinetic_energy,
              b.hits()[k].kinetic_energy);
    }
  }
  for (const engine::ParamInfo& info : engine::param_table())
    d.value("parameter " + std::string(info.name), engine::get_param(a.params(), info.name),
            engine::get_param(b.params(), info.name));
}

// FNV-1a (64 bits) over the bytes of every value, in visit_state()'s order, sizes included.
struct Digest {
  std::uint64_t hash = 14695981039346656037ull;
  [[nodiscard]] static bool wants_more() { return true; }
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < n; ++k) hash = (hash ^ p[k]) * 1099511628211ull;
  }
  template <class T>
  void scalar(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes(&v, sizeof v);
  }
  template <class A>
  void array(std::string_view, const A& a, const A&) {
    scalar(static_cast<std::int64_t>(a.size()));
    bytes(a.data(), static_cast<std::size_t>(a.size()) * sizeof(*a.data()));
  }
  template <class T>
  void value(std::string_view, const T& a, const T&) {
    if constexpr (std::is_same_v<T, engine::ParamValue>) {
      scalar(a.index());
      std::visit([&](const auto& v) {
        if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::string>) bytes(v.data(), v.size());
        else scalar(v);
      }, a);
    } else {
      scalar(a);
    }
  }
};

}  // namespace

std::uint64_t state_digest(const engine::Simulation& sim) {
  Digest d;
  visit_state(d, sim, sim);
  return d.hash;
}

std::size_t RunSnapshot::bytes() const {
  std::size_t n = sizeof(*this) + name.size() + journal.size() * sizeof(JournalEntry);
  for (const JournalEntry& e : journal)
    if (const auto* line = std::get_if<LuaLine>(&e.what)) n += line->code.size();
  if (simulation) n += simulation->snapshot_bytes();
  return n;
}

std::string first_difference(const engine::Simulation& a, const engine::Simulation& b) {
  Diff d;
  visit_state(d, a, b);
  return d.text;
}

std::filesystem::path next_free_folder(const std::filesystem::path& dir) {
  std::filesystem::path base = dir.filename().empty() ? dir.parent_path() : dir;  // "DIR/"
  const std::string ext = base.extension().string();  // ".3" or ""
  if (ext.size() > 1 && ext.find_first_not_of("0123456789", 1) == std::string::npos)
    base = base.parent_path() / base.stem();
  for (int n = 2;; ++n) {
    std::filesystem::path candidate = base;
    candidate += '.';  // (not "." + ...: GCC 12 warns falsely, -Wrestrict)
    candidate += std::to_string(n);
    if (!std::filesystem::exists(candidate)) return candidate;
  }
}

}  // namespace rainslide::app
