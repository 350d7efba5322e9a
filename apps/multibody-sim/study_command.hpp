#pragma once
// multibody-sim study MODEL: what accuracy costs. Every applicable scheme
// runs over a sweep (step sizes for the fixed-step schemes, tolerances for
// the SUNDIALS ones); each run is measured against a reference solution
// (Richardson extrapolation of the endpoint scheme, study_reference.hpp) on
// the trajectory all schemes share (study_trajectory.hpp), and for its
// energy and constraint errors, Newton iterations and stepping time (median
// of --repeat runs). Writes study.csv, study_summary.txt and the plots of
// study_plots.hpp.

#include <optional>
#include <string>
#include <vector>

#include "run_setup.hpp"

namespace msim {

struct StudyArgs {
  std::string model;
  // Scheme labels: endpoint, midpoint, implicit, cvode (Adams), cvode-bdf,
  // ida; empty: all that apply.
  std::vector<std::string> schemes;
  // CVODE/IDA relative tolerances to sweep (atol = rtol / 100) at the
  // output interval sample_dt; empty: 1e-4, 1e-6, 1e-8, 1e-10.
  std::vector<double> rtols;
  std::vector<double> dts;       // step sizes; empty: dt_range, else the paper's list
  std::vector<double> dt_range;  // {max, min}: max, max/2, max/4, ... down to min
  // Also run CVODE/IDA over the step sizes (as output intervals) at the
  // model's tolerances, as in the paper's figures.
  bool sundials_dts = false;
  std::optional<double> sample_dt;       // common output times; default: least common multiple
  std::optional<double> reference_dt;    // h of the reference; default: the smallest dt
  int reference_order = 4;               // of the reference's endpoint runs (2 or 4)
  std::optional<double> time_series_dt;  // dt of the energy-vs-time plot; default: closest to 1 ms
  std::string out_dir;                   // empty: study-<model name>
  int repeat = 1;                        // timing: median over repeats
  double repeat_limit = 5.0;             // s: runs stepping longer than this are timed once
  bool plots = true;
  bool quick = false;   // fewer step sizes and tolerances, for CI
  Overrides overrides;  // duration, tolerances
  // {scheme label, dt}: that run also writes the 3-D player page
  // OUT_DIR/SCHEME_dtDT.html; empty: none.
  std::vector<std::string> html_run;
};

int study_command(const StudyArgs& args);

// The step sizes of the paper's study, s.
const std::vector<double>& paper_step_sizes();

}  // namespace msim
