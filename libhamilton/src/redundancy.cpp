#include "hamilton/redundancy.hpp"

#include "hamilton/logging.hpp"
#include "kinematic_loops.hpp"

namespace hamilton {

RedundancyReport find_redundant_rows(const System& system, const State& s, double tolerance) {
  RedundancyReport report;
  const int n = system.coordinate_count();
  const int m = system.constraint_count();
  report.rank = m;
  if (m == 0) {
    report.checked = true;
    return report;
  }
  if (kinematic_loops(system).empty()) {
    report.note = "tree structure: joint rows are independent";
    return report;
  }
  if (double(n) * double(m) > kRedundancyCheckLimit) {
    report.note = "closed loops, but too large for the dense rank check (n m = " +
                  std::to_string(double(n) * double(m)) + ")";
    return report;
  }
  report.checked = true;
  Matrix G(m, n);
  system.constraint_jacobian(s.q, s.t, G);
  Matrix basis(n, m);  // orthonormal rows kept so far, as columns
  int kept = 0;
  for (int r = 0; r < m; ++r) {
    Vector v = G.row(r).transpose();
    const double norm0 = v.norm();
    if (norm0 == 0.0) {
      report.dependent_rows.push_back(r);
      continue;
    }
    for (int pass = 0; pass < 2; ++pass)  // twice is enough (Kahan-Parlett)
      if (kept > 0) v -= basis.leftCols(kept) * (basis.leftCols(kept).transpose() * v);
    const double residual = v.norm();
    if (residual <= tolerance * norm0) {
      report.dependent_rows.push_back(r);
      continue;
    }
    basis.col(kept++) = v / residual;
  }
  report.rank = kept;
  for (int r : report.dependent_rows) report.dependent.push_back(system.constraint_origin(r));
  return report;
}

std::string dependent_rows_list(const RedundancyReport& r, const char* separator) {
  std::string out;
  for (std::size_t k = 0; k < r.dependent.size(); ++k) {
    if (k > 0) out += separator;
    out += "'" + r.dependent[k].component + "' (" + r.dependent[k].equation + ")";
  }
  return out;
}

void log_dropped_rows(const char* scheme, const RedundancyReport& r, int rows) {
  if (r.dependent_rows.empty()) return;
  logger()->info("{}: {} redundant constraint row(s) dropped (rank {} of {}): {}", scheme,
                 r.dependent_rows.size(), r.rank, rows, dependent_rows_list(r, "; "));
}

}  // namespace hamilton
