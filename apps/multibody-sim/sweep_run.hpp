#pragma once
// One run of a sweep: its model (the sweep's model with the run's values
// written into the YAML document, then loaded as any model file is), its
// own Simulation, and its row of the results table.

#include <string>
#include <vector>

#include "hamilton/simulation.hpp"
#include "sweep_spec.hpp"

namespace msim {

// A finished run: its table row (without the line break) and what it cost.
struct RunRow {
  long id = 0;
  std::string line;
  bool completed = false;
  double load_seconds = 0.0;  // model load and set-up
  double run_seconds = 0.0;   // stepping with the recording
};

// A parameter path the model does not have: "SWEEP:LINE:COL: FIELD: reason"
// at the parameter in the sweep file.
class SweepPathError : public hamilton::ModelError {
 public:
  using hamilton::ModelError::ModelError;
};

// A CSV cell: quoted (with "" for ") when it holds a ',', '"' or a line break.
std::string csv_cell(const std::string& text);

class SweepRunner {
 public:
  // `table_dir`: the results table's folder (trajectory CSVs go below it).
  SweepRunner(const SweepSpec& spec, std::string table_dir);

  const SweepSpec& spec() const { return spec_; }
  // The table's first line.
  std::string header() const;
  // The cells of run id's parameter values, joined by ','.
  std::string parameter_cells(long id) const;

  // The Simulation of a model with `values` (SweepSpec::parameters() order)
  // and the duration to run it for. A path the model lacks is a
  // ModelFileError at the parameter's place in the sweep file; a model the
  // values make invalid, the loader's ModelError.
  struct Prepared {
    hamilton::Simulation sim;
    double duration;
  };
  Prepared prepare(const std::vector<SweepValue>& values) const;

  // Runs run `id`. A model or recording its values make invalid is a row
  // with completed 0 and the reason; only an OutputError is thrown.
  RunRow run(long id) const;

 private:
  const SweepSpec& spec_;
  std::string table_dir_;
};

}  // namespace msim
