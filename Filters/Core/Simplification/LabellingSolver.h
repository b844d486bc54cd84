// Solving the topological labelling problem (thesis 2.5-2.6; the problem and
// its energy are in LabellingProblem.h).
//
// The graph splits exactly into independent pieces (PieceDecomposition.h).
// Pieces with at most `exactLimit` free nodes are solved by exhaustive search
// (ExactSolver.h): exact. Larger ones get a deterministic local search from
// the unmodified labelling (LocalSearch.h): single flips whose energy change
// is evaluated in O(degree) (applying one recomputes the piece's components
// in O(size of the piece)), group moves, and exact re-optimisation of windows
// of a few free nodes with the rest held fixed. Every piece's result is
// compared with its unmodified labelling and the better one kept, so the
// solution is never worse than the unmodified shape.
#pragma once

#include "LabellingProblem.h"
#include "Progress.h"
#include "TopologyGraph.h"

#include <cstdint>
#include <vector>

namespace toporoot
{

struct LabellingOptions
{
  SolverMode mode = SolverMode::Global;
  /// Free nodes of a piece solved exhaustively (0..30). A piece costs up to
  /// 2^n evaluations: about 0.1 s at 20 free nodes, minutes at 30; the time
  /// limit stops it (see below).
  int exactLimit = 20;
  int windowSize = 12; // free nodes re-optimised exactly at once in large pieces
  /// Seconds for one call of solveLabelling. Once passed, pieces of more
  /// than 12 free nodes get the local search even when below exactLimit, an
  /// exhaustive search under way stops (the piece keeps the better of its
  /// best labelling so far and the local search's), and the local search
  /// returns what it has. Small pieces (at most 12 free nodes) are always
  /// solved exactly. statistics.timeLimitReached tells whether this happened.
  double timeLimitSeconds = 60.0;
};

/// The budget of one solve: the deadline timeLimitSeconds from now; checks
/// the options (std::invalid_argument).
SearchBudget searchBudget(const LabellingOptions& options, const ProgressRange& progress);

struct PieceLabelling
{
  std::vector<uint8_t> labels; // per free node of the piece
  bool exact = false;          // found by exhaustive search
  bool timedOut = false;
};

/// One piece, as solveLabelling solves each of its pieces: exhaustively when
/// it has at most exactLimit free nodes, by local search otherwise; never
/// worse than the piece's unmodified labelling. The black box that the nested
/// simplification (NestedSearch.h) calls under constraints.
PieceLabelling solvePiece(const Piece& p, const LabellingOptions& options, const SearchBudget& budget);

/// With `previous` and `changed` (per node of g): a piece none of whose free
/// nodes is marked in `changed` is not solved; its nodes take their labels
/// from `previous`. (The bridge rounds use this: `changed` marks the nodes
/// made from carved fills, `previous` the solution before carving, carried
/// over to the new graph. A piece without carved nodes may still differ from
/// the piece its nodes formed in the previous graph, so this is a heuristic
/// shortcut: those pieces keep their previous labels rather than an optimum
/// recomputed in the new graph.)
/// Abort requests of `progress` are honoured throughout (Aborted is thrown).
LabellingResult solveLabelling(const TopologyGraph& g, const LabellingOptions& options,
  const ProgressRange& progress, const std::vector<uint8_t>* previous = nullptr,
  const std::vector<uint8_t>* changed = nullptr);

} // namespace toporoot
