// Exhaustive search of one piece of the labelling problem.
#pragma once

#include "LabellingProblem.h"

#include <cstdint>
#include <vector>

namespace toporoot
{

struct ExactSearchResult
{
  std::vector<uint8_t> labels; // the best proper labelling found (empty if none was reached)
  bool complete = false;       // false when the budget ran out first
  int64_t leaves = 0;          // complete labellings evaluated
};

/// Depth-first search over all labellings of the free nodes of `p` (that
/// respect p.forced), pruning improper partial labellings; returns the one of
/// least energy (the first found among equals). Cost: up to 2^n leaves; the
/// topology is kept as nodes are assigned and taken back (a union-find that
/// undoes its unions), and only leaves whose topology can still win are
/// evaluated in full (O(size of the piece)), so the result is the one a full
/// evaluation of every leaf gives. Checks the budget every 65536 steps: past the
/// deadline it returns what it has with complete = false, and an abort
/// request throws Aborted.
ExactSearchResult solveExactly(const Piece& p, const SearchBudget& budget);

} // namespace toporoot
