#include "hamilton/csv_writer.hpp"

namespace hamilton {

namespace {
void append_number(std::string& line, double x) {
  char buf[32];
  const int n = std::snprintf(buf, sizeof buf, ",%.17g", x);
  line.append(buf, static_cast<std::size_t>(n));
}
}  // namespace

CsvWriter::CsvWriter(const std::string& path) : file_(path, "the CSV trajectory") {
  line_.reserve(4096);
}

void CsvWriter::on_start(const System& system, const State& s0) {
  const int m = system.constraint_count();
  per_row_ = m <= kMaxConstraintColumns;
  std::string header = "t";
  const auto names = system.coordinate_names();
  for (const auto& n : names) header.append(",").append(n);
  for (const auto& n : names) header.append(",").append(n).append("_dot");
  header.append(",E,dE,E_minus_E0,dissipated,supplied,balance");
  if (per_row_) {
    for (int r = 0; r < m; ++r) {
      const EquationOrigin o = system.constraint_origin(r);
      header.append(",g:").append(o.component).append("[").append(std::to_string(r)).append("]");
    }
    for (int r = 0; r < m; ++r) {
      const EquationOrigin o = system.constraint_origin(r);
      header.append(",gdot:").append(o.component).append("[").append(std::to_string(r)).append("]");
    }
  } else {
    header.append(",g_max_abs,gdot_max_abs");
  }
  header.push_back('\n');
  file_.write(header);
  // The initial state is the first row, with zero changes by definition.
  Sample s;
  s.energy = E0_ = system.energy(s0.q, s0.v);
  Vector g(m);
  system.constraints(s0.q, s0.t, g);
  // G v + g_t as the metrics measure it, by the sparse projector: a dense
  // G would need m x n doubles (10 GB for the 10000-link chain).
  VelocityProjector projector(system);
  projector.project(s0);
  const Vector gv = projector.velocity_residual();
  s.position_error = m ? g.cwiseAbs().maxCoeff() : 0.0;
  s.velocity_error = m ? gv.cwiseAbs().maxCoeff() : 0.0;
  write_row(s0, s, g, gv);
}

void CsvWriter::on_step(const State& s, const Sample& sample, const MetricsAccumulator& m) {
  write_row(s, sample, m.last_constraints(), m.last_velocity_constraints());
}

void CsvWriter::write_row(const State& s, const Sample& sample, const Vector& g, const Vector& gv) {
  line_.clear();
  char buf[32];
  line_.append(buf, static_cast<std::size_t>(std::snprintf(buf, sizeof buf, "%.17g", s.t)));
  for (Index i = 0; i < s.q.size(); ++i) append_number(line_, s.q[i]);
  for (Index i = 0; i < s.v.size(); ++i) append_number(line_, s.v[i]);
  append_number(line_, sample.energy);
  append_number(line_, sample.energy_change);
  // The energy account in J (docs/theory.md, energy accounts).
  const double change = sample.energy - E0_;
  append_number(line_, change);
  append_number(line_, sample.dissipated);
  append_number(line_, sample.supplied);
  append_number(line_, change + sample.dissipated - sample.supplied);
  if (per_row_) {
    for (Index r = 0; r < g.size(); ++r) append_number(line_, g[r]);
    for (Index r = 0; r < gv.size(); ++r) append_number(line_, gv[r]);
  } else {
    append_number(line_, sample.position_error);
    append_number(line_, sample.velocity_error);
  }
  line_.push_back('\n');
  file_.write(line_);
}

}  // namespace hamilton
