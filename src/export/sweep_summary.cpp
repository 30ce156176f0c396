// A sweep's summary figures per run, sweep.csv, and the figures against each varied parameter.
#include "export/sweep_summary.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <system_error>

#include "engine/analytic.hpp"
#include "engine/param_table.hpp"
#include "engine/units.hpp"
#include "export/dat_file.hpp"
#include "export/plot_support.hpp"
#include "export/run_writer.hpp"
#include "stats/event_statistics.hpp"
#include "stats/fit_power_law.hpp"
#include "stats/fit_power_law_discrete.hpp"
#include "stats/insufficient_data.hpp"
#include "stats/student_t.hpp"

namespace rainslide::exporter {
namespace {

const std::vector<std::string> kFigures{
    "first_trigger_time", "events",         "moved",          "left",
    "max_kinetic_energy", "size_alpha",     "size_alpha_err", "interval_alpha",
    "interval_alpha_err", "final_min_fs",   "wall_seconds"};

// What a plot's y axis says for each figure plotted, and its dimension ("" for a count or a
// pure number; the errors and wall time are not plotted).
struct Plotted {
  std::string name, axis, dimension;
  bool extra = false;  // a sweep file's summary figure
};
const std::vector<Plotted> kPlotted{
    {"first_trigger_time", "first trigger time (rain clock)", "time"},
    {"events", "avalanches", ""},
    {"moved", "particles that moved", ""},
    {"left", "particles that left the slope", ""},
    {"max_kinetic_energy", "largest kinetic energy", "energy"},
    {"size_alpha", "size exponent alpha (discrete MLE)", ""},
    {"interval_alpha", "trigger-interval exponent alpha (MLE)", ""},
    {"final_min_fs", "least infinite-slope FS at the end", ""}};

// " [unit]" for an axis of this dimension in the units of the runs (both when they differ);
// angles and the like keep their own name in any units.
std::string unit_suffix(std::string_view dimension, const std::set<engine::Units>& units) {
  if (dimension.empty() || units.empty()) return {};
  if (engine::unit_label(engine::Units::kCgs, dimension) == dimension)  // not length, mass ...
    return " [" + std::string(dimension) + "]";
  std::string text;
  for (const engine::Units u : units) text += (text.empty() ? "" : " or ") + detail::axis_unit(u, dimension);
  return " [" + text + "]";
}

std::string csv_text(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return out + "\"";
}

}  // namespace

const std::vector<std::string>& figure_names() { return kFigures; }

double figure(const RunFigures& f, const std::string& name) {
  if (name == "first_trigger_time") return f.first_trigger_time;
  if (name == "events") return f.events;
  if (name == "moved") return f.moved;
  if (name == "left") return f.left;
  if (name == "max_kinetic_energy") return f.max_kinetic_energy;
  if (name == "size_alpha") return f.size_alpha;
  if (name == "size_alpha_err") return f.size_alpha_err;
  if (name == "interval_alpha") return f.interval_alpha;
  if (name == "interval_alpha_err") return f.interval_alpha_err;
  if (name == "final_min_fs") return f.final_min_fs;
  if (name == "wall_seconds") return f.wall_seconds;
  if (name == "eq18_trigger_time") return f.eq18_trigger_time;
  throw std::invalid_argument("unknown sweep figure '" + name + "'");
}

RunFigures run_figures(const RunData& run) {
  RunFigures f;
  f.units = detail::run_units(run);
  if (run.has_events) f.events = static_cast<double>(run.events.size());
  if (run.has_triggers) {
    std::set<int> moved;
    for (const auto& t : run.triggers) {
      moved.insert(t.particle);
      if (!(t.rain_time >= f.first_trigger_time)) f.first_trigger_time = t.rain_time;
    }
    f.moved = static_cast<double>(moved.size());
  }
  if (!run.timeseries.empty()) {
    double ke = 0;
    for (const auto& row : run.timeseries) ke = std::max(ke, row.kinetic_energy);
    f.max_kinetic_energy = ke;
    f.left = run.timeseries.back().left;
    f.final_min_fs = run.timeseries.back().min_factor_of_safety;
  }
  // Tail fits where the catalog allows one (at least 10 in the tail: the fits' own rule).
  try {
    std::vector<double> sizes;
    for (const auto& e : run.events) sizes.push_back(e.particles);
    const auto fit = stats::fit_discrete_power_law_mle(sizes);
    f.size_alpha = fit.alpha;
    f.size_alpha_err = fit.alpha_stderr;
  } catch (const std::exception&) {  // too few events, or all of one size
  }
  try {
    std::vector<double> times;
    for (const auto& t : run.triggers) times.push_back(t.rain_time);
    const auto fit = stats::fit_power_law_mle(stats::inter_event_intervals(times).positive);
    f.interval_alpha = fit.alpha;
    f.interval_alpha_err = fit.alpha_stderr;
  } catch (const std::exception&) {
  }
  if (run.info) f.wall_seconds = run.info->wall_seconds;
  // Eq. 18 holds for an isolated particle whose friction falls with time (trigger_vs_slope).
  const auto driver = detail::text_param(run, "friction_driver");
  const auto angle = detail::real_param(run, "slope_angle"), mass = detail::real_param(run, "mass"),
             g = detail::real_param(run, "gravity"), c = detail::real_param(run, "cohesion"),
             dry = detail::real_param(run, "static_friction_dry"),
             wet = detail::real_param(run, "static_friction_wet"),
             rate = detail::real_param(run, "lubrication_rate");
  if (driver && *driver == "time" && angle && mass && g && c && dry && wet && rate) {
    const double t = engine::trigger_time(*angle, *mass, *g, *c, *dry, *wet, *rate);
    if (std::isfinite(t)) f.eq18_trigger_time = t;
  }
  return f;
}

namespace {
std::vector<std::string> extra_names(const std::vector<SweepPoint>& points) {
  std::set<std::string> names;
  for (const auto& p : points)
    for (const auto& [name, value] : p.extra) names.insert(name);
  return {names.begin(), names.end()};
}

double value_of(const SweepPoint& p, const std::string& name, bool extra) {
  if (!extra) return figure(p.figures, name);
  for (const auto& [k, v] : p.extra)
    if (k == name) return v;
  return RunFigures::kNone;
}
}  // namespace

void write_sweep_csv(const std::filesystem::path& file, const std::vector<std::string>& varied,
                     const std::vector<SweepPoint>& points) {
  const std::vector<std::string> extras = extra_names(points);
  const std::filesystem::path temporary = file.string() + ".tmp";
  {
    std::ofstream out(temporary);
    if (!out) throw OutputError(file.string() + ": cannot write");
    out << "point";
    for (const auto& name : varied) out << ',' << name;
    out << ",seed,status,exit_code,reason";
    for (const auto& name : kFigures) out << ',' << name;
    for (const auto& name : extras) out << ',' << csv_text(name);
    out << '\n';
    for (const SweepPoint& p : points) {
      out << csv_text(p.name);
      for (const auto& name : varied) {
        std::string value;
        for (const auto& [k, v] : p.values)
          if (k == name) value = v;
        out << ',' << csv_text(value);
      }
      out << ',' << p.seed << ',' << p.status << ',' << p.exit_code << ',' << csv_text(p.reason);
      for (const auto& name : kFigures) out << ',' << format_number(figure(p.figures, name));
      for (const auto& name : extras) out << ',' << format_number(value_of(p, name, true));
      out << '\n';
    }
    out.flush();
    if (!out) throw OutputError(file.string() + ": write failed (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(temporary, file, ec);
  if (ec) throw OutputError(file.string() + ": " + ec.message());
}

PlotReport write_sweep_plots(const std::vector<std::string>& varied,
                             const std::vector<SweepPoint>& points, const PlotOptions& options) {
  detail::PlotSink sink(options);
  std::size_t completed = 0;
  for (const auto& p : points) completed += p.status == "completed";
  std::vector<Plotted> plotted = kPlotted;
  for (const auto& name : extra_names(points)) plotted.push_back({name, name + " (summary)", "", true});
  std::set<engine::Units> units;  // of the completed runs
  for (const auto& p : points)
    if (p.status == "completed") units.insert(p.figures.units);
  for (const std::string& parameter : varied) {
    const engine::ParamInfo* info = engine::find_param(parameter);
    const std::string x_unit = unit_suffix(info != nullptr ? info->unit : "", units);
    for (const auto& [name, axis, dimension, extra] : plotted) {
      // Groups: one curve per combination of the other varied parameters' values.
      std::map<std::string, std::map<double, std::vector<const SweepPoint*>>> groups;
      for (const SweepPoint& p : points) {
        if (p.status != "completed") continue;
        std::string group, text;
        for (const auto& [k, v] : p.values) {
          if (k == parameter) text = v;
          else group += (group.empty() ? "" : ", ") + k + " = " + v;
        }
        groups[group][std::stod(text)].push_back(&p);
      }
      detail::Plot plot;
      plot.name = name + "_vs_" + parameter;
      plot.description = axis + " against " + parameter + ": mean over seeds, 95 % t-interval";
      plot.dat.header("sweep: " + std::to_string(points.size()) + " points, " +
                      std::to_string(completed) + " completed");
      plot.dat.header("columns: the parameter, the mean over seeds, the half-width of the 95 % "
                      "t-interval (t_{0.975, n-1} s / sqrt(n); NaN for one seed), seeds used");
      std::string cmd;
      std::vector<std::pair<double, double>> eq18;
      // The data's extent: gnuplot warns about (and guesses at) an axis with no width.
      double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
      int line = 0;
      for (const auto& [group, by_value] : groups) {
        DatBlock block;
        block.title = group.empty() ? std::string("all points") : group;
        block.columns = {{parameter, {}}, {name + "_mean", {}}, {name + "_ci95", {}}, {"seeds", {}}};
        for (const auto& [x, at] : by_value) {
          std::vector<double> values;
          for (const SweepPoint* p : at) {
            values.push_back(value_of(*p, name, extra));
            if (name == "first_trigger_time" && parameter == "slope_angle" &&
                std::isfinite(p->figures.eq18_trigger_time))
              eq18.emplace_back(x, p->figures.eq18_trigger_time);
          }
          const stats::MeanInterval m = stats::mean_interval(values);
          if (m.n == 0) continue;
          x_lo = std::min(x_lo, x);
          x_hi = std::max(x_hi, x);
          const double half = std::isnan(m.half_width) ? 0.0 : m.half_width;
          y_lo = std::min(y_lo, m.mean - half);
          y_hi = std::max(y_hi, m.mean + half);
          block.columns[0].values.push_back(x);
          block.columns[1].values.push_back(m.mean);
          block.columns[2].values.push_back(std::isnan(m.half_width) ? 0.0 : m.half_width);
          block.columns[3].values.push_back(static_cast<double>(m.n));
        }
        if (block.rows() == 0) continue;
        const int index = plot.dat.add_block(std::move(block));
        cmd += std::string(cmd.empty() ? "plot " : ", \\\n     ") + detail::dat_ref(plot, index) +
               " using 1:2:3 with yerrorlines lt " + std::to_string(++line) + " lw 2 pt 7 title " +
               gp_quote(group.empty() ? "mean over seeds, 95 % t-interval" : group);
      }
      if (cmd.empty()) {
        sink.note(plot.name + ": skipped, no completed point has " + name);
        continue;
      }
      if (!eq18.empty()) {
        std::sort(eq18.begin(), eq18.end());
        eq18.erase(std::unique(eq18.begin(), eq18.end()), eq18.end());
        DatBlock block;
        block.title = "Eq. 18 for each point's parameters (isolated particle, constant mass)";
        block.columns = {{parameter, {}}, {"eq18_trigger_time", {}}};
        for (const auto& [x, t] : eq18) {
          block.columns[0].values.push_back(x);
          block.columns[1].values.push_back(t);
        }
        const int index = plot.dat.add_block(std::move(block));
        cmd += ", \\\n     " + detail::dat_ref(plot, index) +
               " using 1:2 with lines lt 8 lw 2.5 dt 2 title 'Eq. 18'";
      }
      plot.setup.push_back("set title " + gp_quote(axis + " vs " + parameter + " (" +
                                                   std::to_string(completed) + " runs)"));
      plot.setup.push_back("set xlabel " + gp_quote(parameter + x_unit));
      plot.setup.push_back("set ylabel " + gp_quote(axis + unit_suffix(dimension, units)));
      plot.setup.push_back("set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05");
      plot.setup.push_back("set key top right");
      const auto widen = [&](const char* axis, double lo, double hi) {
        if (hi - lo > 1e-12 * std::max(1.0, std::abs(hi))) return;
        const double d = std::max(1.0, std::abs(hi) * 0.1);
        plot.setup.push_back(std::string("set ") + axis + "range [" + format_number(lo - d) + ":" +
                             format_number(hi + d) + "]");
      };
      widen("x", x_lo, x_hi);
      widen("y", y_lo, y_hi);
      plot.plot_command = cmd;
      sink.emit(std::move(plot));
    }
  }
  return sink.finish();
}

}  // namespace rainslide::exporter
