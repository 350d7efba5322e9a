#pragma once
// The N-link chain of Scene S3 (docs/theory.md) built in code, for any N: N uniform rods
// (m = 0.1 kg, L = 0.1 m, axial inertia m r^2 / 2 with r = 0.001 m,
// transverse m L^2 / 12) hinged end to end, rod 1 hinged to the world at the
// origin, all hinge axes along -y, released straight along +x at rest under
// g = 9.81 m/s^2; dt 0.001 s, T = 5 s, energy scale N m g L. It is the model
// scripts/make_chain.py writes as models/S3_chain_N<N>.yaml (same bodies,
// joints, names and settings), without a file: benchmarks and tests use it
// for sizes no file is kept for (N = 10000 loads in a fraction of a second).

#include "model.hpp"

namespace hamilton {

// Effects declared on top of the chain, so that the same chain can be compared
// with and without each (benchmarks/bench_step.cpp BM_EffectCost, BM_ContactCost).
struct ChainEffects {
  bool gravity = true;         // Scene S3 (docs/theory.md)
  bool joint_springs = false;  // on every hinge: 0.01 N m/rad about the straight chain
  bool joint_dampers = false;  // on every hinge: 1e-4 N m s/rad
  bool point_springs = false;  // midpoint of rod k to midpoint of rod k+1: 10 N/m, rest L
  int stopped_hinges = 0;      // dead stops (e = 0) at stop_lower, stop_upper (rad) on the
  double stop_lower = 0.0, stop_upper = 0.0;  // first hinges from the world
  double ground_depth = 0.0;  // > 0: a ground plane this far below the pivot (m) under
                              // every rod's distal end (frictionless, e = 0)
};

Model make_chain_model(int links, const ChainEffects& effects = {});

}  // namespace hamilton
