#pragma once
// Small valid model files as text, shared by the tests that edit or extend
// them (the line numbers in the comments are the file's lines).

#include <cstdio>
#include <string>

#include "hamilton/types.hpp"

namespace hamilton::testing {

// A 3-vector as a YAML flow sequence, every digit kept (%.17g).
inline std::string yaml_vector(const Vector3& v) {
  char b[128];
  std::snprintf(b, sizeof b, "[%.17g, %.17g, %.17g]", v.x(), v.y(), v.z());
  return b;
}

// A rod hinged to the world with a ball tied to its tip by a distance joint.
inline constexpr const char* kRodAndBall =
    "bodies:\n"                                               // 1
    "  - name: rod\n"                                         // 2
    "    type: rigid_body\n"                                  // 3
    "    mass: 1.0\n"                                         // 4
    "    centre_of_mass: [0.5, 0, 0]\n"                       // 5
    "    inertia: {ixx: 5.0e-7, iyy: 0.0833, izz: 0.0833}\n"  // 6
    "    position: [0, 0, 0]\n"                               // 7
    "    orientation: {rpy: [0, 0, 0]}\n"                     // 8
    "  - name: ball\n"                                        // 9
    "    type: particle\n"                                    // 10
    "    mass: 1.0\n"                                         // 11
    "    position: [1.5, 0, 0]\n"                             // 12
    "joints:\n"                                               // 13
    "  - name: hinge\n"                                       // 14
    "    type: revolute\n"                                    // 15
    "    bodies: [world, rod]\n"                              // 16
    "    frame_A: {position: [0, 0, 0], axis: [0, -1, 0]}\n"  // 17
    "    frame_B: {position: [0, 0, 0], axis: [0, -1, 0]}\n"  // 18
    "  - name: tie\n"                                         // 19
    "    type: distance\n"                                    // 20
    "    bodies: [rod, ball]\n"                               // 21
    "    point_A: [1.0, 0, 0]\n"                              // 22
    "    length: 0.5\n";                                      // 23

// A body on a hinge whose angle is driven: 0.5 sin(2 pi t) rad.
inline constexpr const char* kDrivenHinge = R"(
bodies:
  - {name: a, type: rigid_body, mass: 1, inertia: {ixx: 0.2, iyy: 0.2, izz: 0.3}, position: [0, 0, 0]}
joints:
  - {name: ha, type: revolute, bodies: [world, a], anchor: [0, 0, 0], axis: [0, 0, 1]}
  - name: motor
    type: prescribed_motion
    joint: ha
    position: {function: sine, amplitude: 0.5, frequency: 1, offset: 0}
)";

}  // namespace hamilton::testing
