#pragma once
// The study's plots, as gnuplot scripts beside their data:
//   wp_trajectory.png   work-precision: trajectory error (final time, max over
//                       the run) vs stepping wall time, one line per scheme
//   wp_energy.png       work-precision: max |dE| vs wall time
//   wp_constraint.png   work-precision: max |g| and max |G v| vs wall time
//   error_vs_dt.png     trajectory error, max |dE| and max |G v| vs dt, with
//                       order-1 and order-2 lines
//   energy_rms_vs_dt.png  rms dE vs dt (the paper's Figs. 3a-13a)
//   energy_vs_time.png  |dE| vs t at one dt for the `traced` schemes (from
//                       energy_vs_time.csv, failed runs included)
// Data: wp.dat and dt_sweeps.dat, one block per scheme (gnuplot `index`).

#include <string>
#include <vector>

#include "study_table.hpp"

namespace msim {

// Writes the data files and scripts; returns the scripts to run. Only
// completed runs are drawn; values below 1e-17 (exact zeros) are drawn at
// 1e-17 on the log axes.
std::vector<std::string> write_study_plots(const std::string& dir, const std::string& title,
                                           const std::vector<StudyRow>& rows,
                                           const std::vector<std::string>& scheme_order,
                                           double series_dt,
                                           const std::vector<std::string>& traced);

}  // namespace msim
