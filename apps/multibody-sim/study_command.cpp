#include "study_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

#include "exit_codes.hpp"
#include "gnuplot.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/logging.hpp"
#include "hamilton/observer_chain.hpp"
#include "hamilton/reduced_scheme.hpp"
#include "html_player.hpp"
#include "model/load_model.hpp"
#include "progress_bar.hpp"
#include "study_plots.hpp"
#include "study_reference.hpp"
#include "study_run.hpp"
#include "study_table.hpp"

namespace msim {

namespace {

// Records |dE| against time for the energy-vs-time plot, thinned to ~4000 points.
class EnergyTrace final : public hamilton::Observer {
 public:
  EnergyTrace(std::ofstream& out, std::string label, long expected_steps)
      : out_(out), label_(std::move(label)), every_(std::max(1L, expected_steps / 4000)) {}
  void on_step(const hamilton::State& s, const hamilton::Sample& sample,
               const hamilton::MetricsAccumulator&) override {
    if (++count_ % every_ == 0) out_ << label_ << ',' << s.t << ',' << sample.energy_change << '\n';
  }

 private:
  std::ofstream& out_;
  std::string label_;
  long every_;
  long count_ = 0;
};

// A scheme as the study labels it: cvode appears twice, Adams and BDF; the
// endpoint scheme at each order and adaptive (order 4, its default), each
// also on the reduced step (`-reduced`, where the reduced step serves the
// model: reduced_formulation_rule()).
struct StudyScheme {
  std::string label;
  std::string name;
  std::optional<std::string> cvode_method;
  std::optional<int> order = std::nullopt;
  bool adaptive = false;
  std::optional<std::string> formulation = std::nullopt;
  bool variable_step() const { return name == "cvode" || name == "ida" || adaptive; }
};

const std::vector<StudyScheme>& study_schemes() {
  static const std::string reduced = "reduced";
  static const std::vector<StudyScheme> all = {
      {"endpoint", "endpoint", {}},
      {"endpoint-o4", "endpoint", {}, 4},
      {"endpoint-o6", "endpoint", {}, 6},
      {"endpoint-o8", "endpoint", {}, 8},
      {"endpoint-adaptive", "endpoint", {}, std::nullopt, true},
      {"endpoint-reduced", "endpoint", {}, std::nullopt, false, reduced},
      {"endpoint-o4-reduced", "endpoint", {}, 4, false, reduced},
      {"endpoint-o6-reduced", "endpoint", {}, 6, false, reduced},
      {"endpoint-o8-reduced", "endpoint", {}, 8, false, reduced},
      {"endpoint-adaptive-reduced", "endpoint", {}, std::nullopt, true, reduced},
      {"midpoint", "midpoint", {}},
      {"implicit", "implicit", {}},
      {"cvode", "cvode", "adams"},
      {"cvode-bdf", "cvode", "bdf"},
      {"ida", "ida", {}}};
  return all;
}

std::string study_scheme_list() {
  std::string s;
  for (const auto& sc : study_schemes()) s += (s.empty() ? "" : ", ") + sc.label;
  return s;
}

// printf to stdout and to the summary kept for study_summary.txt.
class Report {
 public:
  void line(const char* format, ...) __attribute__((format(printf, 2, 3))) {
    char buf[1024];
    va_list ap;
    va_start(ap, format);
    std::vsnprintf(buf, sizeof buf, format, ap);
    va_end(ap);
    std::printf("%s\n", buf);
    std::fflush(stdout);
    text_ += buf;
    text_ += '\n';
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

bool divides(double step, double interval) {
  const double k = interval / step;
  return k >= 0.999999 && std::abs(k - std::round(k)) <= 1e-6 * std::max(1.0, k);
}

std::vector<double> step_sizes(const StudyArgs& args) {
  std::vector<double> dts = args.dts;
  if (dts.empty() && !args.dt_range.empty()) {
    if (args.dt_range.size() != 2 || !(args.dt_range[0] >= args.dt_range[1]) ||
        !(args.dt_range[1] > 0.0))
      throw hamilton::ModelError("--dt-range: give MAX,MIN with MAX >= MIN > 0 (s)");
    for (double h = args.dt_range[0]; h >= args.dt_range[1] * (1.0 - 1e-9); h /= 2.0)
      dts.push_back(h);
  }
  if (dts.empty())
    dts = args.quick ? std::vector<double>{0.01, 0.005, 0.0025, 0.00125} : paper_step_sizes();
  for (double h : dts)
    if (!(std::isfinite(h) && h > 0.0))
      throw hamilton::ModelError("--dts: step sizes must be positive numbers of seconds");
  std::sort(dts.begin(), dts.end(), std::greater<>());
  dts.erase(std::unique(dts.begin(), dts.end()), dts.end());
  return dts;
}

std::vector<double> tolerances(const StudyArgs& args) {
  std::vector<double> rtols = args.rtols;
  if (rtols.empty())
    rtols = args.quick ? std::vector<double>{1e-4, 1e-6, 1e-8}
                       : std::vector<double>{1e-4, 1e-6, 1e-8, 1e-10};
  for (double r : rtols)
    if (!(std::isfinite(r) && r > 0.0 && r < 1.0))
      throw hamilton::ModelError("--rtols: tolerances must lie in (0, 1)");
  std::sort(rtols.begin(), rtols.end(), std::greater<>());
  return rtols;
}

// The smallest multiple of the largest step that every step divides.
double common_sample_interval(const std::vector<double>& dts) {
  for (int k = 1; k <= 1000; ++k) {
    const double t = k * dts.front();
    if (std::all_of(dts.begin(), dts.end(), [&](double h) { return divides(h, t); })) return t;
  }
  throw hamilton::ModelError(
      "--dts: the step sizes have no common multiple below 1000 times the "
      "largest; give --sample-dt");
}

std::string join(const std::vector<double>& v) {
  std::string s;
  for (double x : v) {
    if (!s.empty()) s += ',';
    s += fmt(x, "%g");
  }
  return s;
}

}  // namespace

const std::vector<double>& paper_step_sizes() {
  static const std::vector<double> dts = {0.05, 0.02, 0.01, 0.005, 0.002, 0.001, 0.0005, 0.0002};
  return dts;
}

int study_command(const StudyArgs& args) {
  hamilton::Model model = hamilton::load_model(args.model);
  const std::vector<double> dts = step_sizes(args);
  const std::vector<double> rtols = tolerances(args);
  const double duration = run_options(model, args.overrides).duration;
  const double sample_dt = args.sample_dt.value_or(common_sample_interval(dts));
  if (!(sample_dt > 0.0) || !divides(sample_dt, duration))
    throw hamilton::ModelError("--sample-dt " + fmt(sample_dt, "%g") +
                               " s must divide the duration " + fmt(duration, "%g") + " s");
  for (double h : dts)
    if (!divides(h, sample_dt))
      throw hamilton::ModelError("--dts: " + fmt(h, "%g") +
                                 " s does not divide the sample interval " + fmt(sample_dt, "%g") +
                                 " s (--sample-dt)");
  const double reference_dt = args.reference_dt.value_or(dts.back());
  if (!(reference_dt > 0.0) || !divides(reference_dt / 4.0, sample_dt))
    throw hamilton::ModelError("--reference-dt: " + fmt(reference_dt, "%g") +
                               " s / 4 must divide the sample interval " + fmt(sample_dt, "%g") +
                               " s");
  const double series_dt = args.time_series_dt.value_or(
      *std::min_element(dts.begin(), dts.end(), [](double a, double b) {
        return std::abs(std::log(a / 1e-3)) < std::abs(std::log(b / 1e-3));
      }));
  const int repeat = std::max(1, args.repeat);

  for (const auto& label : args.schemes)
    if (std::none_of(study_schemes().begin(), study_schemes().end(),
                     [&](const StudyScheme& s) { return s.label == label; }))
      throw hamilton::ModelError("--schemes: unknown scheme '" + label + "' (" +
                                 study_scheme_list() + ")");
  Report report;
  report.line("study of %s (%s): duration %g s, trajectory sampled every %g s", args.model.c_str(),
              model.name.c_str(), duration, sample_dt);
  std::vector<StudyScheme> schemes;
  for (const auto& candidate : study_schemes()) {
    const bool asked =
        std::find(args.schemes.begin(), args.schemes.end(), candidate.label) != args.schemes.end();
    if (!args.schemes.empty() && !asked) continue;
    std::string why;
    if (candidate.formulation && (why = hamilton::reduced_not_applicable(model.system)).empty() &&
        !asked && !hamilton::reduced_formulation_rule(model.system))
      why =
          "auto runs the reduced step up to 12 bodies and along the tree above "
          "(docs/performance.md)";
    if (!why.empty() || !hamilton::scheme_applies(model.system, candidate.name, &why)) {
      if (asked) throw hamilton::ModelError("--schemes: " + why);
      report.line("skipped %s: %s", candidate.label.c_str(), why.c_str());
      continue;
    }
    schemes.push_back(candidate);
  }
  const std::string dir = args.out_dir.empty()
                              ? "study-" + (model.name.empty() ? std::string("model") : model.name)
                              : args.out_dir;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw hamilton::OutputError(dir + ": cannot create the output folder: " + ec.message());

  report.line("step sizes (s): %s; SUNDIALS rtol: %s (atol = rtol/100, output every %g s)",
              join(dts).c_str(), join(rtols).c_str(), sample_dt);
  report.line(
      "timing: median of %d repetition(s) of the stepping loop (steady clock, inside "
      "the scheme's steps only); runs stepping over %g s, and failed runs, timed once",
      repeat, args.repeat_limit);

  // The reference first: every run is judged against it.
  const Reference ref = endpoint_reference(model, args.overrides, reference_dt, sample_dt,
                                           args.reference_order, true);
  report.line(
      "reference: Richardson extrapolation (order %d) of the order-%d endpoint scheme from dt = "
      "%g, %g s (checked against the one from %g, %g s)",
      ref.order, ref.order, ref.dt / 2, ref.dt / 4, ref.dt, ref.dt / 2);
  report.line(
      "reference: observed order of the endpoint scheme %.2f; length scale L = %.4g m "
      "(largest centre-of-mass displacement); estimated error %.2e L",
      ref.observed_order, ref.length_scale, ref.error_estimate);
  report.line(
      "trajectory error: max over bodies of |x_com - x_com,ref| / L, at the final time "
      "and max over the samples");

  long total = 0;
  for (const auto& sc : schemes)
    total += sc.variable_step() ? long(rtols.size()) + (args.sundials_dts ? long(dts.size()) : 0)
                                : long(dts.size());
  std::ofstream series(dir + "/energy_vs_time.csv");
  if (!series) throw hamilton::OutputError(dir + "/energy_vs_time.csv: cannot write");
  series << "scheme,t,dE\n";
  std::vector<std::string> traced;  // schemes in energy_vs_time.csv

  std::printf("%7s %-9s %8s %7s %4s %9s %9s %9s %9s %9s %6s %9s\n", "run", "scheme", "dt[s]",
              "rtol", "ok", "traj@T", "traj max", "max|dE|", "max|g|", "max|Gv|", "it/st",
              "wall[s]");
  // The run that also writes a player page: checked before any run.
  std::optional<std::pair<std::string, double>> html_run;
  if (!args.html_run.empty()) {
    const std::string& label = args.html_run[0];
    double h = 0.0;
    try {
      h = std::stod(args.html_run.at(1));
    } catch (const std::exception&) {
      throw hamilton::ModelError("--html: expected SCHEME,DT (e.g. endpoint,0.001)");
    }
    const bool in_study =
        std::any_of(schemes.begin(), schemes.end(),
                    [&](const StudyScheme& s) { return s.label == label; }) &&
        std::any_of(dts.begin(), dts.end(), [&](double d) { return std::abs(d - h) <= 1e-9 * d; });
    if (!in_study)
      throw hamilton::ModelError("--html: the study has no run of '" + label + "' at dt " +
                                 fmt(h, "%g") + " s (schemes and --dts of this study)");
    html_run.emplace(label, h);
  }
  std::vector<StudyRow> rows;
  std::vector<std::string> drawn;
  long index = 0;
  for (const auto& sc : schemes) {
    std::vector<std::pair<double, std::optional<double>>> sweep;
    if (!sc.variable_step() || args.sundials_dts)
      for (double h : dts) sweep.emplace_back(h, std::nullopt);
    if (sc.variable_step())
      for (double r : rtols) sweep.emplace_back(sample_dt, r);
    for (const auto& [dt, rtol] : sweep) {
      ++index;
      Overrides o = args.overrides;
      o.scheme = sc.name;
      o.dt = dt;
      if (sc.cvode_method) o.cvode_method = sc.cvode_method;
      o.order = sc.order;
      o.adaptive = sc.adaptive;
      // The endpoint rows run augmented unless --formulation says otherwise
      // (the -reduced rows are the reduced step's).
      o.formulation = sc.formulation ? sc.formulation : o.formulation.value_or("augmented");
      if (rtol) {
        o.rtol = *rtol;
        o.atol = *rtol / 100.0;
      }
      hamilton::RunOptions options = run_options(model, o);
      char label[96];
      std::snprintf(label, sizeof label, "[%ld/%ld] %s dt %g%s ", index, total, sc.label.c_str(),
                    dt, rtol ? (" rtol " + fmt(*rtol, "%g")).c_str() : "");
      options.progress = progress_bar(true, label);
      const bool trace = !rtol && std::abs(dt - series_dt) <= 1e-9 * dt;
      EnergyTrace tracer(series, sc.label, std::lround(duration / dt));
      std::unique_ptr<hamilton::viewer::HtmlPlayer> page;
      if (html_run && !rtol && html_run->first == sc.label &&
          std::abs(dt - html_run->second) <= 1e-9 * dt)
        page = std::make_unique<hamilton::viewer::HtmlPlayer>(
            dir + "/" + sc.label + "_dt" + fmt(dt, "%g") + ".html", model, dt, duration);
      hamilton::ObserverChain observers;
      if (trace) observers.add(&tracer);
      observers.add(page.get());
      StudyRun run;
      try {
        run = run_sampled(model, scheme_spec(model, o), options, sample_dt, repeat,
                          observers.empty() ? nullptr : &observers, args.repeat_limit);
      } catch (const hamilton::ModelError& e) {
        report.line("skipped %s: it refuses this model: %s", sc.label.c_str(), e.what());
        break;
      }
      if (trace) traced.push_back(sc.label);
      if (page)
        page->finish(run.description, run.summary.failure
                                          ? std::optional<std::string>(run.summary.failure->reason)
                                          : std::nullopt);
      StudyRow row{sc.label,
                   rtol.has_value(),
                   dt,
                   rtol,
                   run.summary,
                   trajectory_error(run.trajectory, ref.trajectory, ref.length_scale),
                   run.median_step_seconds,
                   run.repetitions};
      const auto& s = row.summary;
      std::printf(
          "%3ld/%-3ld %-9s %8g %7s %4s %9.2e %9.2e %9.2e %9.2e %9.2e %6.2f %9.3g\n", index, total,
          sc.label.c_str(), dt, rtol ? fmt(*rtol, "%.0e").c_str() : "-", s.completed ? "yes" : "NO",
          row.error.final, row.error.max, s.energy.max_abs, s.position.max_abs, s.velocity.max_abs,
          s.step_attempts ? double(s.newton_iterations_total) / double(s.step_attempts) : 0.0,
          row.median_step_seconds);
      if (!s.completed) std::printf("        failed: %s\n", s.failure->reason.c_str());
      std::fflush(stdout);
      rows.push_back(std::move(row));
    }
    if (std::any_of(rows.begin(), rows.end(), [&](auto& r) { return r.scheme == sc.label; }))
      drawn.push_back(sc.label);
  }
  series.close();

  // Is the reference accurate enough to judge every run?
  double smallest = INFINITY;
  for (const auto& r : rows)
    if (r.summary.completed && std::isfinite(r.error.max))
      smallest = std::min(smallest, r.error.max);
  if (std::isfinite(smallest))
    report.line(
        "reference check: smallest trajectory error judged %.2e, %.3g times the "
        "reference's estimated error %.2e%s",
        smallest, smallest / std::max(ref.error_estimate, 1e-300), ref.error_estimate,
        smallest < 10.0 * ref.error_estimate
            ? " (below 10x: those runs are at the reference's resolution; take a "
              "smaller --reference-dt)"
            : "");

  write_study_csv(dir + "/study.csv", model.name, rows);
  {
    std::ofstream f(dir + "/study_summary.txt");
    f << report.text();
    if (!f) throw hamilton::OutputError(dir + "/study_summary.txt: cannot write");
  }
  std::printf("table: %s/study.csv, notes: %s/study_summary.txt\n", dir.c_str(), dir.c_str());
  if (args.plots) {
    const auto scripts = write_study_plots(dir, model.name.empty() ? args.model : model.name, rows,
                                           drawn, series_dt, traced);
    if (!gnuplot_available()) {
      hamilton::logger()->warn(
          "gnuplot not found (apt-get install gnuplot-nox): plots skipped, scripts left in {}",
          dir);
    } else {
      std::string list;
      for (const auto& script : scripts) {
        std::string error;
        if (!run_gnuplot(dir + "/" + script, &error))
          throw hamilton::OutputError(dir + "/" + script + ": " + error);
        list += ' ';
        list += script.substr(0, script.size() - 3);
        list += ".png";
      }
      std::printf("plots in %s:%s\n", dir.c_str(), list.c_str());
    }
  }
  return kSuccess;
}

}  // namespace msim
