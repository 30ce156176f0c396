// Distributions with their fits, all computed by rainslide::stats: kinetic energy (Figs. 6, 16),
// trigger intervals (Figs. 7, 17), event sizes with the b-value, trigger time vs slope (Fig. 3b).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "export/plot_builders.hpp"
#include "stats/autocorrelation.hpp"
#include "stats/event_statistics.hpp"
#include "stats/fit_exponential.hpp"
#include "stats/fit_power_law.hpp"
#include "stats/fit_power_law_discrete.hpp"
#include "stats/histogram.hpp"
#include "stats/insufficient_data.hpp"

namespace rainslide::exporter::detail {

namespace {

std::vector<double> as_doubles(const std::vector<std::size_t>& v) {
  return std::vector<double>(v.begin(), v.end());
}

// The histogram as a block: bin_lo bin_hi centre count density.
// `x_unit` ("[erg]", "" for counts of particles) follows the x names; the density is per x_unit.
DatBlock histogram_block(const stats::Histogram& h, std::string title, const std::string& x_name,
                         const std::string& x_unit = "") {
  DatBlock b;
  b.title = std::move(title);
  b.columns.push_back({x_name + "_bin_lo" + x_unit, {h.edges.begin(), h.edges.end() - 1}});
  b.columns.push_back({x_name + "_bin_hi" + x_unit, {h.edges.begin() + 1, h.edges.end()}});
  b.columns.push_back({x_name + "_centre" + x_unit, h.centres});
  b.columns.push_back({"count", as_doubles(h.counts)});
  b.columns.push_back({"density", h.density});
  return b;
}

// "[erg]" / "[model_units]" for a .dat column of one run.
std::string column_bracket(const RunData& run, std::string_view dimension) {
  std::string b = "[";  // not "[" + string: GCC 12 warns (-Wrestrict, a false positive)
  b += column_unit(run_units(run), dimension);
  return b + "]";
}

std::string histogram_summary(const stats::Histogram& h) {
  return std::string(h.scale == stats::BinScale::kLinear ? "linear" : "logarithmic") + " bins: " +
         std::to_string(h.bins()) + " over [" + format_number(h.edges.front()) + ", " +
         format_number(h.edges.back()) + "], n_total=" + std::to_string(h.n_total) +
         " underflow=" + std::to_string(h.underflow) + " overflow=" + std::to_string(h.overflow);
}

// "67%": the share of the sample inside a fit's tail or window, for legends.
std::string percent(double fraction) { return fmt(100.0 * fraction, 3) + "%"; }

// A legend line with no sample drawn (text only).
std::string key_text(const std::string& text) {
  return ", \\\n     keyentry with lines lt nodraw title " + gp_quote(text);
}


// Fig. 17's fits for one run's intervals, as header lines, gnuplot constants and legend text.
struct IntervalFits {
  std::optional<stats::PowerLawLsFit> ls_density, ls_count;
  std::optional<stats::PowerLawGoodnessOfFit> gof;  // fit always set when this is
  std::optional<stats::PowerLawFit> mle;
  std::optional<stats::PowerLawVsExponential> vs_exp;
  std::optional<stats::PowerLawVsLognormal> vs_lognormal;
};

}  // namespace

void energy_distribution_plot(PlotSink& sink, const Series& s) {
  const std::vector<Series> series{s};
  Plot plot;
  plot.name = "energy_distribution";
  plot.description = "kinetic-energy distribution, semi-log, exponential fits (paper Figs. 6, 16)";
  add_run_header(plot, series);
  std::vector<double> samples;
  for (const auto& o : s.run->timeseries)
    if (o.kinetic_energy > 0) samples.push_back(o.kinetic_energy);
  plot.dat.header("samples: kinetic_energy of every timeseries.csv row with kinetic_energy > 0 (" +
                  std::to_string(samples.size()) + " of " +
                  std::to_string(s.run->timeseries.size()) + " rows; quiet rows are left out)");
  stats::Histogram h;
  try {
    h = stats::linear_histogram_auto(samples, sink.options().energy_bins);
  } catch (const std::exception& e) {
    sink.note(plot.name + ": skipped, cannot build the histogram of " +
              std::to_string(samples.size()) + " positive kinetic-energy samples: " + e.what());
    return;
  }
  plot.dat.header("histogram: " + histogram_summary(h));
  const int index = plot.dat.add_block(histogram_block(
      h, "kinetic-energy histogram", "kinetic_energy", column_bracket(*s.run, "energy")));

  const auto ls = try_fit(plot, "exponential least-squares fit",
                          [&] { return stats::fit_exponential_least_squares(h); });
  const auto mle = try_fit(plot, "exponential maximum-likelihood fit",
                           [&] { return stats::fit_exponential_mle(samples, h, {}); });
  // The samples are consecutive steps, mostly of the same avalanches: strongly correlated, so
  // the MLE's lambda / sqrt(n) (which assumes independent samples) is too small by sqrt(tau_int).
  const auto tau = try_fit(plot, "autocorrelation time of the kinetic energy",
                           [&] { return stats::integrated_autocorrelation_time(samples); });
  const double inflation = tau ? std::sqrt(tau->tau_int) : NAN;
  if (ls)
    plot.dat.header("fit exponential_ls: f(x) = a exp(b x); method='" + ls->method +
                    "' a=" + format_number(ls->a) + " a_stderr=" + format_number(ls->a_stderr) +
                    " b=" + format_number(ls->b) + " b_stderr=" + format_number(ls->b_stderr) +
                    " r_squared=" + format_number(ls->r_squared) + " n=" + std::to_string(ls->n) +
                    " n_skipped=" + std::to_string(ls->n_skipped) + " window=[" +
                    format_number(ls->x_lo) + ", " + format_number(ls->x_hi) + "]");
  if (mle)
    plot.dat.header("fit exponential_mle: f(x) = a exp(b x), b = -lambda; method='" + mle->method +
                    "' lambda=" + format_number(mle->lambda) +
                    " lambda_stderr=" + format_number(mle->lambda_stderr) +
                    " b=" + format_number(mle->b) + " b_stderr=" + format_number(mle->b_stderr) +
                    " a=" + (mle->a ? format_number(*mle->a) : "none") +
                    " a_stderr=" + (mle->a_stderr ? format_number(*mle->a_stderr) : "none") +
                    " n=" + std::to_string(mle->n) + " n_below=" + std::to_string(mle->n_below) +
                    " tail_fraction=" + format_number(mle->tail_fraction) + " window=[" +
                    format_number(mle->x_min) + ", " + format_number(mle->x_max) +
                    "] log_likelihood=" + format_number(mle->log_likelihood) +
                    " lambda_stderr_corrected=" +
                    (tau ? format_number(mle->lambda_stderr * inflation) : "none") +
                    " a_stderr_corrected=" +
                    (tau && mle->a_stderr ? format_number(*mle->a_stderr * inflation) : "none"));
  if (tau)
    plot.dat.header("autocorrelation: consecutive samples are correlated: tau_int = " +
                    format_number(tau->tau_int) + " steps, n_eff = " +
                    format_number(tau->n_eff) + "; method='" + tau->method +
                    "' tau_int_stderr=" + format_number(tau->tau_int_stderr) +
                    " window=" + std::to_string(tau->window) + " n=" + std::to_string(tau->n) +
                    " (the samples in time order; *_stderr_corrected = *_stderr sqrt(tau_int): "
                    "stderr corrected for autocorrelation, *_stderr assumes independent samples)");
  else
    plot.dat.header("autocorrelation: not determined (see the note); the MLE errors assume "
                    "independent samples and are too small for correlated steps");

  plot.setup.push_back("set title " + gp_quote(plot_title(series, "kinetic-energy distribution")));
  plot.setup.push_back("set xlabel " +
                       gp_quote("kinetic energy " + PlotUnits(series).axis("energy")));
  plot.setup.push_back("set ylabel 'frequency (steps per bin)'");
  plot.setup.push_back("set logscale y");
  {
    // The y range follows the data, so a fit line cannot squash them into the top of the plot.
    std::size_t lo = 0, hi = 0;
    for (const std::size_t c : h.counts) {
      if (c == 0) continue;
      lo = lo == 0 ? c : std::min(lo, c);
      hi = std::max(hi, c);
    }
    if (hi > 0)
      plot.setup.push_back("set yrange [" + gp_number(0.3 * static_cast<double>(lo)) + ":" +
                           gp_number(3.0 * static_cast<double>(hi)) + "]");
  }
  plot.setup.push_back("set format x '%g'");
  plot.setup.push_back("set format y '%g'");
  plot.setup.push_back("set key bottom left");
  plot.setup.push_back("set samples 500");
  std::string cmd = "plot " + dat_ref(plot, index) +
                    " using 3:($4 > 0 ? $4 : NaN) with points lt 7 pt 7 ps 1.3 title " +
                    gp_quote("histogram (" + std::to_string(samples.size()) + " steps, " +
                             std::to_string(h.bins()) + " bins)");
  if (ls) {
    plot.setup.push_back("a_ls = " + gp_number(ls->a) + "; b_ls = " + gp_number(ls->b));
    plot.setup.push_back("lo_ls = " + gp_number(ls->x_lo) + "; hi_ls = " + gp_number(ls->x_hi));
    plot.setup.push_back("f_ls(x) = (x >= lo_ls && x <= hi_ls) ? a_ls * exp(b_ls * x) : NaN");
    cmd += ", \\\n     f_ls(x) with lines lt 1 lw 2.5 title " +
           gp_quote("paper-style LS: a = " + pm(ls->a, ls->a_stderr) + ", b = " +
                    pm(ls->b, ls->b_stderr) + " (n = " + std::to_string(ls->n) + " bins)");
  }
  if (mle && mle->a) {
    plot.setup.push_back("a_mle = " + gp_number(*mle->a) + "; b_mle = " + gp_number(mle->b));
    plot.setup.push_back("lo_mle = " + gp_number(h.edges.front()) + "; hi_mle = " +
                         gp_number(mle->x_max));
    plot.setup.push_back("f_mle(x) = (x >= lo_mle && x <= hi_mle) ? a_mle * exp(b_mle * x) : NaN");
    cmd += ", \\\n     f_mle(x) with lines lt 2 dt 2 lw 2.5 title " +
           gp_quote("MLE: a = " + pm(*mle->a, mle->a_stderr.value_or(NAN)) + ", b = -λ = " +
                    pm(mle->b, mle->b_stderr) + " (n = " + std::to_string(mle->n) + ", " +
                    percent(mle->tail_fraction) + " of the sample)");
    if (tau)
      cmd += key_text("    consecutive samples are correlated: tau_int = " + fmt(tau->tau_int, 3) +
                      " steps, n_eff = " + std::to_string(std::llround(tau->n_eff))) +
             key_text("    stderr corrected for autocorrelation: b = -λ = " +
                      pm(mle->b, mle->b_stderr * inflation) + " (naive ± " +
                      fmt(mle->b_stderr, 2) + ")");
  }
  plot.plot_command = cmd;
  sink.emit(std::move(plot));
}

void trigger_intervals_plot(PlotSink& sink, const std::vector<Series>& series,
                            const std::string& name) {
  const Clock clock = sink.options().interval_clock;
  Plot plot;
  plot.name = name;
  plot.description = "distribution of the intervals between trigger times, log-log, power-law "
                     "fits (paper Figs. 7, 17)";
  add_run_header(plot, series);
  plot.dat.header(std::string("intervals between consecutive triggers.csv rows on the ") +
                  clock_name(clock) +
                  " clock; zero intervals (simultaneous triggers) are counted and left out; "
                  "y = density = count / (n_positive * bin width)");
  const PlotUnits units(series);
  units.add_note(plot, series);
  plot.setup.push_back("set title " + gp_quote(plot_title(series, "trigger-interval distribution")));
  plot.setup.push_back("set xlabel " +
                       gp_quote(std::string("interval between triggers, ") + clock_name(clock) +
                                " clock " + units.axis("time")));
  plot.setup.push_back("set ylabel " + gp_quote("frequency density " + units.axis("1/time")));
  plot.setup.push_back("set logscale xy");
  plot.setup.push_back("set format x '%g'");
  plot.setup.push_back("set format y '%g'");
  // One run: the fits' legend fits bottom left; several runs need the room outside.
  if (series.size() > 1) {
    const std::size_t entries = 3 * series.size();  // histogram and two fits per run
    plot.setup.push_back("set key at screen 0.5, screen 0.01 center bottom vertical maxrows " +
                         std::to_string(entries));
    plot.setup.push_back("set bmargin " + std::to_string(4 + (13 * entries + 9) / 10));
  } else {
    plot.setup.push_back("set key bottom left");
  }
  plot.setup.push_back("set samples 500");
  std::string cmd;
  const bool single = series.size() == 1;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const Series& s = series[i];
    const std::string who = single ? std::string() : series_label(s) + units.legend(i) + ": ";
    const std::string sfx = std::to_string(i + 1);
    const std::string lt = std::to_string(i + 1);
    std::vector<double> times;
    times.reserve(s.run->triggers.size());
    for (const auto& t : s.run->triggers) times.push_back(time_of(t, clock));
    stats::InterEventIntervals iv;
    try {
      iv = stats::inter_event_intervals(times);
    } catch (const std::exception& e) {
      plot.notes.push_back(who + "no intervals: " + std::to_string(times.size()) +
                           " triggers (" + e.what() + ")");
      continue;
    }
    plot.dat.header(who + "triggers=" + std::to_string(times.size()) +
                    " intervals=" + std::to_string(iv.intervals.size()) +
                    " zero_intervals=" + std::to_string(iv.zero_count) +
                    " positive=" + std::to_string(iv.positive.size()));
    stats::Histogram h;
    try {
      h = stats::log_histogram_auto(iv.positive, sink.options().interval_bins);
    } catch (const std::exception& e) {
      plot.notes.push_back(who + "cannot bin " + std::to_string(iv.positive.size()) +
                           " positive intervals: " + e.what());
      continue;
    }
    plot.dat.header(who + "histogram: " + histogram_summary(h));
    const int index = plot.dat.add_block(histogram_block(
        h, who + "trigger-interval histogram", "interval", column_bracket(*s.run, "time")));

    IntervalFits f;
    const auto attempt = [&](const std::string& what, auto&& fn) {
      try_fit(plot, who + what, [&] {
        fn();
        return true;
      });
    };
    attempt("power-law least-squares fit (density)", [&] {
      f.ls_density = stats::fit_power_law_least_squares(h, {stats::HistogramValue::kDensity, 3});
    });
    attempt("power-law least-squares fit (counts)", [&] {
      f.ls_count = stats::fit_power_law_least_squares(h, {stats::HistogramValue::kCount, 3});
    });
    attempt("power-law maximum-likelihood fit", [&] {
      const std::size_t boot = sink.options().power_law_bootstrap;
      if (boot > 0) {
        f.gof = stats::power_law_goodness_of_fit(iv.positive, {}, {boot, s.run->seed()});
        f.mle = f.gof->fit;
      } else {
        f.mle = stats::fit_power_law_mle(iv.positive, {});
      }
    });
    if (f.mle) {
      attempt("likelihood ratio vs exponential",
              [&] { f.vs_exp = stats::compare_power_law_exponential(iv.positive, *f.mle); });
      attempt("likelihood ratio vs lognormal",
              [&] { f.vs_lognormal = stats::compare_power_law_lognormal(iv.positive, *f.mle); });
    }
    const auto ls_line = [&](const char* tag, const stats::PowerLawLsFit& ls) {
      plot.dat.header(who + "fit " + tag + ": f(x) = a x^b; method='" + ls.method +
                      "' a=" + format_number(ls.a) + " a_stderr=" + format_number(ls.a_stderr) +
                      " b=" + format_number(ls.b) + " b_stderr=" + format_number(ls.b_stderr) +
                      " r_squared=" + format_number(ls.r_squared) + " n=" + std::to_string(ls.n) +
                      " n_skipped=" + std::to_string(ls.n_skipped) + " window=[" +
                      format_number(ls.x_lo) + ", " + format_number(ls.x_hi) + "]");
    };
    if (f.ls_density) ls_line("power_law_ls_density", *f.ls_density);
    if (f.ls_count) ls_line("power_law_ls_count", *f.ls_count);
    if (f.mle)
      plot.dat.header(who + "fit power_law_mle: p(x) = (alpha-1)/x_min (x/x_min)^-alpha; method='" +
                      f.mle->method + "' alpha=" + format_number(f.mle->alpha) +
                      " alpha_stderr=" + format_number(f.mle->alpha_stderr) +
                      " x_min=" + format_number(f.mle->x_min) + " window=[" +
                      format_number(f.mle->x_min) + ", " + format_number(f.mle->x_max) +
                      "] n=" + std::to_string(f.mle->n) + " n_total=" +
                      std::to_string(f.mle->n_total) +
                      " tail_fraction=" + format_number(f.mle->tail_fraction) +
                      " ks=" + format_number(f.mle->ks_distance) +
                      " candidates=" + std::to_string(f.mle->candidates));
    if (f.gof)
      plot.dat.header(who + "goodness of fit: method='" + f.gof->method + "' p=" +
                      format_number(f.gof->p_value) + " n_bootstrap=" +
                      std::to_string(f.gof->n_bootstrap) + " n_failed=" +
                      std::to_string(f.gof->n_failed) + " seed=" + std::to_string(f.gof->seed));
    else if (f.mle)
      plot.dat.header(who + "goodness of fit: not computed (power_law_bootstrap = 0)");
    const auto vuong_line = [&](const char* tag, const stats::VuongTest& t) {
      plot.dat.header(who + "likelihood ratio power law vs " + tag + ": method='" + t.method +
                      "' R=" + format_number(t.log_likelihood_ratio) +
                      " normalized=" + format_number(t.normalized_ratio) +
                      " p=" + format_number(t.p_value) + " n=" + std::to_string(t.n) +
                      " (R > 0 favours the power law)");
    };
    if (f.vs_exp) vuong_line("exponential", f.vs_exp->test);
    if (f.vs_lognormal) vuong_line("lognormal", f.vs_lognormal->test);

    cmd += std::string(cmd.empty() ? "plot " : ", \\\n     ") + dat_ref(plot, index) +
           " using 3:($5 > 0 ? $5 : NaN) with points lt " + lt + " ps 1.4 title " +
           gp_quote(who + "histogram (" + std::to_string(iv.positive.size()) + " intervals, " +
                    std::to_string(h.bins()) + " log bins)");
    if (f.ls_density) {
      const auto& ls = *f.ls_density;
      plot.setup.push_back("a_ls" + sfx + " = " + gp_number(ls.a) + "; b_ls" + sfx + " = " +
                           gp_number(ls.b));
      plot.setup.push_back("f_ls" + sfx + "(x) = (x >= " + gp_number(ls.x_lo) + " && x <= " +
                           gp_number(ls.x_hi) + ") ? a_ls" + sfx + " * x**b_ls" + sfx + " : NaN");
      cmd += ", \\\n     f_ls" + sfx + "(x) with lines lt " + lt + " lw 2.5 title " +
             gp_quote(who + "paper-style LS: a = " + pm(ls.a, ls.a_stderr) + ", b = " +
                      pm(ls.b, ls.b_stderr) + " (n = " + std::to_string(ls.n) + " bins)");
    }
    if (f.mle) {
      const auto& m = *f.mle;
      // The tail model drawn on the density scale of the histogram: the tail holds n/n_total of
      // the samples, so its density is (n/n_total) (alpha-1)/x_min (x/x_min)^-alpha.
      const double scale =
          static_cast<double>(m.n) / static_cast<double>(m.n_total) * (m.alpha - 1.0) / m.x_min;
      plot.setup.push_back("c_ml" + sfx + " = " + gp_number(scale) + "; al_ml" + sfx + " = " +
                           gp_number(m.alpha) + "; xm_ml" + sfx + " = " + gp_number(m.x_min));
      plot.setup.push_back("f_ml" + sfx + "(x) = (x >= xm_ml" + sfx + " && x <= " +
                           gp_number(m.x_max) + ") ? c_ml" + sfx + " * (x / xm_ml" + sfx +
                           ")**(-al_ml" + sfx + ") : NaN");
      std::string t = who + "CSN MLE: α = " + pm(m.alpha, m.alpha_stderr) + ", x_min = " +
                      fmt(m.x_min, 3) + " (tail n = " + std::to_string(m.n) + ", " +
                      percent(m.tail_fraction) + ")";
      if (f.gof) t += ", p = " + fmt(f.gof->p_value, 2);
      cmd += ", \\\n     f_ml" + sfx + "(x) with lines lt " + lt + " dt 2 lw 2.5 title " +
             gp_quote(t);
    }
    if (single && (f.vs_exp || f.vs_lognormal)) {
      std::string t = "power law vs";
      if (f.vs_exp)
        t += " exponential: R = " + fmt(f.vs_exp->test.log_likelihood_ratio, 3) + ", p = " +
             fmt(f.vs_exp->test.p_value, 2);
      if (f.vs_lognormal)
        t += std::string(f.vs_exp ? ";" : "") + " lognormal: R = " +
             fmt(f.vs_lognormal->test.log_likelihood_ratio, 3) + ", p = " +
             fmt(f.vs_lognormal->test.p_value, 2);
      plot.setup.push_back("set label 1 " + gp_quote(t) +
                           " at graph 0.98, graph 0.95 right front font \",12\"");
      plot.setup.push_back("set label 2 '(Vuong log-likelihood ratio; R > 0 favours the power "
                           "law)' at graph 0.98, graph 0.90 right front font \",12\"");
    }
  }
  if (plot.dat.blocks() == 0) {
    std::string why = plot.name + ": skipped, no trigger intervals to plot";
    for (const auto& n : plot.notes) why += "; " + n;
    sink.note(why);
    return;
  }
  plot.plot_command = cmd;
  sink.emit(std::move(plot));
}

void event_sizes_plot(PlotSink& sink, const Series& s) {
  const std::vector<Series> series{s};
  Plot plot;
  plot.name = "event_sizes";
  plot.description =
      "event size distribution (particles per event), discrete power law and its b-value";
  add_run_header(plot, series);
  std::vector<double> sizes;
  for (const auto& e : s.run->events) sizes.push_back(e.particles);
  plot.dat.header("size = particles that moved during the event (events.csv 'particles'); "
                  "magnitude M = log10(size); N(>= s) = events with size >= s");
  stats::SizeDistribution d;
  try {
    d = stats::size_distribution(sizes, sink.options().size_bins);
  } catch (const std::exception& e) {
    sink.note(plot.name + ": skipped, " + std::to_string(sizes.size()) + " events: " + e.what());
    return;
  }
  plot.dat.header("events=" + std::to_string(sizes.size()) +
                  " zero_size=" + std::to_string(d.n_zero) + " ccdf_n=" + std::to_string(d.ccdf.n));
  DatBlock ccdf;
  ccdf.title = "N(>= s): complementary cumulative count";
  ccdf.columns.push_back({"size[particles]", d.ccdf.x});
  std::vector<double> count(d.ccdf.p.size());
  for (std::size_t k = 0; k < count.size(); ++k)
    count[k] = d.ccdf.p[k] * static_cast<double>(d.ccdf.n);
  ccdf.columns.push_back({"P(S>=s)", d.ccdf.p});
  ccdf.columns.push_back({"N(S>=s)[events]", count});
  const int index = plot.dat.add_block(std::move(ccdf));
  plot.dat.header("histogram (index 1): " + histogram_summary(d.histogram));
  plot.dat.add_block(histogram_block(d.histogram, "event-size histogram", "size"));

  // Sizes are whole numbers of particles: the discrete power law. A continuous estimator on
  // log10(size) from M = 0 (Aki's b) is badly biased on integers (docs/statistics.md).
  const PlotOptions& options = sink.options();
  stats::DiscretePowerLawParams params;
  params.x_min = options.size_x_min;
  std::optional<stats::DiscretePowerLawGoodnessOfFit> gof;
  const auto pl = try_fit(plot, "discrete power-law fit", [&] {
    if (options.power_law_bootstrap == 0) return stats::fit_discrete_power_law_mle(sizes, params);
    gof = stats::discrete_power_law_goodness_of_fit(sizes, params,
                                                    {options.power_law_bootstrap, s.run->seed()});
    return gof->fit;
  });
  if (pl) {
    plot.dat.header("fit discrete_power_law: p(s) = s^-alpha / zeta(alpha, x_min) for whole s >= "
                    "x_min; method='" + pl->method + "' alpha=" + format_number(pl->alpha) +
                    " alpha_stderr=" + format_number(pl->alpha_stderr) +
                    " b=" + format_number(pl->b) + " b_stderr=" + format_number(pl->b_stderr) +
                    " x_min=" + format_number(pl->x_min) + " window=[" +
                    format_number(pl->x_min) + ", " + format_number(pl->x_max) +
                    "] n_tail=" + std::to_string(pl->n) + " n_total=" + std::to_string(pl->n_total) +
                    " tail_fraction=" + format_number(pl->tail_fraction) +
                    " ks=" + format_number(pl->ks_distance) +
                    " candidates=" + std::to_string(pl->candidates) +
                    " log_likelihood=" + format_number(pl->log_likelihood));
    plot.dat.header("b = alpha - 1, b_stderr = alpha_stderr: N(>= s) ~ s^-(alpha - 1), so "
                    "log10 N(>= M) = a - b M on the magnitude M = log10 s");
    plot.dat.header("fit line: N(>= s) = n_tail zeta(alpha, s) / zeta(alpha, x_min) at whole "
                    "s >= x_min (the data block $discrete_fit of event_sizes.gp)");
    if (gof)
      plot.dat.header("goodness of fit: method='" + gof->method + "' p=" +
                      format_number(gof->p_value) + " n_bootstrap=" +
                      std::to_string(gof->n_bootstrap) + " n_failed=" +
                      std::to_string(gof->n_failed) + " seed=" + std::to_string(gof->seed));
    else
      plot.dat.header("goodness of fit: not computed (power_law_bootstrap = 0)");
  }
  plot.setup.push_back("set title " + gp_quote(plot_title(series, "event size distribution")));
  plot.setup.push_back("set xlabel 'event size s [particles]'");
  plot.setup.push_back("set ylabel 'events with size ≥ s'");
  plot.setup.push_back("set logscale xy");
  plot.setup.push_back("set format x '%g'");
  plot.setup.push_back("set format y '%g'");
  plot.setup.push_back("set key top right");  // N(>= s) falls from the top left
  std::string cmd = "plot " + dat_ref(plot, index) + " using 1:3 with points lt 1 ps 1.4 title " +
                    gp_quote("N(≥ s), " + std::to_string(d.ccdf.n) + " events");
  if (pl) {
    // The model at whole sizes (gnuplot has no Hurwitz zeta): every integer of a short window,
    // about 400 log-spaced ones of a long one.
    std::vector<double> at;
    const double span = pl->x_max - pl->x_min;
    if (span <= 400.0) {
      for (int k = 0; k <= static_cast<int>(span); ++k) at.push_back(pl->x_min + k);
    } else {
      for (int k = 0; k <= 400; ++k) {
        const double v = std::round(pl->x_min * std::pow(pl->x_max / pl->x_min, k / 400.0));
        if (at.empty() || v > at.back()) at.push_back(v);
      }
    }
    std::string block = "$discrete_fit << EOD\n";
    for (const double v : at)
      block += gp_number(v) + " " +
               gp_number(static_cast<double>(pl->n) *
                         stats::discrete_power_law_survival(v, pl->alpha, pl->x_min)) +
               "\n";
    plot.setup.push_back(block + "EOD");
    cmd += ", \\\n     $discrete_fit using 1:2 with lines lt 2 lw 2.5 title " +
           gp_quote("discrete power-law MLE (Clauset et al. 2009)");
    cmd += key_text("    α = " + pm(pl->alpha, pl->alpha_stderr) + ", b = α − 1 = " +
                    pm(pl->b, pl->b_stderr));
    std::string t = "    x_min = " + fmt(pl->x_min, 6) + ", n_tail = " + std::to_string(pl->n) +
                    " = " + percent(pl->tail_fraction) + " of the sample";
    if (gof) t += ", p = " + fmt(gof->p_value, 2);
    cmd += key_text(t);
  }
  plot.plot_command = cmd;
  sink.emit(std::move(plot));
}

void trigger_vs_slope_plot(PlotSink& sink, const Series& s) {
  const std::vector<Series> series{s};
  const auto& rows = s.run->trigger_vs_slope;
  if (rows.empty()) {
    sink.note("trigger_vs_slope: skipped, trigger_vs_slope.csv has no rows");
    return;
  }
  Plot plot;
  plot.name = "trigger_vs_slope";
  plot.description = "trigger time vs slope: simulation on the Eq. 18 curve (paper Fig. 3b)";
  add_run_header(plot, series);
  std::vector<TriggerVsSlopeRow> sorted = rows;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const auto& a, const auto& b) { return a.slope_angle < b.slope_angle; });
  DatBlock b;
  b.title = "trigger_vs_slope.csv sorted by slope (NaN: no trigger / no Eq. 18 solution)";
  b.columns.push_back({"slope_angle[deg]", {}});
  b.columns.push_back({"trigger_time" + column_bracket(*s.run, "time"), {}});
  b.columns.push_back({"predicted_eq18" + column_bracket(*s.run, "time"), {}});
  std::size_t simulated = 0, predicted = 0;
  for (const auto& r : sorted) {
    b.columns[0].values.push_back(r.slope_angle);
    b.columns[1].values.push_back(r.trigger_time);
    b.columns[2].values.push_back(r.predicted);
    simulated += std::isfinite(r.trigger_time) ? 1 : 0;
    predicted += std::isfinite(r.predicted) ? 1 : 0;
  }
  plot.dat.header("rows=" + std::to_string(sorted.size()) + " simulated=" +
                  std::to_string(simulated) + " predicted=" + std::to_string(predicted));
  const int index = plot.dat.add_block(std::move(b));
  if (simulated == 0) plot.notes.push_back("no slope triggered within the run");
  if (predicted == 0) plot.notes.push_back("Eq. 18 has no solution at any of these slopes");
  plot.setup.push_back("set title " + gp_quote(plot_title(series, "trigger time vs slope")));
  plot.setup.push_back("set xlabel 'slope angle α [degrees]'");
  plot.setup.push_back("set ylabel " + gp_quote("trigger time " + PlotUnits(series).axis("time")));
  plot.setup.push_back("set offsets graph 0.03, graph 0.03, graph 0.05, graph 0.05");
  plot.setup.push_back("set key top right");
  if (simulated == 0 && predicted == 0) plot.setup.push_back("set yrange [0:1]");
  std::string cmd = "plot " + dat_ref(plot, index) +
                    " using 1:3 with lines lt 1 lw 2.5 title 'Eq. 18 (no interactions, constant "
                    "mass)', \\\n     " +
                    dat_ref(plot, index) +
                    " using 1:2 with points lt 2 pt 7 ps 1.6 title 'simulation: first trigger'";
  if (simulated == 0 && predicted == 0) cmd += ", -1 notitle";
  plot.plot_command = cmd;
  sink.emit(std::move(plot));
}

}  // namespace rainslide::exporter::detail
