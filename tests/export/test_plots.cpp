// Plots from hand-made run folders: parseable .dat/.gp without gnuplot, notes for refused fits
// and a missing gnuplot, PNGs of the right size with gnuplot.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <numeric>
#include <sstream>

#include "export/gnuplot_process.hpp"
#include "export/plots.hpp"
#include "run_fixture.hpp"
#include "stats/rng.hpp"

using namespace rainslide;
namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kSinglePlots = {
    "energy", "energy_distribution", "trigger_intervals", "positions", "moving",
    "friction", "mean_velocity", "event_sizes"};

bool has_note(const exporter::PlotReport& r, const std::string& needle) {
  return std::any_of(r.notes.begin(), r.notes.end(),
                     [&](const std::string& n) { return n.find(needle) != std::string::npos; });
}

bool header_has(const test::ParsedDat& d, const std::string& needle) {
  return std::any_of(d.header.begin(), d.header.end(),
                     [&](const std::string& h) { return h.find(needle) != std::string::npos; });
}

// A number after "key=" in the header, or NaN.
double header_value(const test::ParsedDat& d, const std::string& line_tag, const std::string& key) {
  for (const auto& h : d.header) {
    if (h.find(line_tag) == std::string::npos) continue;
    const auto at = h.find(" " + key + "=");
    if (at == std::string::npos) continue;
    return std::strtod(h.c_str() + at + key.size() + 2, nullptr);
  }
  return NAN;
}

// The number right after `needle` in the first header line holding it, or NaN.
double number_after(const test::ParsedDat& d, const std::string& needle) {
  for (const auto& h : d.header) {
    const auto at = h.find(needle);
    if (at != std::string::npos) return std::strtod(h.c_str() + at + needle.size(), nullptr);
  }
  return NAN;
}

// Width and height from the IHDR chunk of a PNG (bytes 16..23, big endian).
std::pair<std::uint32_t, std::uint32_t> png_size(const fs::path& file) {
  const std::string b = test::read_all(file);
  REQUIRE(b.size() > 24);
  REQUIRE(b.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  REQUIRE(b.compare(12, 4, "IHDR") == 0);
  const auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(b[at + k]);
    return v;
  };
  return {be32(16), be32(20)};
}

exporter::PlotOptions no_render(const fs::path& out) {
  exporter::PlotOptions o;
  o.out_dir = out;
  o.render = false;
  o.power_law_bootstrap = 20;
  return o;
}

}  // namespace

TEST_CASE("without gnuplot every plot writes a parseable .dat and a standalone .gp",
          "[export][plots]") {
  const auto dir = test::scratch_dir("plots-norender");
  const auto c = test::write_run_folder(dir / "run");
  const auto run = exporter::read_run_folder(dir / "run");
  auto options = no_render(dir / "plots");
  options.gnuplot = dir / "no" / "such" / "gnuplot";
  options.render = true;  // asked to render, but the executable is missing
  const auto report = exporter::write_plots(run, options);

  CHECK_FALSE(report.rendered);
  CHECK(has_note(report, "not found"));
  CHECK(has_note(report, "gnuplot \"$f\""));  // how to render later
  for (const auto& name : kSinglePlots) {
    INFO(name);
    const fs::path dat = options.out_dir / (name + ".dat");
    const fs::path gp = options.out_dir / (name + ".gp");
    REQUIRE(fs::exists(dat));
    REQUIRE(fs::exists(gp));
    CHECK_FALSE(fs::exists(options.out_dir / (name + ".png")));
    CHECK(std::count(report.written.begin(), report.written.end(), dat) == 1);
    const auto d = test::parse_dat(dat);
    CHECK(d.all_numeric);
    INFO(d.first_bad);
    CHECK(header_has(d, "scenario: fixture"));
    CHECK(header_has(d, "seed: 7"));
    CHECK(header_has(d, "version: 0.1.0-test"));
    CHECK(header_has(d, "slope_angle=45"));
    const std::string script = test::read_all(gp);
    CHECK(script.find("\nif (!exists(\"term\")) term = \"pngcairo\"\n") != std::string::npos);
    // Data files are named relative to the script's folder, so `cd DIR && gnuplot NAME.gp` works.
    CHECK(script.find("'" + name + ".dat'") != std::string::npos);
    CHECK(script.find(options.out_dir.string()) == std::string::npos);
    CHECK(script.find("set title 'fixture (seed 7)") != std::string::npos);
  }

  // Row counts equal the input.
  const auto energy = test::parse_dat(options.out_dir / "energy.dat");
  REQUIRE(energy.blocks.size() == 1);
  CHECK(energy.blocks[0].size() == static_cast<std::size_t>(c.timeseries_rows));
  CHECK(energy.blocks[0][0].size() == 3);
  // Full precision: the KE column equals the input values exactly.
  CHECK(energy.blocks[0].back()[2] == run.timeseries.back().kinetic_energy);

  const auto positions = test::parse_dat(options.out_dir / "positions.dat");
  REQUIRE(positions.blocks.size() == 4);  // grid, resting, moving, left
  CHECK(positions.blocks[0].size() == static_cast<std::size_t>(c.particles));
  CHECK(positions.blocks[1].size() == static_cast<std::size_t>(c.resting));
  CHECK(positions.blocks[2].size() == static_cast<std::size_t>(c.moving));
  CHECK(positions.blocks[3].size() == static_cast<std::size_t>(c.left));

  // KE histogram: counts add up to the positive-KE rows; MLE rate = 1 / mean (hand formula).
  const auto ed = test::parse_dat(options.out_dir / "energy_distribution.dat");
  REQUIRE(ed.blocks.size() == 1);
  double total = 0;
  for (const auto& row : ed.blocks[0]) total += row[3];
  CHECK(total == c.positive_ke);
  const double mean = std::accumulate(c.ke_samples.begin(), c.ke_samples.end(), 0.0) /
                      static_cast<double>(c.ke_samples.size());
  CHECK(header_value(ed, "fit exponential_mle", "lambda") == Approx(1.0 / mean).epsilon(1e-12));
  CHECK(header_value(ed, "fit exponential_mle", "n") == c.positive_ke);
  CHECK(header_value(ed, "fit exponential_mle", "tail_fraction") == 1.0);  // x_min = 0: all of them
  CHECK(header_has(ed, "fit exponential_ls"));
  // The fixture's energies are sorted quantiles: a monotone series, whose autocorrelation time
  // 200 samples cannot pin down, and the plot says so instead of inventing a correction.
  CHECK(header_has(ed, "note: autocorrelation time of the kinetic energy refused"));
  CHECK(header_has(ed, "autocorrelation: not determined"));
  const std::string ed_gp = test::read_all(options.out_dir / "energy_distribution.gp");
  CHECK(ed_gp.find("set logscale y") != std::string::npos);
  CHECK(ed_gp.find("paper-style LS") != std::string::npos);
  CHECK(ed_gp.find("MLE") != std::string::npos);

  // Intervals: zeros counted apart, the histogram holds exactly the positive intervals, and the
  // planted exponent (quantiles of a Pareto with alpha = 2.5) is recovered by the MLE.
  const auto ti = test::parse_dat(options.out_dir / "trigger_intervals.dat");
  REQUIRE(ti.blocks.size() == 1);
  double ti_total = 0;
  for (const auto& row : ti.blocks[0]) ti_total += row[3];
  CHECK(ti_total == c.positive_intervals);
  CHECK(header_value(ti, "triggers=", "zero_intervals") == c.zero_intervals);
  const double alpha = header_value(ti, "fit power_law_mle", "alpha");
  const double alpha_err = header_value(ti, "fit power_law_mle", "alpha_stderr");
  CHECK(std::abs(alpha - 2.5) < 3 * alpha_err);
  CHECK(header_value(ti, "fit power_law_mle", "tail_fraction") ==
        Approx(header_value(ti, "fit power_law_mle", "n") / c.positive_intervals));
  const int ti_tail = static_cast<int>(header_value(ti, "fit power_law_mle", "n"));
  CHECK(test::read_all(options.out_dir / "trigger_intervals.gp")
            .find("(tail n = " + std::to_string(ti_tail) + ", ") != std::string::npos);
  CHECK(header_has(ti, "goodness of fit"));
  CHECK(header_has(ti, "likelihood ratio power law vs exponential"));
  CHECK(test::read_all(options.out_dir / "trigger_intervals.gp").find("set logscale xy") !=
        std::string::npos);

  // Event sizes: N(>= 1) is every event.
  const auto es = test::parse_dat(options.out_dir / "event_sizes.dat");
  REQUIRE(es.blocks.size() == 2);
  CHECK(es.blocks[0][0][0] == 1.0);
  CHECK(es.blocks[0][0][2] == c.events);
  // Sizes are whole numbers: the discrete power law, its b = alpha - 1 and the share of the events
  // in its tail. The fixture's N(>= s) = floor(40 / s) ~ 40 / s is a power law with alpha ~ 2.
  CHECK(header_has(es, "method='discrete power-law MLE (Clauset et al. 2009)"));
  const double es_alpha = header_value(es, "fit discrete_power_law", "alpha");
  CHECK(std::abs(es_alpha - 2.0) < 3 * header_value(es, "fit discrete_power_law", "alpha_stderr"));
  CHECK(header_value(es, "fit discrete_power_law", "b") == Approx(es_alpha - 1.0));
  CHECK(header_value(es, "fit discrete_power_law", "b_stderr") ==
        header_value(es, "fit discrete_power_law", "alpha_stderr"));
  const double n_tail = header_value(es, "fit discrete_power_law", "n_tail");
  const double es_x_min = header_value(es, "fit discrete_power_law", "x_min");
  CHECK(header_value(es, "fit discrete_power_law", "n_total") == c.events);
  CHECK(header_value(es, "fit discrete_power_law", "tail_fraction") == Approx(n_tail / c.events));
  // n_tail is the CCDF count at x_min, where the model line N(>= s) starts.
  const auto at_x_min = std::find_if(es.blocks[0].begin(), es.blocks[0].end(),
                                     [&](const auto& row) { return row[0] == es_x_min; });
  REQUIRE(at_x_min != es.blocks[0].end());
  CHECK((*at_x_min)[2] == n_tail);
  CHECK(header_has(es, "goodness of fit: method='semi-parametric bootstrap"));
  const std::string es_gp = test::read_all(options.out_dir / "event_sizes.gp");
  const std::string opening = "$discrete_fit << EOD\n";
  const auto block = es_gp.find(opening);
  REQUIRE(block != std::string::npos);
  char* end = nullptr;
  const char* first_row = es_gp.c_str() + block + opening.size();
  CHECK(std::strtod(first_row, &end) == es_x_min);
  CHECK(std::strtod(end, nullptr) == Approx(n_tail).epsilon(1e-12));
  CHECK(es_gp.find("title 'discrete power-law MLE (Clauset et al. 2009)'") != std::string::npos);
  CHECK(es_gp.find("b = α − 1 = ") != std::string::npos);
  CHECK(es_gp.find("of the sample") != std::string::npos);
  CHECK(es_gp.find("Aki") == std::string::npos);
}

TEST_CASE("fits the stats layer refuses become notes and draw no line", "[export][plots]") {
  const auto dir = test::scratch_dir("plots-refused");
  test::FixtureSpec spec;
  spec.moving_rows = 4;  // too few samples for the exponential MLE (needs 10)
  spec.triggers = 6;     // 5 intervals, 2 of them zero: too few for any power-law fit
  spec.simultaneous = 2;
  test::write_run_folder(dir / "run", spec);
  const auto run = exporter::read_run_folder(dir / "run");
  const auto options = no_render(dir / "plots");
  const auto report = exporter::write_plots(run, options);

  CHECK(has_note(report, "energy_distribution: exponential maximum-likelihood fit refused"));
  CHECK(has_note(report, "trigger_intervals: power-law maximum-likelihood fit refused"));
  const auto ed = test::parse_dat(options.out_dir / "energy_distribution.dat");
  CHECK(header_has(ed, "note: exponential maximum-likelihood fit refused"));
  CHECK_FALSE(header_has(ed, "fit exponential_mle"));
  const std::string ed_gp = test::read_all(options.out_dir / "energy_distribution.gp");
  CHECK(ed_gp.find("f_mle") == std::string::npos);
  CHECK(ed_gp.find("set label 900 'note: exponential maximum-likelihood fit refused") !=
        std::string::npos);
  const std::string ti_gp = test::read_all(options.out_dir / "trigger_intervals.gp");
  CHECK(ti_gp.find("f_ml1") == std::string::npos);
  CHECK(ti_gp.find("refused") != std::string::npos);
}

TEST_CASE("an unwritable output folder is an exception naming it", "[export][plots]") {
  const auto dir = test::scratch_dir("plots-unwritable");
  test::write_run_folder(dir / "run");
  const auto run = exporter::read_run_folder(dir / "run");
  test::write_text(dir / "a-file", "x");
  const auto options = no_render(dir / "a-file" / "plots");
  CHECK_THROWS_WITH(exporter::write_plots(run, options),
                    Catch::Contains((dir / "a-file" / "plots").string()));
}

TEST_CASE("inputs that are absent are skipped with a note", "[export][plots]") {
  const auto dir = test::scratch_dir("plots-partial");
  fs::create_directories(dir / "run");
  test::write_text(dir / "run" / "particles.csv",
                   "id,x0,y0,x,y,vx,vy,mass,water,status\n0,0.5,0.5,0.6,0.5,0,0,1e-4,0,resting\n");
  const auto run = exporter::read_run_folder(dir / "run");
  const auto options = no_render(dir / "plots");
  const auto report = exporter::write_plots(run, options);
  CHECK(fs::exists(options.out_dir / "positions.dat"));
  CHECK_FALSE(fs::exists(options.out_dir / "energy.dat"));
  CHECK(has_note(report, "energy: skipped"));
  CHECK(has_note(report, "trigger_intervals: skipped"));
  CHECK(has_note(report, "event_sizes: skipped"));
  const auto pos = test::parse_dat(options.out_dir / "positions.dat");
  CHECK(pos.blocks.size() == 2);  // grid and resting; no empty blocks
  CHECK(header_has(pos, "run.json missing"));
}

TEST_CASE("comparison overlays have one block per run", "[export][plots]") {
  const auto dir = test::scratch_dir("plots-compare");
  const auto c1 = test::write_run_folder(dir / "a");
  test::FixtureSpec spec;
  spec.scenario = "other";
  spec.moving_rows = 50;
  const auto c2 = test::write_run_folder(dir / "b", spec);
  const std::vector<exporter::RunData> runs = {exporter::read_run_folder(dir / "a"),
                                               exporter::read_run_folder(dir / "b")};
  const auto options = no_render(dir / "plots");
  CHECK_THROWS_AS(exporter::write_comparison(runs, {"Sim 1"}, options), std::invalid_argument);
  const auto report = exporter::write_comparison(runs, {"Sim 1", "Sim 3"}, options);
  for (const char* name : {"compare_energy", "compare_positions", "compare_moving",
                           "compare_mean_velocity", "compare_trigger_intervals"}) {
    INFO(name);
    CHECK(fs::exists(options.out_dir / (std::string(name) + ".dat")));
    CHECK(fs::exists(options.out_dir / (std::string(name) + ".gp")));
  }
  const auto e = test::parse_dat(options.out_dir / "compare_energy.dat");
  REQUIRE(e.blocks.size() == 2);
  CHECK(e.blocks[0].size() == static_cast<std::size_t>(c1.timeseries_rows));
  CHECK(e.blocks[1].size() == static_cast<std::size_t>(c2.timeseries_rows));
  CHECK(header_has(e, "run 2 (Sim 3) scenario: other"));
  const std::string gp = test::read_all(options.out_dir / "compare_energy.gp");
  CHECK(gp.find("title 'Sim 3'") != std::string::npos);
}

namespace {

// The two ends of the script's `set yrange [A:B]`, in the order written.
std::pair<double, double> y_range(const std::string& gp) {
  const auto at = gp.find("set yrange [");
  REQUIRE(at != std::string::npos);
  const auto colon = gp.find(':', at);
  const auto close = gp.find(']', at);
  return {std::stod(gp.substr(at + 12, colon - at - 12)),
          std::stod(gp.substr(colon + 1, close - colon - 1))};
}

}  // namespace

TEST_CASE("by default the plots are oriented and clocked like the live view", "[export][plots]") {
  const auto dir = test::scratch_dir("plots-like-screen");
  test::write_run_folder(dir / "a");
  test::write_run_folder(dir / "b");
  const auto run = exporter::read_run_folder(dir / "a");
  REQUIRE(!run.particles.empty());
  double y_min = INFINITY, y_max = -INFINITY;
  for (const auto& p : run.particles) {
    y_min = std::min({y_min, p.y, p.y0});
    y_max = std::max({y_max, p.y, p.y0});
  }
  REQUIRE(y_max > y_min);

  SECTION("defaults: y grows downwards, time on the dynamics clock, intervals on the rain clock") {
    const auto options = no_render(dir / "plots");
    exporter::write_plots(run, options);
    // The map draws y downwards: the range starts at the bottom (largest y) and covers all.
    const auto [top, bottom] = y_range(test::read_all(options.out_dir / "positions.gp"));
    CHECK(top > bottom);
    CHECK(top >= y_max);
    CHECK(bottom <= y_min);
    for (const char* name : {"energy", "moving", "mean_velocity", "friction"}) {
      INFO(name);
      CHECK(test::read_all(options.out_dir / (std::string(name) + ".gp"))
                .find("if (!exists(\"clock\")) clock = \"dynamics\"") != std::string::npos);
    }
    const std::string energy = test::read_all(options.out_dir / "energy.gp");
    CHECK(energy.find("if (!exists(\"logy\")) logy = 0") != std::string::npos);
    CHECK(test::read_all(options.out_dir / "trigger_intervals.gp").find("rain clock") !=
          std::string::npos);

    const auto compare = no_render(dir / "compare");
    exporter::write_comparison({run, exporter::read_run_folder(dir / "b")}, {"A", "B"}, compare);
    const auto [ctop, cbottom] = y_range(test::read_all(compare.out_dir / "compare_positions.gp"));
    CHECK(ctop > cbottom);
  }
  SECTION("the rain clock and a log energy axis on request") {
    auto options = no_render(dir / "plots-rain-log");
    options.clock = exporter::Clock::kRain;
    options.energy_log_y = true;
    exporter::write_plots(run, options);
    const std::string energy = test::read_all(options.out_dir / "energy.gp");
    CHECK(energy.find("if (!exists(\"clock\")) clock = \"rain\"") != std::string::npos);
    CHECK(energy.find("if (!exists(\"logy\")) logy = 1") != std::string::npos);
  }
}

TEST_CASE("find_program searches a PATH list", "[export][gnuplot]") {
  const auto dir = test::scratch_dir("find-program");
  fs::create_directories(dir / "bin");
  test::write_text(dir / "bin" / "tool", "#!/bin/sh\n");
  test::write_text(dir / "plain", "not executable");
  fs::permissions(dir / "bin" / "tool", fs::perms::owner_all);
  const std::string path = (dir / "missing").string() + ":" + (dir / "bin").string();
  CHECK(exporter::find_program("tool", path) == dir / "bin" / "tool");
  CHECK_FALSE(exporter::find_program("tool", (dir / "missing").string()).has_value());
  CHECK_FALSE(exporter::find_program((dir / "plain").string(), "").has_value());
  CHECK_FALSE(exporter::find_program("", path).has_value());
}

TEST_CASE("with gnuplot installed every script renders a PNG of the right size",
          "[export][plots][gnuplot]") {
  if (!exporter::find_gnuplot()) {
    WARN("gnuplot is not installed: rendering not tested");
    return;
  }
  const auto dir = test::scratch_dir("plots-render");
  test::FixtureSpec spec;
  spec.trigger_vs_slope = true;
  spec.water_columns = true;
  spec.units = "cgs";
  spec.rain_stops_at_row = 150;
  test::write_run_folder(dir / "run", spec);
  test::FixtureSpec spec2;
  spec2.water_columns = true;  // and in model units: the overlay mixes them
  test::write_run_folder(dir / "run2", spec2);
  const auto run = exporter::read_run_folder(dir / "run");
  const auto run2 = exporter::read_run_folder(dir / "run2");
  exporter::PlotOptions options;
  options.out_dir = dir / "plots";
  options.power_law_bootstrap = 20;
  options.style = {960, 600, 14};
  const auto report = exporter::write_plots(run, options);
  const auto compare = exporter::write_comparison({run, run2}, {"A", "B"}, options);
  CHECK(report.rendered);
  for (const auto& n : report.notes) UNSCOPED_INFO(n);
  for (const auto& n : compare.notes) UNSCOPED_INFO(n);
  CHECK_FALSE(has_note(report, "not rendered"));
  CHECK_FALSE(has_note(compare, "not rendered"));
  CHECK_FALSE(has_note(report, "gnuplot said"));  // no warnings either

  std::vector<std::string> names = kSinglePlots;
  for (const char* n : {"trigger_vs_slope", "water", "stability"}) names.emplace_back(n);
  for (const char* n :
       {"compare_energy", "compare_positions", "compare_moving", "compare_mean_velocity",
        "compare_trigger_intervals", "compare_water", "compare_stability"})
    names.emplace_back(n);
  for (const auto& name : names) {
    INFO(name);
    const fs::path png = options.out_dir / (name + ".png");
    REQUIRE(fs::exists(png));
    const auto [w, h] = png_size(png);
    CHECK(w == 960);
    CHECK(h == 600);
  }

  // The scripts stand alone: another terminal from the shell, in the plots folder.
  const auto gnuplot = *exporter::find_gnuplot();
  const std::string cmd = "cd '" + options.out_dir.string() + "' && '" + gnuplot.string() +
                          "' -e 'term=\"svg\"' energy.gp 2>&1";
  CHECK(std::system(cmd.c_str()) == 0);
  const std::string svg = test::read_all(options.out_dir / "energy.svg");
  CHECK(svg.find("<svg") != std::string::npos);
  CHECK(svg.find("width=\"960\"") != std::string::npos);
}

TEST_CASE("a gnuplot that fails is a note - never a crash", "[export][gnuplot]") {
  const auto dir = test::scratch_dir("gnuplot-fails");
  test::write_run_folder(dir / "run");
  const auto run = exporter::read_run_folder(dir / "run");
  // A stand-in executable that always fails, so the test does not depend on gnuplot itself.
  test::write_text(dir / "fake-gnuplot", "#!/bin/sh\necho \"line 1: simulated failure\" >&2\nexit 3\n");
  fs::permissions(dir / "fake-gnuplot", fs::perms::owner_all);
  exporter::PlotOptions options;
  options.out_dir = dir / "plots";
  options.gnuplot = dir / "fake-gnuplot";
  options.power_law_bootstrap = 0;
  const auto report = exporter::write_plots(run, options);
  CHECK(has_note(report, "energy: not rendered: gnuplot failed on energy.gp (exit status 3)"));
  CHECK(has_note(report, "simulated failure"));
  CHECK(fs::exists(options.out_dir / "energy.dat"));
  CHECK(fs::exists(options.out_dir / "energy.gp"));

  const auto r = exporter::run_gnuplot(dir / "fake-gnuplot", dir, "x.gp", std::chrono::milliseconds(5000));
  CHECK_FALSE(r.ok);
  CHECK(r.exit_status == 3);
  test::write_text(dir / "slow", "#!/bin/sh\nsleep 5\n");
  fs::permissions(dir / "slow", fs::perms::owner_all);
  const auto slow = exporter::run_gnuplot(dir / "slow", dir, "x.gp", std::chrono::milliseconds(200));
  CHECK_FALSE(slow.ok);
  CHECK(slow.error.find("did not finish") != std::string::npos);
}

TEST_CASE("aftershocks: events after the largest one with the Omori-Utsu fit", "[export][plots]") {
  const auto dir = test::scratch_dir("plots-aftershocks");
  test::write_run_folder(dir / "run");
  // A main shock at t = 100 and 300 later events placed at the quantiles of an Omori-Utsu
  // sequence with p = 1.2, c = 0.5 over (0, 1000]: N(t) proportional to c^(1-p) - (c+t)^(1-p).
  const double p = 1.2, c = 0.5, window = 1000;
  const double total = std::pow(c, 1 - p) - std::pow(c + window, 1 - p);
  std::ostringstream ev;
  ev << "id,trigger_time,start_dynamics_time,end_dynamics_time,duration,particles,left,"
        "peak_kinetic_energy,kinetic_energy_integral,first_particle,first_x,first_y\n";
  ev << "0,100,100,101,1,500,0,1,1,3,1,2\n";
  for (int k = 1; k <= 300; ++k) {
    const double u = (k - 0.5) / 300;
    const double t = std::pow(std::pow(c, 1 - p) - u * total, 1 / (1 - p)) - c;
    ev << k << "," << test::num(100 + t) << "," << test::num(100 + t) << "," << test::num(101 + t)
       << ",1,2,0,1e-4,1e-5,3,1,2\n";
  }
  test::write_text(dir / "run" / "events.csv", ev.str());
  auto run = exporter::read_run_folder(dir / "run");
  REQUIRE(run.info);
  run.info->until = 100 + window;
  const auto report = exporter::write_plots(run, no_render(dir / "plots"));
  const auto d = test::parse_dat(dir / "plots" / "aftershocks.dat");
  CHECK(d.all_numeric);
  CHECK(header_has(d, "main shock: event 0 at rain time 100 (500 particles); later events 300"));
  const std::string text = test::read_all(dir / "plots" / "aftershocks.dat");
  const auto at = text.find(" p=");
  REQUIRE(at != std::string::npos);
  const double p_hat = std::stod(text.substr(at + 3));
  CHECK(p_hat == Approx(p).margin(0.15));
}

TEST_CASE("aftershocks: too few later events is a note - not a plot", "[export][plots]") {
  const auto dir = test::scratch_dir("plots-aftershocks-few");
  test::write_run_folder(dir / "run");  // its largest event is its last
  const auto run = exporter::read_run_folder(dir / "run");
  const auto report = exporter::write_plots(run, no_render(dir / "plots"));
  CHECK(has_note(report, "aftershocks: skipped"));
  CHECK_FALSE(fs::exists(dir / "plots" / "aftershocks.dat"));
}

TEST_CASE("energy distribution: correlated steps give tau_int and corrected MLE errors",
          "[export][plots]") {
  // Avalanches of L = 10 steps with one kinetic energy each, drawn independently: for blocks of
  // L equal values rho(t) = 1 - t/L (t < L), so tau_int = 1 + 2 sum_{t<L} (1 - t/L) = L, and
  // 2000 blocks give it to about 10 sqrt(2 (2 * 50 + 1) / 20000) = 1 (Madras-Sokal).
  const auto dir = test::scratch_dir("plots-energy-correlated");
  test::write_run_folder(dir / "run");
  const int block_length = 10, blocks = 2000;
  std::ostringstream ts;
  ts << "step,rain_time,dynamics_time,kinetic_energy,moving,triggered,left,on_slope,"
        "mean_speed_moving,total_water,mean_static_friction,mean_dynamic_friction,"
        "rain_intensity,events\n";
  stats::Rng rng(3);
  int step = 0;
  double sum = 0.0;
  for (int b = 0; b < blocks; ++b) {
    const double ke = -std::log(rng.uniform_positive()) / 2000.0;
    for (int k = 0; k < block_length; ++k, ++step) {
      sum += ke;
      ts << step << ",1," << test::num(0.01 * step) << "," << test::num(ke)
         << ",3,0,0,20,0.01,0,1,0.6,1,0\n";
    }
  }
  test::write_text(dir / "run" / "timeseries.csv", ts.str());
  const auto run = exporter::read_run_folder(dir / "run");
  const auto report = exporter::write_plots(run, no_render(dir / "plots"));
  const auto ed = test::parse_dat(dir / "plots" / "energy_distribution.dat");
  CHECK_FALSE(header_has(ed, "autocorrelation time of the kinetic energy refused"));
  // "tau_int = X steps, n_eff = Y"
  double tau = NAN, n_eff = NAN;
  const std::string tau_text = "consecutive samples are correlated: tau_int = ", n_eff_text = "n_eff = ";
  for (const auto& h : ed.header) {
    const auto at = h.find(tau_text);
    if (at == std::string::npos) continue;
    tau = std::strtod(h.c_str() + at + tau_text.size(), nullptr);
    const auto n_at = h.find(n_eff_text, at);
    REQUIRE(n_at != std::string::npos);
    n_eff = std::strtod(h.c_str() + n_at + n_eff_text.size(), nullptr);
  }
  const double n = block_length * blocks;
  CHECK(std::abs(tau - block_length) < 3.0);
  CHECK(n_eff == Approx(n / tau).epsilon(1e-9));
  CHECK(header_value(ed, "fit exponential_mle", "lambda") == Approx(n / sum).epsilon(1e-12));
  const double se = header_value(ed, "fit exponential_mle", "lambda_stderr");
  CHECK(se == Approx((n / sum) / std::sqrt(n)).epsilon(1e-12));  // the naive lambda / sqrt(n)
  CHECK(header_value(ed, "fit exponential_mle", "lambda_stderr_corrected") ==
        Approx(se * std::sqrt(tau)).epsilon(1e-6));
  const std::string gp = test::read_all(dir / "plots" / "energy_distribution.gp");
  CHECK(gp.find("consecutive samples are correlated: tau_int = ") != std::string::npos);
  CHECK(gp.find("stderr corrected for autocorrelation") != std::string::npos);
}

TEST_CASE("event sizes: the discrete fit refits all its bootstrap sets on 500 events",
          "[export][plots]") {
  // Sizes floor(u^-1) (N(>= s) ~ 1/s, alpha ~ 2, the largest ~ hundreds of particles: many
  // x_min candidates) and the default 250 bootstrap sets.
  const auto dir = test::scratch_dir("plots-event-sizes-timing");
  test::write_run_folder(dir / "run");
  std::ostringstream ev;
  ev << "id,trigger_time,start_dynamics_time,end_dynamics_time,duration,particles,left,"
        "peak_kinetic_energy,kinetic_energy_integral,first_particle,first_x,first_y\n";
  stats::Rng rng(8);
  for (int k = 0; k < 500; ++k) {
    const double size = std::floor(1.0 / rng.uniform_positive());
    ev << k << "," << 10 * k << "," << 10 * k << "," << 10 * k + 1 << ",1," << test::num(size)
       << ",0,1e-4,1e-5,3,1,2\n";
  }
  test::write_text(dir / "run" / "events.csv", ev.str());
  const auto run = exporter::read_run_folder(dir / "run");
  exporter::PlotOptions options;
  options.out_dir = dir / "plots";
  options.render = false;
  exporter::write_plots(run, options);
  const auto es = test::parse_dat(dir / "plots" / "event_sizes.dat");
  CHECK(header_value(es, "goodness of fit", "n_bootstrap") +
            header_value(es, "goodness of fit", "n_failed") ==
        250);
}

TEST_CASE("event sizes: a fixed x_min from the options", "[export][plots]") {
  const auto dir = test::scratch_dir("plots-event-sizes-x-min");
  test::write_run_folder(dir / "run");  // N(>= s) = floor(40 / s) events of at least s particles
  const auto run = exporter::read_run_folder(dir / "run");
  auto options = no_render(dir / "plots");
  options.size_x_min = 3.0;
  exporter::write_plots(run, options);
  const auto es = test::parse_dat(dir / "plots" / "event_sizes.dat");
  CHECK(header_has(es, "fixed x_min"));
  CHECK(header_value(es, "fit discrete_power_law", "x_min") == 3.0);
  CHECK(header_value(es, "fit discrete_power_law", "n_tail") == 13.0);  // floor(40 / 3)
  CHECK(header_value(es, "fit discrete_power_law", "tail_fraction") == Approx(13.0 / 40.0));

  options.size_x_min = 2.5;  // not a whole number: refused, no line drawn
  const auto report = exporter::write_plots(run, options);
  CHECK(has_note(report, "event_sizes: discrete power-law fit refused"));
  CHECK(test::read_all(dir / "plots" / "event_sizes.gp").find("$discrete_fit") ==
        std::string::npos);
}

TEST_CASE("axes and .dat columns carry the run's units", "[export][plots][units]") {
  const auto dir = test::scratch_dir("plots-units");
  test::FixtureSpec cgs;
  cgs.units = "cgs";
  cgs.water_columns = true;
  test::write_run_folder(dir / "cgs", cgs);
  test::FixtureSpec model;
  model.units = "model";
  model.water_columns = true;
  test::write_run_folder(dir / "model", model);
  test::write_run_folder(dir / "old");  // run.json without "units": written before they were
  const auto options_for = [&](const char* name) { return no_render(dir / name / "plots"); };

  SECTION("cgs: s, cm, cm/s, erg, 1/s") {
    const auto run = exporter::read_run_folder(dir / "cgs");
    const auto options = options_for("cgs");
    exporter::write_plots(run, options);
    const std::string energy = test::read_all(options.out_dir / "energy.gp");
    CHECK(energy.find("set ylabel 'kinetic energy [erg]'") != std::string::npos);
    CHECK(energy.find("'rain time [s]'") != std::string::npos);
    CHECK(energy.find("'dynamics time [s]'") != std::string::npos);
    const auto energy_dat = test::parse_dat(options.out_dir / "energy.dat");
    CHECK(header_has(energy_dat, "1:rain_time[s] 2:dynamics_time[s] 3:kinetic_energy[erg]"));
    CHECK(header_has(energy_dat, "units: cgs (cm, g, s)"));
    const std::string positions = test::read_all(options.out_dir / "positions.gp");
    CHECK(positions.find("'x, downslope → [cm]'") != std::string::npos);
    CHECK(positions.find("'y, across the slope, downwards ↓ [cm]'") != std::string::npos);
    CHECK(header_has(test::parse_dat(options.out_dir / "positions.dat"), "1:x0[cm] 2:y0[cm]"));
    CHECK(test::read_all(options.out_dir / "mean_velocity.gp")
              .find("'mean speed of moving particles [cm/s]'") != std::string::npos);
    const std::string intervals = test::read_all(options.out_dir / "trigger_intervals.gp");
    CHECK(intervals.find("rain clock [s]'") != std::string::npos);
    CHECK(intervals.find("'frequency density [1/s]'") != std::string::npos);
    CHECK(header_has(test::parse_dat(options.out_dir / "energy_distribution.dat"),
                     "1:kinetic_energy_bin_lo[erg]"));
    CHECK(
        header_has(test::parse_dat(options.out_dir / "water.dat"), "7:total_water[g] 8:runoff[g]"));
    // Nothing of the run is labelled in model units.
    for (const auto& entry : fs::directory_iterator(options.out_dir)) {
      INFO(entry.path().filename().string());
      const std::string text = test::read_all(entry.path());
      CHECK(text.find("model units") == std::string::npos);
      CHECK(text.find("model_units") == std::string::npos);
    }
  }
  SECTION("model units, named so; and so is a folder that records none") {
    for (const char* name : {"model", "old"}) {
      INFO(name);
      const auto run = exporter::read_run_folder(dir / name);
      const auto options = options_for(name);
      exporter::write_plots(run, options);
      const std::string energy = test::read_all(options.out_dir / "energy.gp");
      CHECK(energy.find("set ylabel 'kinetic energy [model units]'") != std::string::npos);
      CHECK(energy.find("'rain time [model units]'") != std::string::npos);
      CHECK(energy.find("[erg]") == std::string::npos);
      const auto energy_dat = test::parse_dat(options.out_dir / "energy.dat");
      CHECK(header_has(energy_dat, "3:kinetic_energy[model_units]"));
      CHECK(header_has(energy_dat, "units: model units"));
      CHECK(
          test::read_all(options.out_dir / "positions.gp").find("'x, downslope → [model units]'") !=
          std::string::npos);
      CHECK(test::read_all(options.out_dir / "trigger_intervals.gp")
                .find("'frequency density [1/time, model units]'") != std::string::npos);
    }
    const auto old = test::parse_dat(dir / "old" / "plots" / "energy.dat");
    CHECK(header_has(old, "units: model units (run.json names none"));
  }
}

TEST_CASE("a comparison of runs in different units says so in every legend and a note",
          "[export][plots][units]") {
  const auto dir = test::scratch_dir("plots-units-mixed");
  test::FixtureSpec cgs;
  cgs.units = "cgs";
  test::write_run_folder(dir / "a", cgs);
  test::FixtureSpec model;
  model.units = "model";
  model.scenario = "paper";
  test::write_run_folder(dir / "b", model);
  const std::vector<exporter::RunData> mixed = {exporter::read_run_folder(dir / "a"),
                                                exporter::read_run_folder(dir / "b")};
  const auto options = no_render(dir / "mixed");
  const auto report = exporter::write_comparison(mixed, {"Sim 1", "Sim 2"}, options);
  CHECK(has_note(report,
                 "compare_energy: the runs are in different units (Sim 1: cgs (cm, g, s); "
                 "Sim 2: model units)"));
  const std::string energy = test::read_all(options.out_dir / "compare_energy.gp");
  CHECK(energy.find("'kinetic energy [erg or model units: see the legend]'") != std::string::npos);
  CHECK(energy.find("title 'Sim 1 [cgs]'") != std::string::npos);
  CHECK(energy.find("title 'Sim 2 [model units]'") != std::string::npos);
  CHECK(energy.find("set label 900 'note: the runs are in different units") != std::string::npos);
  // Each run's block names its own units.
  const std::string dat = test::read_all(options.out_dir / "compare_energy.dat");
  CHECK(dat.find("3:kinetic_energy[erg]") != std::string::npos);
  CHECK(dat.find("3:kinetic_energy[model_units]") != std::string::npos);
  for (const char* name : {"compare_positions", "compare_moving", "compare_mean_velocity",
                           "compare_trigger_intervals"}) {
    INFO(name);
    CHECK(has_note(report, std::string(name) + ": the runs are in different units"));
    CHECK(test::read_all(options.out_dir / (std::string(name) + ".gp")).find("see the legend") !=
          std::string::npos);
  }

  // Runs in the same units: no note, plain units.
  const std::vector<exporter::RunData> same = {mixed[0], mixed[0]};
  const auto same_options = no_render(dir / "same");
  const auto same_report = exporter::write_comparison(same, {"A", "B"}, same_options);
  CHECK_FALSE(has_note(same_report, "different units"));
  const std::string same_energy = test::read_all(same_options.out_dir / "compare_energy.gp");
  CHECK(same_energy.find("'kinetic energy [erg]'") != std::string::npos);
  CHECK(same_energy.find("title 'A'") != std::string::npos);
}

TEST_CASE("water and stability plots hold the timeseries values of the run",
          "[export][plots][water]") {
  const auto dir = test::scratch_dir("plots-water");
  test::FixtureSpec spec;
  spec.units = "cgs";
  spec.water_columns = true;
  spec.rain_stops_at_row = 150;
  const auto c = test::write_run_folder(dir / "run", spec);
  const auto run = exporter::read_run_folder(dir / "run");
  const auto options = no_render(dir / "plots");
  const auto report = exporter::write_plots(run, options);
  CHECK_FALSE(has_note(report, "water:"));
  CHECK_FALSE(has_note(report, "stability:"));

  const auto water = test::parse_dat(options.out_dir / "water.dat");
  CHECK(water.all_numeric);
  REQUIRE(water.blocks.size() == 1);
  REQUIRE(water.blocks[0].size() == static_cast<std::size_t>(c.timeseries_rows));
  CHECK(header_has(water,
                   "1:rain_time[s] 2:dynamics_time[s] 3:mean_saturation "
                   "4:mean_pore_pressure_ratio 5:max_pore_pressure_ratio 6:rain_intensity "
                   "7:total_water[g] 8:runoff[g] 9:rain_paused"));
  for (std::size_t r = 0; r < water.blocks[0].size(); ++r) {
    INFO("row " << r);
    const auto& row = water.blocks[0][r];
    REQUIRE(row.size() == 9);
    CHECK(row[0] == c.rain_time[r]);
    CHECK(row[1] == c.dynamics_time[r]);
    CHECK(row[2] == c.saturation[r]);
    CHECK(row[3] == c.mean_ru[r]);
    CHECK(row[4] == c.max_ru[r]);
    CHECK(row[5] == c.rain_intensity[r]);
    CHECK(row[6] == c.total_water[r]);
    CHECK(row[7] == c.runoff[r]);
    // The fixture's rain clock stands still exactly on the rows with motion.
    CHECK(row[8] == (r > 0 && c.moving_per_row[r] > 0 ? 1.0 : 0.0));
  }
  const std::string water_gp = test::read_all(options.out_dir / "water.gp");
  CHECK(water_gp.find("if (!exists(\"term\")) term = \"pngcairo\"") != std::string::npos);
  CHECK(water_gp.find("'rain time [s]'") != std::string::npos);
  CHECK(water_gp.find("axes x1y2") != std::string::npos);  // the rain on the right axis
  CHECK(water_gp.find("title 'r_u at saturation = 0.5'") != std::string::npos);
  // The first event triggers at rain time 0; the rain stops at row 150 (its last wet row is 149).
  CHECK(water_gp.find("first avalanche (rain time 0 s)") != std::string::npos);
  CHECK(water_gp.find("title 'rain stops (rain time ") != std::string::npos);
  CHECK(number_after(water, "rain stops: rain_time ") == c.rain_time[149]);
  for (const auto& h : water.header)
    if (h.rfind("rain stops: ", 0) == 0) {
      const auto at = h.find(" dynamics_time ");
      REQUIRE(at != std::string::npos);
      CHECK(std::strtod(h.c_str() + at + 15, nullptr) == c.dynamics_time[149]);
    }

  const auto stability = test::parse_dat(options.out_dir / "stability.dat");
  CHECK(stability.all_numeric);
  REQUIRE(stability.blocks.size() == 1);
  REQUIRE(stability.blocks[0].size() == static_cast<std::size_t>(c.timeseries_rows));
  CHECK(header_has(stability,
                   "3:min_factor_of_safety 4:mean_factor_of_safety 5:below_one[particles]"));
  for (std::size_t r = 0; r < stability.blocks[0].size(); ++r) {
    INFO("row " << r);
    const auto& row = stability.blocks[0][r];
    REQUIRE(row.size() == 5);
    CHECK(row[2] == c.min_fs[r]);
    CHECK(row[3] == c.mean_fs[r]);
    CHECK(row[4] == c.below_one[r]);
  }
  // The lowest value and the first crossing of 1, found here in what the fixture wrote.
  std::size_t lowest = 0, first_below = c.min_fs.size();
  for (std::size_t r = 0; r < c.min_fs.size(); ++r) {
    if (c.min_fs[r] < c.min_fs[lowest]) lowest = r;
    if (first_below == c.min_fs.size() && c.min_fs[r] < 1) first_below = r;
  }
  REQUIRE(first_below < c.min_fs.size());
  CHECK(number_after(stability, "lowest min_factor_of_safety = ") == c.min_fs[lowest]);
  CHECK(number_after(stability, " s; first below 1: rain_time ") == c.rain_time[first_below]);
  CHECK(header_has(stability, "first below 1: rain_time "));
  const std::string lowest_at = "lowest min_factor_of_safety = ";
  for (const auto& h : stability.header)
    if (h.find(lowest_at) != std::string::npos) {
      const auto at = h.find(" at rain_time ");
      REQUIRE(at != std::string::npos);
      CHECK(std::strtod(h.c_str() + at + 14, nullptr) == c.rain_time[lowest]);
    }
  const std::string stability_gp = test::read_all(options.out_dir / "stability.gp");
  CHECK(stability_gp.find("1 with lines lw 1.5 lc rgb 'black' title 'FS = 1: the ground fails'") !=
        std::string::npos);
  CHECK(stability_gp.find("'minimum FS'") != std::string::npos);
  CHECK(stability_gp.find("'mean FS'") != std::string::npos);
  CHECK(stability_gp.find("if (!exists(\"logy\")) logy = 0") != std::string::npos);  // 3 / 0.24
}

TEST_CASE("water and stability: older folders and runs without water are skipped with a note",
          "[export][plots][water]") {
  const auto dir = test::scratch_dir("plots-water-skipped");
  test::write_run_folder(dir / "old");  // timeseries.csv without the water model's columns
  const auto old = exporter::read_run_folder(dir / "old");
  const auto old_report = exporter::write_plots(old, no_render(dir / "old-plots"));
  CHECK(has_note(old_report, "water: skipped, timeseries.csv has no water-model columns"));
  CHECK(has_note(old_report, "stability: skipped, timeseries.csv has no water-model columns"));
  CHECK_FALSE(fs::exists(dir / "old-plots" / "water.dat"));
  CHECK_FALSE(fs::exists(dir / "old-plots" / "stability.dat"));

  test::FixtureSpec dry;
  dry.water_columns = true;
  dry.no_capacity = true;  // hydrology "unbounded": saturation and r_u 0 throughout
  test::write_run_folder(dir / "dry", dry);
  const auto unbounded = exporter::read_run_folder(dir / "dry");
  const auto dry_report = exporter::write_plots(unbounded, no_render(dir / "dry-plots"));
  CHECK(
      has_note(dry_report, "water: skipped, the run has no water capacity (hydrology = unbounded"));
  CHECK_FALSE(fs::exists(dir / "dry-plots" / "water.dat"));
  CHECK(fs::exists(dir / "dry-plots" / "stability.dat"));  // the factor of safety is there

  // An overlay draws the runs that have the columns and names the others.
  test::FixtureSpec wet;
  wet.water_columns = true;
  const auto c = test::write_run_folder(dir / "wet", wet);
  const std::vector<exporter::RunData> runs = {old, exporter::read_run_folder(dir / "wet")};
  const auto options = no_render(dir / "compare");
  const auto report = exporter::write_comparison(runs, {"Old", "Wet"}, options);
  CHECK(has_note(report, "compare_water: Old: timeseries.csv has no water-model columns"));
  CHECK(has_note(report, "compare_stability: Old: timeseries.csv has no water-model columns"));
  const auto compare_water = test::parse_dat(options.out_dir / "compare_water.dat");
  REQUIRE(compare_water.blocks.size() == 1);
  CHECK(compare_water.blocks[0].size() == static_cast<std::size_t>(c.timeseries_rows));
  CHECK(compare_water.blocks[0].back()[2] == c.saturation.back());
  CHECK(header_has(compare_water, "run 1 (Old) scenario: fixture"));  // named, not drawn
  const std::string gp = test::read_all(options.out_dir / "compare_stability.gp");
  CHECK(gp.find("title 'Wet: minimum FS'") != std::string::npos);
  CHECK(gp.find("Old: minimum") == std::string::npos);
  CHECK(gp.find("set label 900 'note: Old: timeseries.csv has no water-model columns") !=
        std::string::npos);
}
