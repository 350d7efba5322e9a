#pragma once
// The blocks of a saddle-point system's unknowns (coordinates, then the
// multipliers of the active constraint rows), for the block factorization
// (block_factorization.hpp): each body's coordinates together with its own
// rows (a rigid body's director rows), one block per other constraint's rows,
// and a block of its own for a coordinate that belongs to no body and for
// each unknown no constraint row claims (a unilateral row's multiplier).

#include <vector>

#include "hamilton/system.hpp"

namespace hamilton {

// y_row[r]: the unknown of global constraint row r, -1 for a row left out.
// Returns the block of each of the `size` unknowns, numbered from 0 with no
// empty block and none missing.
std::vector<int> unknown_blocks(const System& system, const std::vector<int>& y_row, int size);

}  // namespace hamilton
