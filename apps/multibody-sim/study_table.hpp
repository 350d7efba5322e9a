#pragma once
// The study's table: one row per run, written as study.csv.

#include <optional>
#include <string>
#include <vector>

#include "hamilton/simulator.hpp"
#include "study_trajectory.hpp"

namespace msim {

struct StudyRow {
  std::string scheme;          // study label: endpoint, ..., cvode-bdf, ida
  bool tolerance_sweep;        // a SUNDIALS run of the tolerance sweep
  double dt;                   // s: step, or output interval for SUNDIALS
  std::optional<double> rtol;  // SUNDIALS runs: the relative tolerance (atol = rtol / 100)
  hamilton::RunSummary summary;
  TrajectoryError error;  // against the reference, relative to its length scale
  double median_step_seconds;
  int repetitions;  // runs timed (fewer than --repeat for failed or long runs)
};

// Column order is documented in docs/cli.md (study).
void write_study_csv(const std::string& path, const std::string& model,
                     const std::vector<StudyRow>& rows);

// "%.3e" and the like; "nan" for a non-finite x.
std::string fmt(double x, const char* format = "%.3e");

}  // namespace msim
