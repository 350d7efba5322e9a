#pragma once
// The state every scheme reports, in the system's full coordinates, so that
// all schemes are measured by the same metrics.

#include "hamilton/types.hpp"

namespace hamilton {

/// A state of the whole system, in its full coordinates.
struct State {
  double t = 0.0;  ///< s
  Vector q;        ///< generalized coordinates (m, or 1 for directors)
  Vector v;        ///< their rates (m/s, or 1/s)
  Vector lambda;   ///< constraint multipliers of the last step (force / |dg/dq|)
};

}  // namespace hamilton
