#pragma once
// The sweep file (docs/sweeps.md): which model, which parameters over which
// values, the settings every run shares, and what each run records.
//
// The runs are the product of the `parameters:` axes (the last one varies
// fastest); an axis is a list of values, a range (linear or log) or a
// number of random samples of several parameters at once (seeded: run k's
// values depend only on the seed and k). Run ids count from 0 in that order.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model/yaml_reader.hpp"
#include "sweep_model_path.hpp"

namespace msim {

// A value made from a number: the shortest text that reads back as `x`.
SweepValue number_value(double x);
// The shortest decimal text that reads back as exactly `x` (std::to_chars).
std::string number_text(double x);

// A parameter addressed in the model, with where the sweep file names it.
struct SweepParameter {
  ModelPath path;
  hamilton::FieldLocation where;
};

// One factor of the product.
struct SweepAxis {
  std::vector<SweepParameter> parameters;  // one, or several for random samples
  // A list or range: values[i] for the one parameter.
  std::vector<SweepValue> values;
  std::vector<hamilton::FieldLocation> value_where;  // each value's place in the file
  // Random samples: parameter j uniform in [low[j], high[j]] (log: log-uniform).
  long samples = 0;
  std::uint64_t seed = 0;
  std::vector<double> low, high;
  std::vector<bool> log;

  long size() const { return samples > 0 ? samples : static_cast<long>(values.size()); }
  // The values of entry i, one per parameter.
  std::vector<SweepValue> at(long i) const;
};

// A quantity recorded per run (a column of the table).
struct SweepQuantity {
  enum class Signal { JointCoordinate, JointRate, BodyPosition, BodyVelocity, Force, Torque };
  enum class Reduce { End, Max, Min, MaxAbs, FirstAbove, FirstBelow, FirstAbsAbove };
  std::string name;  // the column
  Signal signal = Signal::JointCoordinate;
  std::string target;      // the joint or body
  std::string coordinate;  // a joint coordinate's name; empty: the joint's first
  int component = 0;       // x, y, z (0..2) or 3: the magnitude
  Reduce reduce = Reduce::End;
  double threshold = 0.0;  // for the first_time_* reductions
  hamilton::FieldLocation where;
};

struct SweepSpec {
  std::string file;          // the sweep file
  std::string model_source;  // the model file, or the sweep file for an inline `model:`
  std::string model_text;    // the text parsed for each run
  bool inline_model = false;
  std::vector<std::pair<SweepParameter, SweepValue>> fixed;  // `set:`, every run
  std::vector<SweepAxis> axes;
  std::optional<double> energy_limit;  // as `run --energy-limit`
  std::vector<std::string> summary;    // summary columns, in order
  std::vector<SweepQuantity> quantities;
  std::string trajectories;  // folder for each run's CSV (relative to the table); empty: none

  long run_count() const;
  // Every parameter, axis by axis: the parameter columns of the table.
  std::vector<const SweepParameter*> parameters() const;
  // Run `id`'s values, in parameters() order.
  std::vector<SweepValue> values(long id) const;
};

// The summary columns there are, with their meaning (for docs and errors).
const std::vector<std::string>& summary_columns();

// Reads and checks a sweep file; errors are ModelFileError "FILE:LINE:COL: FIELD: reason".
SweepSpec read_sweep(const std::string& path);

}  // namespace msim
