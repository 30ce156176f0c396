// The parameter table: names, kinds, units and accessors for every field of Params.
#include "engine/param_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace rainslide::engine {
namespace {

struct Entry {
  ParamInfo info;
  std::function<ParamValue(const Params&)> get;
  std::function<void(Params&, const ParamValue&)> set;
};

[[noreturn]] void wrong_type(std::string_view name, const char* expected) {
  throw std::invalid_argument("parameter " + std::string(name) + ": expected " + expected);
}

Real as_real(std::string_view name, const ParamValue& v) {
  if (const auto* r = std::get_if<Real>(&v)) return *r;
  wrong_type(name, "a number");
}

Entry real(std::string_view name, Real Params::*member, std::string_view unit, std::string_view help,
           bool runtime) {
  return {{name, ParamKind::kReal, unit, help, runtime, {}},
          [member](const Params& p) { return ParamValue{p.*member}; },
          [member, name](Params& p, const ParamValue& v) { p.*member = as_real(name, v); }};
}

Entry integer(std::string_view name, int Params::*member, std::string_view help) {
  return {{name, ParamKind::kInt, "", help, false, {}},
          [member](const Params& p) { return ParamValue{static_cast<Real>(p.*member)}; },
          [member, name](Params& p, const ParamValue& v) {
            const Real r = as_real(name, v);
            if (!(std::abs(r) < 2e9) || r != std::floor(r)) wrong_type(name, "a whole number");
            p.*member = static_cast<int>(r);
          }};
}

Entry boolean(std::string_view name, bool Params::*member, std::string_view help, bool runtime) {
  return {{name, ParamKind::kBool, "", help, runtime, {}},
          [member](const Params& p) { return ParamValue{p.*member}; },
          [member, name](Params& p, const ParamValue& v) {
            const auto* b = std::get_if<bool>(&v);
            if (!b) wrong_type(name, "true or false");
            p.*member = *b;
          }};
}

template <class E>
Entry choice(std::string_view name, E Params::*member, std::vector<std::string_view> names,
             std::string_view help, bool runtime) {
  return {{name, ParamKind::kChoice, "", help, runtime, names},
          [member, names](const Params& p) {
            return ParamValue{std::string(names[static_cast<std::size_t>(p.*member)])};
          },
          [member, names, name](Params& p, const ParamValue& v) {
            const auto* s = std::get_if<std::string>(&v);
            std::string list;
            for (auto n : names) list += (list.empty() ? "" : ", ") + std::string(n);
            if (!s) wrong_type(name, ("one of: " + list).c_str());
            const auto it = std::find(names.begin(), names.end(), *s);
            if (it == names.end())
              throw std::invalid_argument("parameter " + std::string(name) + ": unknown value '" +
                                          *s + "' (one of: " + list + ")");
            p.*member = static_cast<E>(it - names.begin());
          }};
}

const std::vector<Entry>& entries() {
  static const std::vector<Entry> table = [] {
    std::vector<Entry> t;
    t.push_back(integer("grid_nx", &Params::grid_nx, "particles along the slope in the initial grid (grid_nx * grid_ny <= 4000000)"));
    t.push_back(integer("grid_ny", &Params::grid_ny, "particles across the slope in the initial grid"));
    t.push_back(real("grid_spacing", &Params::grid_spacing, "length", "initial lattice spacing", false));
    t.push_back(real("slope_length", &Params::slope_length, "length", "domain extent downslope (x)", false));
    t.push_back(real("slope_width", &Params::slope_width, "length", "domain extent across (y)", false));
    t.push_back(real("toe", &Params::toe, "length", "x of the toe line, flat runout beyond; < 0: none", true));
    t.push_back(choice("lateral", &Params::lateral, {"open", "wall", "periodic"}, "lateral edges", false));
    t.push_back(choice("downslope", &Params::downslope, {"open", "periodic"}, "lower edge: particles leave (open) or wrap", false));
    t.push_back(real("radius", &Params::radius, "length", "particle radius r (Table 1)", false));
    t.push_back(real("mass", &Params::mass, "mass", "dry particle mass m (Table 1)", false));
    t.push_back(real("gravity", &Params::gravity, "length/time^2", "acceleration of gravity g", true));
    t.push_back(choice("units", &Params::units, {"model", "cgs"}, "what lengths, masses and times are read in (labels): the paper's own units, or cm, g, s", false));
    t.push_back(real("slope_angle", &Params::slope_angle, "deg", "slope alpha (Eq. 4)", true));
    t.push_back(choice("potential", &Params::potential, {"lj12-6", "lj2-1"}, "pair potential (Eq. 6)", false));
    t.push_back(real("epsilon", &Params::epsilon, "force*length", "interaction strength eps (Eq. 6); 0: from contact_strength", true));
    t.push_back(real("contact_strength", &Params::contact_strength, "dry weights", "with epsilon = 0: the load that squeezes a contact to 0.9 x 2r", true));
    t.push_back(real("sigma", &Params::sigma, "length", "interaction length; 0: minimum at 2r", false));
    t.push_back(real("cutoff", &Params::cutoff, "length", "truncation radius = cell side L", false));
    t.push_back(boolean("shift_potential", &Params::shift_potential, "shift V so V(L) = 0", false));
    t.push_back(real("static_friction_dry", &Params::static_friction_dry, "", "mu_s^(0), dry (Eq. 9)", true));
    t.push_back(real("static_friction_wet", &Params::static_friction_wet, "", "mu_s^(inf), wet (Eq. 9)", true));
    t.push_back(real("dynamic_friction_dry", &Params::dynamic_friction_dry, "", "mu_d^(0), dry", true));
    t.push_back(real("dynamic_friction_wet", &Params::dynamic_friction_wet, "", "mu_d^(inf), wet", true));
    t.push_back(choice("friction_driver", &Params::friction_driver, {"wetting", "time", "effective_stress"}, "what weakens the surface: Eq. 9 on the rain received or on time, or effective stress mu (1 - r_u) N", true));
    t.push_back(real("lubrication_rate", &Params::lubrication_rate, "1/time", "w0 of Eq. 9 (wetting and time drivers)", true));
    t.push_back(real("friction_spread", &Params::friction_spread, "", "relative spread of the quenched friction factor", false));
    t.push_back(real("cohesion", &Params::cohesion, "force", "c' base value (Table 1)", false));
    t.push_back(real("cohesion_noise", &Params::cohesion_noise, "force", "amplitude of c' disorder", false));
    t.push_back(real("suction_cohesion", &Params::suction_cohesion, "force", "apparent cohesion of dry soil, falling linearly to 0 at saturation", true));
    t.push_back(real("surface_cell", &Params::surface_cell, "length", "resolution of the surface fields", false));
    t.push_back(choice("rain_mode", &Params::rain_mode, {"multiplicative", "additive"}, "intake per step I u dt times m + w (multiplicative) or m (additive) (Eq. 5)", true));
    t.push_back(real("rain_intensity", &Params::rain_intensity, "", "rain intensity I; 0 = dry, at most 1000", true));
    t.push_back(real("rain_rate", &Params::rain_rate, "1/time", "u in [0, rain_rate): intake as a fraction of mass per time (1e-2 = 1e-4 per step); I rain_rate dt <= 1", true));
    t.push_back(choice("hydrology", &Params::hydrology, {"unbounded", "reservoir"}, "water in the soil: Eq. 5 literally, or capacity + drainage + lagged pore pressure", false));
    t.push_back(real("water_capacity", &Params::water_capacity, "", "water a particle holds at saturation, a fraction of its dry mass (reservoir)", true));
    t.push_back(real("drainage_rate", &Params::drainage_rate, "1/time", "linear-reservoir drainage k_d; 0: no drainage (reservoir)", true));
    t.push_back(real("infiltration_lag", &Params::infiltration_lag, "time", "time constant of the pore pressure at the sliding surface; 0: no lag (reservoir)", true));
    t.push_back(real("saturated_pore_pressure_ratio", &Params::saturated_pore_pressure_ratio, "", "r_u = u / sigma_n at saturation (reservoir)", true));
    t.push_back(real("initial_saturation", &Params::initial_saturation, "", "water / capacity at t = 0, pore pressure in equilibrium (reservoir)", false));
    t.push_back(real("velocity_threshold", &Params::velocity_threshold, "length/time", "speed below which a particle may stop (Eq. 2)", true));
    t.push_back(real("dt", &Params::dt, "time", "rain / output step, in [1e-6, 10]", false));
    t.push_back(real("max_displacement", &Params::max_displacement, "sigma", "largest move per sub-step", true));
    t.push_back(real("substeps_per_contact_period", &Params::substeps_per_contact_period, "", "fewest sub-steps per oscillation period of a contact at 2r", true));
    t.push_back(integer("max_substeps", &Params::max_substeps, "sub-steps per step before failing"));
    t.push_back(integer("threads", &Params::threads,
                        "threads of the step (0: every core from 10000 particles up, one below); results are the same for any count"));
    t.push_back(boolean("time_scale_separation", &Params::time_scale_separation, "rain clock stops while anything slides", true));
    t.push_back({{"seed", ParamKind::kSeed, "", "seed of every random field and the rain", false, {}},
                 [](const Params& p) { return ParamValue{static_cast<Real>(p.seed)}; },
                 [](Params& p, const ParamValue& v) {
                   const Real r = as_real("seed", v);
                   if (!(r >= 0 && r < 9007199254740992.0) || r != std::floor(r))
                     wrong_type("seed", "a whole number in [0, 2^53)");
                   p.seed = static_cast<std::uint64_t>(r);
                 }});
    return t;
  }();
  return table;
}

// Parameters whose meaning changed: the old name is refused with what replaces it.
struct Renamed {
  std::string_view old_name, message;
};
constexpr Renamed kRenamed[] = {
    {"lubrication",
     "parameter 'lubrication' was replaced by friction_driver, which also offers effective "
     "stress: lubrication = \"rain\" is friction_driver = \"wetting\", \"time\" is \"time\""},
    {"rain_mass_rate",
     "parameter 'rain_mass_rate' was replaced by rain_rate, which both rain modes read as a "
     "fraction of mass per unit time (additive rain of the dry mass): rain_mass_rate = X is "
     "rain_rate = X / mass"},
};

const Entry& entry(std::string_view name) {
  for (const auto& e : entries())
    if (e.info.name == name) return e;
  throw std::invalid_argument(unknown_param_message(name));
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::span<const ParamInfo> param_table() {
  static const std::vector<ParamInfo> infos = [] {
    std::vector<ParamInfo> v;
    for (const auto& e : entries()) v.push_back(e.info);
    return v;
  }();
  return infos;
}

const ParamInfo* find_param(std::string_view name) {
  for (const auto& info : param_table())
    if (info.name == name) return &info;
  return nullptr;
}

std::string nearest_name(std::string_view name, std::span<const std::string_view> candidates) {
  std::string best;
  std::size_t best_distance = static_cast<std::size_t>(-1);
  for (const auto candidate : candidates) {
    const std::size_t d = edit_distance(name, candidate);
    if (d < best_distance) {
      best_distance = d;
      best = candidate;
    }
  }
  return best;
}

std::string unknown_param_message(std::string_view name) {
  for (const auto& r : kRenamed)
    if (r.old_name == name) return std::string(r.message);
  return "unknown parameter '" + std::string(name) + "' (did you mean '" + nearest_param(name) +
         "'?)";
}

std::string nearest_param(std::string_view name) {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> v;
    for (const auto& info : param_table()) v.push_back(info.name);
    return v;
  }();
  return nearest_name(name, names);
}

void set_param(Params& params, std::string_view name, const ParamValue& value) {
  entry(name).set(params, value);
}

ParamValue get_param(const Params& params, std::string_view name) { return entry(name).get(params); }

void set_param_from_string(Params& params, std::string_view name, std::string_view text) {
  const Entry& e = entry(name);
  switch (e.info.kind) {
    case ParamKind::kBool:
      if (text == "true" || text == "1" || text == "on") return e.set(params, true);
      if (text == "false" || text == "0" || text == "off") return e.set(params, false);
      wrong_type(name, "true or false");
    case ParamKind::kChoice:
      return e.set(params, std::string(text));
    default: {
      Real value = 0;
      const auto* end = text.data() + text.size();
      const auto [ptr, ec] = std::from_chars(text.data(), end, value);
      if (ec != std::errc() || ptr != end)
        throw std::invalid_argument("parameter " + std::string(name) + ": '" + std::string(text) +
                                    "' is not a number");
      return e.set(params, value);
    }
  }
}

std::string param_to_string(const ParamValue& value) {
  if (const auto* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  if (const auto* s = std::get_if<std::string>(&value)) return *s;
  // The shortest text that reads back as the same double: 1.15, not 1.1499999999999999.
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, std::get<Real>(value));
  return ec == std::errc() ? std::string(buffer, end) : std::string("?");
}

}  // namespace rainslide::engine
