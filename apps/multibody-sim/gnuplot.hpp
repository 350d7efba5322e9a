#pragma once
// Plots are drawn by gnuplot (Debian package gnuplot-nox): we write a script
// beside the data and run it, rather than drawing by hand.

#include <string>

namespace msim {

bool gnuplot_available();
// Runs `script_path` with gnuplot from its directory; false (with the reason) on failure.
bool run_gnuplot(const std::string& script_path, std::string* error);

}  // namespace msim
