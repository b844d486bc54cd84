// Conflict-free labelling of the candidates of a nested sequence of shapes
// (thesis 4.5): propagation, the optimal state-space search (Algorithm 1) and
// beam search, with the single-shape solver L_i(F0, F1) as the black box
// (ConstrainedLabelling).
//
// Candidates x of shape i and y of shape i+1 that share a voxel conflict when
// L(x) = 1 and L(y) = 0 (Proposition 3: with nesting-aware candidates, the
// labelling gives nested shapes exactly when it has no conflict). The energy
// is the sum over shapes of (b0 + b1 + b2, geometric cost), lexicographic.
#pragma once

#include "ConstrainedLabelling.h"
#include "Progress.h"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace toporoot
{

enum class NestedStrategy
{
  Propagation, // 4.5.1: from every start shape, forward and backward
  Optimal,     // 4.5.2: best-first search over constraint states
  Beam         // 4.5.3: the same search keeping at most B states
};

NestedStrategy nestedStrategyFromName(const std::string& name);
const char* nestedStrategyName(NestedStrategy strategy);

/// Which conflict a state is split on (4.5.2). For a conflict {x, y}, a is
/// the number of 1-labelled candidates in z(x) (the flips constraining z(x)
/// to 0 asks for) and b the number of 0-labelled ones in o(y). The thesis'
/// text says to take the smallest |a - b| and its rationale ("one of the two
/// ways has a clearer benefit") the largest; both are offered, the choice
/// changes only the order of the search (Benchmarks/nested.py measures it).
enum class ConflictChoice
{
  SmallestDifference,
  LargestDifference
};

struct NestedSearchOptions
{
  NestedStrategy strategy = NestedStrategy::Beam;
  int beamWidth = 1;
  ConflictChoice conflictChoice = ConflictChoice::LargestDifference;
  /// Seconds for the search. Past them the best conflict-free labelling seen
  /// is returned (timeLimitReached); if there is none, propagation's.
  double timeLimitSeconds = 600.0;
  /// Deadline of each single-shape solve (its pieces past it get the local
  /// search; see LabellingOptions::timeLimitSeconds).
  LabellingOptions shapeSolver;
};

/// The candidates of each shape and which of them share voxels.
struct NestedLabellingProblem
{
  std::vector<const ConstrainedLabelling*> shapes; // shape 1 (innermost) first
  /// overlaps[i]: (candidate of shape i, candidate of shape i + 1) that share
  /// a voxel, each pair once.
  std::vector<std::vector<std::pair<int32_t, int32_t>>> overlaps;
};

struct NestedSearchResult
{
  std::vector<std::vector<uint8_t>> labels; // per shape, per candidate
  std::vector<Energy> shapeEnergy;
  Energy energy; // the sum
  Energy unconstrainedEnergy;    // of L(∅, ∅), which ignores nesting
  int64_t initialConflicts = 0;  // conflicts of L(∅, ∅)
  int64_t statesExpanded = 0;    // states popped and split
  int64_t statesCreated = 0;     // child states solved
  int64_t infeasibleStates = 0;  // children whose constraints no proper labelling meets
  int64_t shapeSolves = 0;       // calls of L_i(F0, F1)
  bool timeLimitReached = false;      // the search's own limit
  bool shapeTimeLimitReached = false; // some L_i(F0, F1) ran out of time (not exact)
  bool fellBackToPropagation = false;
  int bestStart = -1; // propagation: the start shape (0-based) of the result
};

/// Every returned labelling is conflict-free and proper on every shape.
/// Throws Aborted on request.
NestedSearchResult searchNestedLabelling(const NestedLabellingProblem& problem,
  const NestedSearchOptions& options, const ProgressRange& progress);

} // namespace toporoot
