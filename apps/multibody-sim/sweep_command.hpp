#pragma once
// multibody-sim sweep FILE --out results.csv: many runs of one model with
// parameters varied (sweep_spec.hpp), on threads or across MPI processes,
// one row per run in run-id order (docs/sweeps.md).

#include <string>

namespace msim {

struct SweepArgs {
  std::string file;
  std::string out;         // the results table
  int threads = 0;         // 0: the cores (one per process under MPI)
  bool resume = false;     // keep the rows of `out` and skip their runs
  bool overwrite = false;  // start `out` afresh
  bool quiet = false;      // no progress, no closing summary
};

int sweep_command(const SweepArgs& args);

}  // namespace msim
