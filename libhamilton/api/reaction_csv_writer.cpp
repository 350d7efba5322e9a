#include "hamilton/reaction_csv_writer.hpp"

#include "hamilton/errors.hpp"
#include "hamilton/reaction_forces.hpp"

namespace hamilton {

namespace {
bool checked_multipliers_of_step(const Scheme& scheme) {
  require_multipliers(scheme);
  return multipliers_of_step(scheme);
}
}  // namespace

ReactionCsvWriter::ReactionCsvWriter(const std::string& path, const Scheme& scheme)
    : step_multipliers_(checked_multipliers_of_step(scheme)),
      scheme_(scheme),
      file_(path, "the reaction forces") {}

void ReactionCsvWriter::on_start(const System& system, const State& s0) {
  system_ = &system;
  if (system.constraints().size() == system.internal_constraint_count())
    throw ModelError("reaction forces: the model has no joints");
  std::string header = "t";
  // No comment lines: every CSV we write is read by a default
  // pandas.read_csv. Which body each wrench acts on is the rule of
  // reaction_forces.hpp (docs/cli.md).
  for (const auto& r : joint_reactions(system, s0.q, s0.q, s0.t, 0.0, s0.lambda))
    for (const char* c : {"Fx", "Fy", "Fz", "Tx", "Ty", "Tz"}) header += "," + r.joint + "." + c;
  file_.write(header + "\n");
  write_row(s0, 0.0);
  q_before_ = s0.q;
  t_before_ = s0.t;
}

void ReactionCsvWriter::on_step(const State& s, const Sample&, const MetricsAccumulator&) {
  if (const Vector* q1 = scheme_.last_substep_start(); q1 && step_multipliers_) {
    q_before_ = *q1;  // the multipliers are the last sub-step's
    write_row(s, scheme_.last_substep());
  } else {
    write_row(s, step_multipliers_ ? s.t - t_before_ : 0.0);
  }
  q_before_ = s.q;
  t_before_ = s.t;
}

void ReactionCsvWriter::write_row(const State& s, double h) {
  const Vector& q1 = h != 0.0 ? q_before_ : s.q;
  line_.clear();
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", s.t);
  line_ += buf;
  for (const auto& r : joint_reactions(*system_, q1, s.q, s.t, h, s.lambda))
    for (const Vector3* v : {&r.force, &r.torque})
      for (int k = 0; k < 3; ++k) {
        std::snprintf(buf, sizeof buf, ",%.12g", (*v)[k]);
        line_ += buf;
      }
  line_ += '\n';
  file_.write(line_);
}

}  // namespace hamilton
