#pragma once
// An Observer that writes one CSV row per reported state:
//   t, every coordinate, every rate, E, dE, the energy account (E - E0,
//   dissipated, supplied, balance = E - E0 + dissipated - supplied, all J),
//   then the signed position and velocity constraint values (one column per
//   row for up to 12 rows, else their max |.|).
// Rows are written whole, so a run that stops early leaves a valid file;
// every write is checked (OutputError naming the file).
// Units: s, m (or 1 for directors), m/s, J, relative, J, constraint units.

#include <string>

#include "hamilton/output_file.hpp"
#include "hamilton/simulator.hpp"

namespace hamilton {

class CsvWriter final : public Observer {
 public:
  /// Throws OutputError naming the path when it cannot be opened.
  explicit CsvWriter(const std::string& path);
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  void on_start(const System& system, const State& s0) override;
  void on_step(const State& s, const Sample& sample, const MetricsAccumulator& m) override;

  /// Flushes and closes; throws OutputError when the file could not be written.
  void close() { file_.close(); }

  static constexpr int kMaxConstraintColumns = 12;

 private:
  void write_row(const State& s, const Sample& sample, const Vector& g, const Vector& gv);
  OutputFile file_;
  bool per_row_ = true;
  double E0_ = 0.0;  // J, the initial state's energy
  std::string line_;
};

}  // namespace hamilton
