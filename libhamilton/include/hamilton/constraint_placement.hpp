#pragma once
// Where a step of Hamilton's law enforces the position constraints
// (docs/theory.md, step equations).

namespace hamilton {

/// Where a step enforces the position constraints: at its end (exact at
/// every step end, energy conserved) or at its midpoint (the paper's
/// failing variant, kept for comparison).
enum class ConstraintPlacement { EndPoint, MidPoint };

}  // namespace hamilton
