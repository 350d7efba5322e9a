#pragma once
// An Observer that writes the joint reaction forces (reaction_forces.hpp)
// as CSV, one row per reported state:
//   t, then for every joint JOINT.Fx, JOINT.Fy, JOINT.Fz (N) and
//   JOINT.Tx, JOINT.Ty, JOINT.Tz (N m, about the joint point), components
//   in the joint frame, acting on the body reaction_forces.hpp says (B of a
//   frame joint, A when B is the world). No comment lines.
// For the Hamilton's-law schemes the row at t is the force of the step that
// ended at t (taken as in the step equations); for CVODE and IDA it is the
// multiplier at t. Multiplier-free schemes (implicit) are refused.

#include <string>

#include "hamilton/output_file.hpp"
#include "hamilton/scheme.hpp"
#include "hamilton/simulator.hpp"

namespace hamilton {

class ReactionCsvWriter final : public Observer {
 public:
  /// Throws OutputError naming the path when it cannot be opened, and
  /// ModelError for a scheme without multipliers or a model without joints.
  ReactionCsvWriter(const std::string& path, const Scheme& scheme);
  ReactionCsvWriter(const ReactionCsvWriter&) = delete;
  ReactionCsvWriter& operator=(const ReactionCsvWriter&) = delete;

  void on_start(const System& system, const State& s0) override;
  void on_step(const State& s, const Sample& sample, const MetricsAccumulator& m) override;
  /// Flushes and closes; throws OutputError when the file could not be written.
  void close() { file_.close(); }

 private:
  void write_row(const State& s, double h);
  bool step_multipliers_;  ///< Hamilton's law: lambda belongs to the step just taken
  const Scheme& scheme_;   ///< asked for the last sub-step of a composed or adaptive step
  OutputFile file_;        ///< opened after the scheme is checked
  const System* system_ = nullptr;
  Vector q_before_;
  double t_before_ = 0.0;
  std::string line_;
};

}  // namespace hamilton
