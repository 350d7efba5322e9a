#include "study_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

#include "exit_codes.hpp"
#include "gnuplot.hpp"
#include "hamilton/errors.hpp"
#include "hamilton/logging.hpp"
#include "model/load_model.hpp"

namespace msim {

namespace {

// Records |dE| against time for the energy-vs-time plot, thinned to ~4000 points.
class EnergyTrace final : public hamilton::Observer {
 public:
  explicit EnergyTrace(long expected_steps) : every_(std::max(1L, expected_steps / 4000)) {}
  void on_step(const hamilton::State& s, const hamilton::Sample& sample,
               const hamilton::MetricsAccumulator&) override {
    if (++count_ % every_ == 0) points.emplace_back(s.t, sample.energy_change);
  }
  std::vector<std::pair<double, double>> points;

 private:
  long every_;
  long count_ = 0;
};

// A scheme as the study labels it: cvode appears twice, Adams and BDF.
struct StudyScheme {
  std::string label;
  std::string name;
  std::optional<std::string> cvode_method;
  bool variable_step() const { return name == "cvode" || name == "ida"; }
};

const std::vector<StudyScheme>& study_schemes() {
  static const std::vector<StudyScheme> all = {
      {"endpoint", "endpoint", {}}, {"midpoint", "midpoint", {}},  {"implicit", "implicit", {}},
      {"cvode", "cvode", "adams"},  {"cvode-bdf", "cvode", "bdf"}, {"ida", "ida", {}}};
  return all;
}

struct StudyRow {
  std::string scheme;
  double dt;
  std::optional<double> rtol;  // set for the tolerance sweep
  hamilton::RunSummary summary;
  double median_step_seconds;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string fmt(double x, const char* f = "%.3e") {
  if (!std::isfinite(x)) return "nan";
  char buf[48];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

void write_study_csv(const std::string& path, const std::string& model,
                     const std::vector<StudyRow>& rows, int repeat) {
  std::ofstream f(path);
  if (!f) throw hamilton::OutputError(path + ": cannot write the study table");
  f << "model,scheme,dt,rtol,steps,completed,failure_time,energy_rms,energy_max_abs,energy_norm,"
       "energy_projected_rms,energy_projected_max_abs,position_max_abs,position_rms,"
       "velocity_max_abs,velocity_rms,newton_per_step,newton_max,internal_steps,"
       "step_seconds_median,us_per_step,repeats,energy_growth_time,energy_final\n";
  for (const auto& r : rows) {
    const auto& s = r.summary;
    const double per_step = s.steps ? r.median_step_seconds / double(s.steps) : 0.0;
    f << model << ',' << r.scheme << ',' << fmt(r.dt, "%.6g") << ','
      << (r.rtol ? fmt(*r.rtol, "%.3g") : std::string()) << ',' << s.steps << ','
      << (s.completed ? "true" : "false") << ','
      << (s.failure ? fmt(s.failure->time, "%.6g") : std::string()) << ',' << fmt(s.energy.rms())
      << ',' << fmt(s.energy.max_abs) << ',' << fmt(s.energy.norm()) << ','
      << fmt(s.energy_projected.rms()) << ',' << fmt(s.energy_projected.max_abs) << ','
      << fmt(s.position.max_abs) << ',' << fmt(s.position.rms()) << ',' << fmt(s.velocity.max_abs)
      << ',' << fmt(s.velocity.rms()) << ','
      << fmt(s.steps ? double(s.newton_iterations_total) / double(s.steps) : 0.0, "%.3f") << ','
      << s.newton_iterations_max << ',' << s.internal_steps << ','
      << fmt(r.median_step_seconds, "%.6g") << ',' << fmt(per_step * 1e6, "%.4g") << ',' << repeat
      << ',' << (s.energy_growth_time ? fmt(*s.energy_growth_time, "%.6g") : std::string()) << ','
      << fmt(s.energy.final) << '\n';
  }
}

std::string scheme_list(const std::vector<StudyScheme>& schemes) {
  std::string s;
  for (const auto& n : schemes) s += (s.empty() ? "" : " ") + n.label;
  return s;
}

void write_plot_scripts(const std::string& dir, const std::string& title,
                        const std::vector<StudyScheme>& schemes, double series_dt) {
  const std::string list = scheme_list(schemes);
  {
    std::ofstream g(dir + "/energy_rms_vs_dt.gp");
    g << "# rms relative energy change against the step size, one line per scheme.\n"
         "set terminal pngcairo size 900,650 noenhanced\n"
         "set output 'energy_rms_vs_dt.png'\n"
         "set datafile separator ','\n"
         "set logscale xy\nset format y '%.0e'\nset grid\nset key outside right\n"
         "set xlabel 'time step dt (s)'\nset ylabel 'rms energy change dE (relative)'\n"
      << "set title '" << title << ": rms energy change vs dt'\n"
      << "schemes = '" << list << "'\n"
      << "plot for [s in schemes] 'study.csv' using (strcol(2) eq s && strcol(4) eq '' ? $3 : "
         "NaN):8 "
         "with linespoints pt 7 title s\n";
  }
  {
    std::ofstream g(dir + "/energy_vs_time.gp");
    g << "# |dE| against time at one step size, one line per scheme.\n"
         "set terminal pngcairo size 900,650 noenhanced\n"
         "set output 'energy_vs_time.png'\n"
         "set datafile separator ','\n"
         "set logscale y\nset format y '%.0e'\nset grid\nset key outside right\n"
         "set xlabel 'time t (s)'\nset ylabel '|dE| (relative energy change)'\n"
      << "set title '" << title << ": energy change vs time at dt = " << series_dt << " s'\n"
      << "schemes = '" << list << "'\n"
      << "plot for [s in schemes] 'energy_vs_time.csv' using 2:(strcol(1) eq s ? abs($3) : NaN) "
         "with lines title s\n";
  }
}

}  // namespace

const std::vector<double>& paper_step_sizes() {
  static const std::vector<double> dts = {0.05, 0.02, 0.01, 0.005, 0.002, 0.001, 0.0005, 0.0002};
  return dts;
}

int study_command(const StudyArgs& args) {
  hamilton::Model model = hamilton::load_model(args.model);
  std::vector<double> dts = args.dts.empty() ? paper_step_sizes() : args.dts;
  if (args.quick && args.dts.empty()) dts = {0.01, 0.005, 0.002, 0.001};
  std::vector<StudyScheme> schemes;
  for (const auto& candidate : study_schemes()) {
    const bool asked =
        std::find(args.schemes.begin(), args.schemes.end(), candidate.label) != args.schemes.end();
    if (!args.schemes.empty() && !asked) continue;
    std::string why;
    if (!hamilton::scheme_applies(model.system, candidate.name, &why)) {
      if (asked) throw hamilton::ModelError("--schemes: " + why);
      hamilton::logger()->info("study: skipping {}: {}", candidate.label, why);
      continue;
    }
    schemes.push_back(candidate);
  }
  for (const auto& label : args.schemes)
    if (std::none_of(study_schemes().begin(), study_schemes().end(),
                     [&](const StudyScheme& s) { return s.label == label; }))
      throw hamilton::ModelError("--schemes: unknown scheme '" + label +
                                 "' (endpoint, midpoint, implicit, cvode, cvode-bdf, ida)");
  const std::string dir = args.out_dir.empty()
                              ? "study-" + (model.name.empty() ? std::string("model") : model.name)
                              : args.out_dir;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw hamilton::OutputError(dir + ": cannot create the output folder: " + ec.message());

  std::vector<StudyRow> rows;
  std::ofstream series(dir + "/energy_vs_time.csv");
  if (!series) throw hamilton::OutputError(dir + "/energy_vs_time.csv: cannot write");
  series << "scheme,t,dE\n";
  std::printf("%-9s %8s %8s %6s %5s %10s %10s %10s %10s %7s %9s\n", "scheme", "dt[s]", "rtol",
              "steps", "done", "rms dE", "max|dE|", "max|g|", "max|gdot|", "it/step", "us/step");
  auto run_one = [&](const StudyScheme& sc, double dt, std::optional<double> rtol) {
    Overrides o = args.overrides;
    o.scheme = sc.name;
    if (sc.cvode_method) o.cvode_method = sc.cvode_method;
    if (rtol) {
      o.rtol = *rtol;
      o.atol = *rtol / 100.0;
    }
    o.dt = dt;
    const hamilton::SchemeSpec spec = scheme_spec(model, o);
    const hamilton::RunOptions options = run_options(model, o);
    const bool trace = !rtol && std::abs(dt - args.time_series_dt) <= 1e-12 * dt;
    StudyRow row{sc.label, dt, rtol, {}, 0.0};
    std::vector<double> times;
    for (int rep = 0; rep < std::max(1, args.repeat); ++rep) {
      auto scheme = hamilton::make_scheme(model.system, spec);
      EnergyTrace tracer(std::lround(options.duration / dt));
      auto s = hamilton::simulate(model.system, *scheme, model.initial.state, options,
                                  trace && rep == 0 ? &tracer : nullptr);
      times.push_back(s.step_seconds);
      if (rep == 0) {
        row.summary = s;
        for (auto [t, dE] : tracer.points) series << sc.label << ',' << t << ',' << dE << '\n';
      }
    }
    row.median_step_seconds = median(times);
    const auto& s = row.summary;
    std::printf("%-9s %8g %8s %6ld %5s %10.3e %10.3e %10.3e %10.3e %7.2f %9.3g\n", sc.label.c_str(),
                dt, rtol ? fmt(*rtol, "%.0e").c_str() : "-", s.steps, s.completed ? "yes" : "NO",
                s.energy.rms(), s.energy.max_abs, s.position.max_abs, s.velocity.max_abs,
                s.steps ? double(s.newton_iterations_total) / double(s.steps) : 0.0,
                s.steps ? 1e6 * row.median_step_seconds / double(s.steps) : 0.0);
    if (!s.completed) std::printf("          failed: %s\n", s.failure->reason.c_str());
    std::fflush(stdout);
    rows.push_back(std::move(row));
  };
  for (const auto& sc : schemes) {
    for (double dt : dts) run_one(sc, dt, std::nullopt);
    if (sc.variable_step())
      for (double rtol : args.rtols) run_one(sc, args.time_series_dt, rtol);
  }
  series.close();
  write_study_csv(dir + "/study.csv", model.name, rows, std::max(1, args.repeat));
  std::printf("table: %s/study.csv (timing: median of %d run(s), stepping only)\n", dir.c_str(),
              std::max(1, args.repeat));
  if (args.plots) {
    write_plot_scripts(dir, model.name.empty() ? args.model : model.name, schemes,
                       args.time_series_dt);
    if (!gnuplot_available()) {
      hamilton::logger()->warn(
          "gnuplot not found (apt-get install gnuplot-nox): plots skipped, "
          "scripts left in {}",
          dir);
    } else {
      for (const char* script : {"energy_rms_vs_dt.gp", "energy_vs_time.gp"}) {
        std::string error;
        if (!run_gnuplot(dir + "/" + script, &error))
          throw hamilton::OutputError(dir + "/" + script + ": " + error);
      }
      std::printf("plots: %s/energy_rms_vs_dt.png, %s/energy_vs_time.png\n", dir.c_str(),
                  dir.c_str());
    }
  }
  return kSuccess;
}

}  // namespace msim
