#pragma once
// The `initial:` block of a YAML model (docs/model-format.md): initial
// conditions given by joint coordinates and rates,
//
//   initial:
//     joint_positions: {hinge1: 0.5, slide: 0.1, base: [0.2, 0.0, 1.0]}
//     joint_velocities: {hinge1: 2.0}
//
// a number per one-coordinate joint, a list (in the joint's coordinate
// order) for a joint with several. Each value is held by make_consistent
// (effects/joint_targets.hpp); the bodies' poses are the starting guess.
//
// Internal to hamilton_model (includes yaml-cpp through yaml_reader.hpp).

#include <vector>

#include "hamilton/initial_conditions.hpp"
#include "yaml_reader.hpp"

namespace hamilton {

// The held rows `initial` asks for, on the finalized `system` at time t0
// (s). Errors at the entry: an unknown joint (with a did-you-mean), a joint
// without coordinates, the wrong number of values.
std::vector<HeldRow> read_initial_joint_targets(const YamlField& initial, const System& system,
                                                double t0);

}  // namespace hamilton
