#pragma once
// multibody-sim study MODEL: every applicable scheme over a list of step
// sizes, a table of the metrics and their cost, and plots:
//   energy_rms_vs_dt.png    rms energy change vs dt per scheme (log-log, as
//                           in the paper's Figs. 3a-13a)
//   energy_vs_time.png      |dE| against time at one dt per scheme
// Files: study.csv (one row per run), energy_vs_time.csv, *.gp scripts.

#include <string>
#include <vector>

#include "run_setup.hpp"

namespace msim {

struct StudyArgs {
  std::string model;
  // Scheme labels: endpoint, midpoint, implicit, cvode (Adams), cvode-bdf,
  // ida; empty: all that apply.
  std::vector<std::string> schemes;
  // CVODE/IDA relative tolerances to sweep at the output interval
  // time_series_dt (atol = rtol / 100); empty: no tolerance sweep.
  std::vector<double> rtols;
  std::vector<double> dts;       // empty: the paper's list
  double time_series_dt = 1e-3;  // dt of the energy-vs-time plot
  std::string out_dir;           // empty: study-<model name>
  int repeat = 1;                // timing: median over repeats
  bool plots = true;
  bool quick = false;   // fewer step sizes, for CI
  Overrides overrides;  // duration, tolerances
};

int study_command(const StudyArgs& args);

// The step sizes of the paper's study, s.
const std::vector<double>& paper_step_sizes();

}  // namespace msim
