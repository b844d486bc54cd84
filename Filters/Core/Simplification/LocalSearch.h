// Local search for pieces of the labelling problem too large to enumerate.
#pragma once

#include "LabellingProblem.h"
#include "PieceState.h"

#include <cstdint>
#include <vector>

namespace toporoot
{

/// First-improvement descent over single proper flips, in the given order,
/// until no flip helps. A flip is kept only when the recomputed energy is
/// lower, so the energy never rises. Returns whether anything changed; sets
/// timedOut when the budget ran out.
bool descend(PieceState& state, const std::vector<int>& order, const SearchBudget& budget,
  bool& timedOut);

/// Large pieces: descent from the unmodified labelling, then moves that
/// change many nodes together (joining components of G1 or G0 along the
/// cheapest path of free nodes, deleting a component without fixed nodes)
/// and exact re-optimisation of the window of `windowSize` free nodes around
/// every node (breadth first) with the rest held fixed, repeated while they
/// help. Deterministic; never worse than the unmodified labelling; the budget
/// may cut it short (timedOut).
std::vector<uint8_t> solveHeuristically(
  const Piece& p, int windowSize, const SearchBudget& budget, bool& timedOut);

/// Re-optimisation near a change, for a large piece whose earlier solution
/// is known: from `start` (a proper labelling), descent, group moves and
/// exact windows around the free nodes of `focus` only, repeated while they
/// help. The nested search's constrained solves use it (ConstrainedLabelling).
std::vector<uint8_t> improveLocally(const Piece& p, const std::vector<uint8_t>& start,
  const std::vector<int>& focus, int windowSize, const SearchBudget& budget, bool& timedOut);

/// The greedy baseline (thesis 2.7.1): single flips while they help, cheapest nodes first.
std::vector<uint8_t> solveGreedily(const Piece& p, const SearchBudget& budget, bool& timedOut);

} // namespace toporoot
