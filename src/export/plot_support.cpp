// The plot sink (write, render, report) and the header/title/format helpers shared by the plots.
#include "export/plot_support.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <system_error>

#include "engine/units.hpp"
#include "export/gnuplot_process.hpp"

namespace rainslide::exporter::detail {

namespace fs = std::filesystem;

PlotSink::PlotSink(const PlotOptions& options) : options_(options) {
  if (options_.out_dir.empty()) throw std::runtime_error("plots: no output folder given");
  std::error_code ec;
  fs::create_directories(options_.out_dir, ec);
  if (ec || !fs::is_directory(options_.out_dir))
    throw std::runtime_error("plots: cannot create output folder " + options_.out_dir.string() +
                             (ec ? ": " + ec.message() : std::string()));
  // access(W_OK) says yes to root even on a read-only mount: try a real file instead.
  const fs::path probe = options_.out_dir / ".rainslide-write-probe";
  {
    std::ofstream out(probe);
    if (!out || !(out << "x") || !(out.flush()))
      throw std::runtime_error("plots: output folder " + options_.out_dir.string() +
                               " is not writable");
  }
  fs::remove(probe, ec);

  if (!options_.render) return;
  if (options_.gnuplot) {
    if (auto p = find_program(options_.gnuplot->string(), "")) {
      gnuplot_ = *p;
    } else {
      gnuplot_problem_ = "gnuplot '" + options_.gnuplot->string() +
                         "' not found or not executable";
    }
  } else {
    gnuplot_ = find_gnuplot();
    if (!gnuplot_) gnuplot_problem_ = "gnuplot not found on PATH";
  }
}

void PlotSink::emit(Plot plot) {
  for (const auto& n : plot.notes) plot.dat.header("note: " + n);
  add_note_labels(plot);
  fit_key_width(plot);
  const fs::path dat = options_.out_dir / (plot.name + ".dat");
  const fs::path gp = options_.out_dir / (plot.name + ".gp");
  plot.dat.write(dat);
  report_.written.push_back(dat);
  GnuplotScript script(plot.name, plot.description, options_.style);
  for (const auto& line : plot.setup) script.line(line);
  script.line(plot.plot_command);
  script.write(gp);
  report_.written.push_back(gp);
  for (const auto& n : plot.notes) report_.notes.push_back(plot.name + ": " + n);

  if (!gnuplot_) return;
  report_.rendered = true;
  const fs::path png = options_.out_dir / (plot.name + ".png");
  std::error_code ec;
  fs::remove(png, ec);  // so a stale picture is never mistaken for a fresh one
  const GnuplotRun run = run_gnuplot(*gnuplot_, options_.out_dir, plot.name + ".gp",
                                     options_.gnuplot_timeout);
  std::string said = run.output;
  if (said.size() > 600) said = said.substr(0, 600) + " ...";
  while (!said.empty() && (said.back() == '\n' || said.back() == '\r')) said.pop_back();
  if (!run.ok) {
    report_.notes.push_back(plot.name + ": not rendered: " + run.error +
                            (said.empty() ? std::string() : "; gnuplot said: " + said));
    return;
  }
  if (!said.empty()) report_.notes.push_back(plot.name + ": gnuplot said: " + said);
  if (fs::exists(png, ec) && fs::file_size(png, ec) > 0) {
    report_.written.push_back(png);
  } else {
    report_.notes.push_back(plot.name + ": gnuplot exited normally but wrote no " +
                            png.filename().string());
  }
}

PlotReport PlotSink::finish() {
  if (!options_.render) {
    report_.notes.push_back("rendering switched off; " + render_instructions(options_.out_dir));
  } else if (!gnuplot_) {
    report_.notes.push_back(gnuplot_problem_ + ": data and scripts written, no PNG; " +
                            render_instructions(options_.out_dir));
  }
  return report_;
}

std::vector<std::string> run_header(const RunData& run) {
  std::vector<std::string> lines;
  lines.push_back("scenario: " + run.scenario());
  lines.push_back("seed: " + std::to_string(run.seed()));
  lines.push_back("version: " + run.version());
  lines.push_back("run folder: " + run.folder.string());
  const bool recorded = run.info && run.info->params.count("units") > 0;
  lines.push_back("units: " + std::string(engine::units_name(run_units(run))) +
                  (recorded ? ""
                            : " (run.json names none: a folder from before units were "
                              "recorded, read as model units)"));
  if (run.info && !run.info->reading.empty()) lines.push_back("reading: " + run.info->reading);
  if (run.info) {
    lines.push_back("until: " + format_number(run.info->until) + "  status: " + run.info->status +
                    "  steps: " + std::to_string(run.info->steps));
    std::string params = "params:";
    for (const auto& [name, value] : run.info->params) {
      std::string item = " " + name + "=";
      if (const auto* r = std::get_if<double>(&value)) item += format_number(*r);
      else if (const auto* b = std::get_if<bool>(&value)) item += *b ? "true" : "false";
      else item += std::get<std::string>(value);
      if (params.size() + item.size() > 110) {
        lines.push_back(params);
        params = "params:";
      }
      params += item;
    }
    if (params != "params:") lines.push_back(params);
  } else {
    lines.push_back("run.json missing: parameters unknown");
  }
  return lines;
}

void add_run_header(Plot& plot, const std::vector<Series>& series) {
  plot.dat.header("rainslide plot '" + plot.name + "': " + plot.description);
  for (std::size_t i = 0; i < series.size(); ++i) {
    const std::string prefix =
        series.size() > 1 ? "run " + std::to_string(i + 1) + " (" + series_label(series[i]) + ") "
                          : std::string();
    for (const auto& line : run_header(*series[i].run)) plot.dat.header(prefix + line);
  }
}

std::string run_name(const RunData& run) {
  return run.scenario() + " (seed " + std::to_string(run.seed()) + ")";
}

std::string series_label(const Series& series) {
  return series.label.empty() ? run_name(*series.run) : series.label;
}

std::string plot_title(const std::vector<Series>& series, std::string_view what) {
  std::string t;
  for (std::size_t i = 0; i < series.size(); ++i) {
    if (i > 0) t += " vs ";
    if (!series[i].label.empty() && series.size() > 1) t += series[i].label + ": ";
    t += run_name(*series[i].run);
  }
  return t + ": " + std::string(what);
}

std::string fmt(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  return buffer;
}

std::string pm(double value, double error, int digits) {
  return fmt(value, digits) + " ± " + fmt(error, 2);
}

std::optional<double> real_param(const RunData& run, std::string_view name) {
  if (!run.info) return std::nullopt;
  const auto it = run.info->params.find(std::string(name));
  if (it == run.info->params.end()) return std::nullopt;
  if (const auto* r = std::get_if<double>(&it->second)) return *r;
  return std::nullopt;
}

std::optional<std::string> text_param(const RunData& run, std::string_view name) {
  if (!run.info) return std::nullopt;
  const auto it = run.info->params.find(std::string(name));
  if (it == run.info->params.end()) return std::nullopt;
  if (const auto* t = std::get_if<std::string>(&it->second)) return *t;
  return std::nullopt;
}

engine::Units run_units(const RunData& run) {
  return text_param(run, "units") == "cgs" ? engine::Units::kCgs : engine::Units::kModel;
}

std::string axis_unit(engine::Units units, std::string_view dimension) {
  if (dimension.empty()) return {};
  if (units == engine::Units::kCgs) return engine::unit_label(units, dimension);
  const bool word = std::all_of(dimension.begin(), dimension.end(),
                                [](char c) { return std::isalpha(static_cast<unsigned char>(c)); });
  return word ? std::string("model units") : std::string(dimension) + ", model units";
}

std::string column_unit(engine::Units units, std::string_view dimension) {
  if (dimension.empty()) return {};
  return units == engine::Units::kCgs ? engine::unit_label(units, dimension) : "model_units";
}

PlotUnits::PlotUnits(const std::vector<Series>& series) {
  for (const auto& s : series) units_.push_back(run_units(*s.run));
  mixed_ = std::adjacent_find(units_.begin(), units_.end(), std::not_equal_to<>()) != units_.end();
}

std::string PlotUnits::axis(std::string_view dimension) const {
  if (dimension.empty() || units_.empty()) return {};
  if (!mixed_) return "[" + axis_unit(units_.front(), dimension) + "]";
  return "[" + axis_unit(engine::Units::kCgs, dimension) + " or " +
         axis_unit(engine::Units::kModel, dimension) + ": see the legend]";
}

std::string PlotUnits::legend(std::size_t i) const {
  if (!mixed_) return {};
  return units_[i] == engine::Units::kCgs ? " [cgs]" : " [model units]";
}

std::string PlotUnits::column(std::size_t i, std::string_view name,
                              std::string_view dimension) const {
  if (dimension.empty()) return std::string(name);
  return std::string(name) + "[" + column_unit(units_[i], dimension) + "]";
}

void PlotUnits::add_note(Plot& plot, const std::vector<Series>& series) const {
  if (!mixed_) return;
  std::string text = "the runs are in different units (";
  for (std::size_t i = 0; i < series.size(); ++i)
    text += (i > 0 ? "; " : "") + series_label(series[i]) + ": " +
            std::string(engine::units_name(units_[i]));
  text += "): their numbers are not on one scale";
  plot.notes.push_back(text);
}

std::vector<std::string> clock_setup(Clock default_clock, const std::string& time_unit) {
  const std::string unit = time_unit.empty() ? std::string() : " " + time_unit;
  return {
      std::string("if (!exists(\"clock\")) clock = \"") + clock_name(default_clock) + "\"",
      "xcol = (clock eq \"dynamics\") ? 2 : 1",
      "set xlabel ((clock eq \"dynamics\") ? " + gp_quote("dynamics time" + unit) + " : " +
          gp_quote("rain time" + unit) + ")",
  };
}

std::vector<int> add_timeseries_blocks(Plot& plot, const std::vector<Series>& series,
                                       const std::vector<Column>& extra) {
  const PlotUnits units(series);
  std::vector<int> index;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const Series& s = series[i];
    const auto& rows = s.run->timeseries;
    if (rows.empty()) {
      plot.notes.push_back(
          series_label(s) + ": " +
          (s.run->has_timeseries ? "timeseries.csv has no rows" : "no timeseries.csv"));
      index.push_back(-1);
      continue;
    }
    DatBlock block;
    block.title = series_label(s) + ", one row per timeseries.csv row";
    block.columns.push_back({units.column(i, "rain_time", "time"), {}});
    block.columns.push_back({units.column(i, "dynamics_time", "time"), {}});
    for (const auto& c : extra) block.columns.push_back({units.column(i, c.name, c.dimension), {}});
    for (auto& c : block.columns) c.values.reserve(rows.size());
    for (std::size_t r = 0; r < rows.size(); ++r) {
      block.columns[0].values.push_back(rows[r].rain_time);
      block.columns[1].values.push_back(rows[r].dynamics_time);
      for (std::size_t k = 0; k < extra.size(); ++k)
        block.columns[2 + k].values.push_back(extra[k].get ? extra[k].get(rows[r])
                                                           : extra[k].get_at(rows, r));
    }
    index.push_back(plot.dat.add_block(std::move(block)));
  }
  return index;
}

bool any_block(const std::vector<int>& index) {
  return std::any_of(index.begin(), index.end(), [](int i) { return i >= 0; });
}

std::string dat_ref(const Plot& plot, int index) {
  return gp_quote(plot.name + ".dat") + " index " + std::to_string(index);
}

void begin_timeseries(Plot& plot, PlotSink& sink, const std::vector<Series>& series,
                      const std::string& what) {
  add_run_header(plot, series);
  timeseries_axes(plot, sink, series, what);
}

void timeseries_axes(Plot& plot, PlotSink& sink, const std::vector<Series>& series,
                     const std::string& what) {
  const PlotUnits units(series);
  units.add_note(plot, series);
  const auto clock = clock_setup(sink.options().clock, units.axis("time"));
  plot.setup.insert(plot.setup.end(), clock.begin(), clock.end());
  plot.setup.push_back("set title " + gp_quote(plot_title(series, what)));
}

void skip_timeseries(PlotSink& sink, const Plot& plot) {
  std::string why = plot.name + ": skipped, no time series to plot";
  for (const auto& n : plot.notes) why += "; " + n;
  sink.note(why);
}

std::string clock_x(double rain_time, double dynamics_time) {
  return "((clock eq \"dynamics\") ? " + gp_number(dynamics_time) + " : " + gp_number(rain_time) +
         ")";
}

double time_of(const TimeseriesRow& o, Clock clock) {
  return clock == Clock::kRain ? o.rain_time : o.dynamics_time;
}
double time_of(const engine::TriggerRecord& t, Clock clock) {
  return clock == Clock::kRain ? t.rain_time : t.dynamics_time;
}
const char* clock_name(Clock clock) { return clock == Clock::kRain ? "rain" : "dynamics"; }

int key_shrink(const Plot& plot) {
  // gnuplot sizes the key box from an average glyph width that overestimates proportional fonts
  // by up to ~7 glyphs: long legends (the fit results) would overflow the graph.
  std::size_t longest = 0;
  const std::string& cmd = plot.plot_command;
  for (std::size_t at = cmd.find("title '"); at != std::string::npos;
       at = cmd.find("title '", at + 1)) {
    std::size_t chars = 0;
    for (std::size_t k = at + 7; k < cmd.size() && cmd[k] != '\''; ++k)
      chars += (static_cast<unsigned char>(cmd[k]) & 0xC0) != 0x80 ? 1 : 0;  // UTF-8 code points
    longest = std::max(longest, chars);
  }
  // Measured on pngcairo at 14-16 pt; a short legend ("Sim 1") has no such excess and keeps its
  // width (shrunk, its text would cross the box).
  return -static_cast<int>(std::min<std::size_t>(7, longest / 6));
}

void fit_key_width(Plot& plot) {
  // A key outside the graph has the room (or set its own width): leave it as it is.
  for (const auto& line : plot.setup)
    if (line.rfind("set key outside", 0) == 0) return;
  plot.setup.push_back("set key width " + std::to_string(key_shrink(plot)));
}

void add_note_labels(Plot& plot) {
  if (plot.notes.empty()) return;
  // Below the x label, in a bottom margin grown to fit, so a note never hides data.
  const std::size_t n = plot.notes.size();
  plot.setup.push_back("set bmargin " + gp_number(4.0 + 1.2 * static_cast<double>(n)));
  for (std::size_t i = 0; i < n; ++i) {
    std::string text = "note: " + plot.notes[i];
    if (text.size() > 150) text = text.substr(0, 147) + "...";
    plot.setup.push_back("set label " + std::to_string(900 + i) + " " + gp_quote(text) +
                         " at screen 0.01, character " + gp_number(0.8 + 1.2 * static_cast<double>(n - 1 - i)) +
                         " left front font \",12\" tc rgb \"#A00000\"");
  }
}

}  // namespace rainslide::exporter::detail

namespace rainslide::exporter {

std::string render_instructions(const std::filesystem::path& dir) {
  return "to render them later: cd '" + dir.string() +
         "' && for f in *.gp; do gnuplot \"$f\"; done   (needs gnuplot, e.g. apt-get install "
         "gnuplot-nox)";
}

}  // namespace rainslide::exporter
