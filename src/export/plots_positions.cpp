// Particle positions with the initial grid behind (Figs. 4, 8, 10) and an overlay of runs with the
// first as a grey reference (Fig. 12). Status is carried by the marker shape, not colour alone.
#include <algorithm>
#include <cmath>

#include "export/plot_builders.hpp"

namespace rainslide::exporter::detail {

namespace {

using engine::ParticleStatus;

std::string length_column(const RunData& run, const char* name) {
  return std::string(name) + "[" + column_unit(run_units(run), "length") + "]";
}

DatBlock particle_block(const RunData& run, std::string title, bool initial,
                        std::optional<ParticleStatus> status) {
  DatBlock b;
  b.title = std::move(title);
  b.columns.push_back({length_column(run, initial ? "x0" : "x"), {}});
  b.columns.push_back({length_column(run, initial ? "y0" : "y"), {}});
  b.columns.push_back({"id", {}});
  for (const auto& p : run.particles) {
    if (status && p.status != *status) continue;
    b.columns[0].values.push_back(initial ? p.x0 : p.x);
    b.columns[1].values.push_back(initial ? p.y0 : p.y);
    b.columns[2].values.push_back(p.id);
  }
  return b;
}

// The slope outline, x in [0, slope_length], y in [0, slope_width], when the run knows them, and
// explicit ranges around the slope and every drawn particle (autoscale would clip the outline),
// the y range reversed so the plot is oriented as the live map.
void slope_outline(Plot& plot, const std::vector<const RunData*>& runs) {
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
  const auto grow = [&](double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x_lo = std::min(x_lo, x);
    x_hi = std::max(x_hi, x);
    y_lo = std::min(y_lo, y);
    y_hi = std::max(y_hi, y);
  };
  for (const RunData* run : runs)
    for (const auto& p : run->particles) {
      grow(p.x0, p.y0);
      grow(p.x, p.y);
    }
  const RunData& run = *runs.front();
  const auto length = real_param(run, "slope_length");
  const auto width = real_param(run, "slope_width");
  if (length && width) {
    grow(0, 0);
    grow(*length, *width);
    plot.setup.push_back("set object 1 rectangle from 0,0 to " + gp_number(*length) + "," +
                         gp_number(*width) + " behind fillstyle empty border lc rgb '#606060' "
                         "dt 2 lw 1.5");
    plot.dat.header("slope: x in [0, " + format_number(*length) + "], y in [0, " +
                    format_number(*width) + "] (dashed outline)");
    const auto toe = real_param(run, "toe");
    if (toe && *toe >= 0)
      plot.setup.push_back("set arrow 1 from " + gp_number(*toe) + ",0 to " + gp_number(*toe) +
                           "," + gp_number(*width) + " nohead dt 3 lc rgb '#606060' lw 1.5");
  }
  if (!std::isfinite(x_lo)) return;
  const double margin = 0.03 * std::max({x_hi - x_lo, y_hi - y_lo, 1.0});
  plot.setup.push_back("set xrange [" + gp_number(x_lo - margin) + ":" + gp_number(x_hi + margin) +
                       "]");
  // y grows downwards, as on the live map (the slope seen from above, its top edge at y = 0).
  plot.setup.push_back("set yrange [" + gp_number(y_hi + margin) + ":" + gp_number(y_lo - margin) +
                       "]");
}

void position_axes(Plot& plot, const std::vector<Series>& series) {
  const PlotUnits units(series);
  units.add_note(plot, series);
  plot.setup.push_back("set xlabel " + gp_quote("x, downslope → " + units.axis("length")));
  plot.setup.push_back("set ylabel " +
                       gp_quote("y, across the slope, downwards ↓ " + units.axis("length")));
  plot.setup.push_back("set size ratio -1");
  // Below the map, so the map can use the whole width of a slide.
  plot.setup.push_back("set key outside bottom center horizontal");
  plot.setup.push_back("set grid front");
}

}  // namespace

void positions_plot(PlotSink& sink, const Series& s) {
  const std::vector<Series> series{s};
  const RunData& run = *s.run;
  if (run.particles.empty()) {
    sink.note(std::string("positions: skipped, ") +
              (run.has_particles ? "particles.csv has no rows" : "no particles.csv"));
    return;
  }
  Plot plot;
  plot.name = "positions";
  plot.description = "final particle positions over the initial grid (paper Figs. 4, 8, 10)";
  add_run_header(plot, series);
  std::string time = run.info ? " at rain time " + fmt(run.info->until, 6) + " " +
                                    axis_unit(run_units(run), "time")
                              : std::string();
  plot.setup.push_back("set title " + gp_quote(plot_title(series, "particle positions" + time)));
  position_axes(plot, series);
  slope_outline(plot, {&run});

  std::string cmd;
  const auto add = [&](DatBlock block, const std::string& style, const std::string& title) {
    const std::size_t n = block.rows();
    plot.dat.header(block.title + ": " + std::to_string(n) + " particles");
    if (n == 0) return;  // no empty blocks (they would shift the gnuplot index)
    const int index = plot.dat.add_block(std::move(block));
    cmd += std::string(cmd.empty() ? "plot " : ", \\\n     ") + gp_quote(plot.name + ".dat") +
           " index " + std::to_string(index) + " using 1:2 " + style + " title " +
           gp_quote(title + " (" + std::to_string(n) + ")");
  };
  add(particle_block(run, "initial grid", true, std::nullopt),
      "with points pt 6 ps 0.9 lc rgb '#b0b0b0'", "initial grid");
  add(particle_block(run, "resting", false, ParticleStatus::kResting),
      "with points pt 7 ps 0.8 lc rgb '#0072B2'", "resting");
  add(particle_block(run, "moving", false, ParticleStatus::kMoving),
      "with points pt 9 ps 1.2 lc rgb '#D55E00'", "moving");
  add(particle_block(run, "left the slope", false, ParticleStatus::kLeft),
      "with points pt 2 ps 1.0 lc rgb '#000000'", "left the slope");
  plot.plot_command = cmd;
  sink.emit(std::move(plot));
}

void compare_positions_plot(PlotSink& sink, const std::vector<Series>& series) {
  Plot plot;
  plot.name = "compare_positions";
  plot.description = "final positions of several runs, the first as grey reference (paper Fig. 12)";
  add_run_header(plot, series);
  plot.setup.push_back("set title " + gp_quote(plot_title(series, "particle positions")));
  position_axes(plot, series);
  std::string cmd;
  std::vector<const RunData*> drawn;
  for (const auto& s : series)
    if (!s.run->particles.empty()) drawn.push_back(s.run);
  if (!drawn.empty()) slope_outline(plot, drawn);
  for (std::size_t i = 0; i < series.size(); ++i) {
    const RunData& run = *series[i].run;
    const std::string who = series_label(series[i]) + PlotUnits(series).legend(i);
    if (run.particles.empty()) {
      plot.notes.push_back(who + ": no particles to draw");
      continue;
    }
    int left = 0;
    for (const auto& p : run.particles) left += p.status == ParticleStatus::kLeft ? 1 : 0;
    plot.dat.header(who + ": " + std::to_string(run.particles.size()) + " particles, " +
                    std::to_string(left) + " left the slope (not drawn)");
    const auto add = [&](std::optional<ParticleStatus> status, const std::string& style,
                         const std::string& title) {
      DatBlock b = particle_block(run, who + " " + (status ? particle_status_name(*status) : "all"),
                                  false, status);
      if (b.rows() == 0) return;
      const std::size_t n = b.rows();
      const int index = plot.dat.add_block(std::move(b));
      cmd += std::string(cmd.empty() ? "plot " : ", \\\n     ") + gp_quote(plot.name + ".dat") +
             " index " + std::to_string(index) + " using 1:2 " + style + " title " +
             gp_quote(title + " (" + std::to_string(n) + ")");
    };
    if (i == 0) {
      // The reference as a grey area: large filled discs for every particle still on the slope.
      DatBlock b;
      b.title = who + " on the slope (reference)";
      b.columns = {{length_column(run, "x"), {}}, {length_column(run, "y"), {}}, {"id", {}}};
      for (const auto& p : run.particles) {
        if (p.status == ParticleStatus::kLeft) continue;
        b.columns[0].values.push_back(p.x);
        b.columns[1].values.push_back(p.y);
        b.columns[2].values.push_back(p.id);
      }
      if (b.rows() > 0) {
        const std::size_t n = b.rows();
        const int index = plot.dat.add_block(std::move(b));
        cmd += std::string(cmd.empty() ? "plot " : ", \\\n     ") + gp_quote(plot.name + ".dat") +
               " index " + std::to_string(index) +
               " using 1:2 with points pt 7 ps 1.4 lc rgb '#c8c8c8' title " +
               gp_quote(who + " on the slope, grey area (" + std::to_string(n) + ")");
      }
    } else {
      const std::string lt = std::to_string(i);
      add(ParticleStatus::kResting, "with points lt " + lt + " pt 7 ps 0.8", who + " resting");
      add(ParticleStatus::kMoving, "with points lt " + lt + " pt 9 ps 1.2", who + " moving");
    }
  }
  if (plot.dat.blocks() == 0) {
    sink.note("compare_positions: skipped, no run has particles on the slope");
    return;
  }
  plot.plot_command = cmd;
  sink.emit(std::move(plot));
}

}  // namespace rainslide::exporter::detail
