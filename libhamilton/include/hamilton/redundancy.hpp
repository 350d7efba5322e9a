#pragma once
// Redundant constraint rows: closed loops built from spatial joints repeat
// conditions (a planar four-bar of four revolute joints has 3 dependent rows
// of 38). Left in, the Newton matrix is singular; the endpoint step, CVODE
// and IDA drop them.
//
// Rows are taken in declaration order and a row is dependent when it lies,
// to a relative tolerance, in the span of the rows kept before it (Gram-
// Schmidt with re-orthogonalisation on the rows of G, a rank-revealing
// factorisation that keeps the earliest rows): so the rows dropped are those
// of the joints declared last, the loop-closing ones. A system whose
// body-joint graph is a tree cannot have dependent joint rows, and is not
// factorised. The result holds while the rank does not change.

#include <string>
#include <vector>

#include "hamilton/state.hpp"
#include "hamilton/system.hpp"

namespace hamilton {

/// What the rank-revealing check found among the constraint rows.
struct RedundancyReport {
  bool checked = false;                   ///< false: tree structure, or too large to factorise
  std::string note;                       ///< why not checked, when not
  int rank = 0;                           ///< of the constraint Jacobian (when checked)
  std::vector<int> dependent_rows;        ///< global row indices, ascending
  std::vector<EquationOrigin> dependent;  ///< their constraints' names and rows, for messages
};

/// Largest n * m for which the dense check runs (about 1 s of work).
inline constexpr double kRedundancyCheckLimit = 2.5e7;

RedundancyReport find_redundant_rows(const System& system, const State& s, double tolerance = 1e-9);

/// "'C' (axis, z_A . x_B)<separator>..." for the dependent rows of `r`.
std::string dependent_rows_list(const RedundancyReport& r, const char* separator);

/// Logs (info) that `scheme` dropped r's dependent rows, if any, of `rows` rows.
void log_dropped_rows(const char* scheme, const RedundancyReport& r, int rows);

}  // namespace hamilton
