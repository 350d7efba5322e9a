#pragma once
// The one-line text of a failed step, shared by simulate() (and so the
// command line) and the embedding API's Simulation, so that a host sees the
// same reason the CLI prints.

#include <string>

#include "hamilton/scheme.hpp"

namespace hamilton {

/// The reason for a failed step as one line: the scheme's reason, the time
/// t (s) at the start of the step, the 1-based step index, and the equation
/// with the largest residual when the scheme named one.
std::string describe_failure(const StepReport& report, double t, long step);

/// `report` unchanged, or turned into a NonFinite failure when it says Ok
/// but the state after the step has a non-finite coordinate or rate.
StepReport check_finite(const StepReport& report, const State& after);

/// The one-line reason for stopping when the relative energy change |dE|
/// exceeded `limit` (both relative to the energy scale) at time t (s, end
/// of the step) in step `step`.
std::string describe_energy_divergence(double energy_change, double limit, double t, long step);

/// The one-line reason for a run stopped by its cancel flag at time t (s)
/// before step `step` (1-based; the steps before it are done); `cause`,
/// when given, says by what ("SIGINT").
std::string describe_interruption(double t, long step, const std::string& cause = {});

}  // namespace hamilton
