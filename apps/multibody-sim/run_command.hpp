#pragma once
// multibody-sim run MODEL: one simulation, CSV trajectory and JSON summary.

#include <string>

#include "run_setup.hpp"

namespace msim {

struct RunArgs {
  std::string model;
  Overrides overrides;
  std::string out;                  // CSV path; empty: none
  std::string summary_json;         // path or "-"; empty: none
  bool quiet = false;               // no human summary, no progress
  std::string reactions;            // CSV of joint reaction forces; empty: none
  std::string joints;               // CSV of joint coordinates and rates; empty: none
  bool step_reduction = false;      // halve and retry failed steps, whatever the model says
  std::string html;                 // the 3-D player page; empty: none
  std::string poses;                // CSV of body positions and quaternions; empty: none
  bool project_velocities = false;  // observers see v projected onto G v + g_t = 0
};

int run_command(const RunArgs& args);

}  // namespace msim
