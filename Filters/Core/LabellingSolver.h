// The topological labelling problem (thesis 2.5-2.6) and its solvers.
//
// A labelling gives every cut and fill node 1 (shape) or 0 (background); kernel
// nodes are 1 and neighbourhood nodes 0. It is proper when no cut labelled 0 is
// adjacent to a fill labelled 1. For a proper labelling (Proposition 1)
//   b0 + b1 + b2 = 2 b0(G_1) + 2 b0(G_0) - 2 - sum_{L(s)=1} euler(s),
// and we minimise the pair (that total, geometric cost of the changed nodes)
// lexicographically.
//
// Solving. The energy splits exactly into independent pieces: free nodes that
// are adjacent belong together (properness and connectivity couple them), and
// two groups of free nodes must be solved together when they lie on a common
// cycle through fixed nodes of one label (one may connect two kernels the other
// would otherwise have to). Groups attached to the rest only through single
// fixed nodes, in a tree-like way, are independent: their contributions to
// b0(G_1) and b0(G_0) add up to a constant. Pieces with at most `exactLimit`
// free nodes are solved by exhaustive search (exact); larger ones by local
// search from the unmodified labelling (single flips with O(degree) energy
// updates, then exact re-optimisation of windows of a few free nodes with the
// rest held fixed), which never returns anything worse than its start.
#pragma once

#include "Progress.h"
#include "TopologyGraph.h"

#include <cstdint>
#include <string>
#include <vector>

namespace toporoot
{

enum class SolverMode
{
  Global,   // cuts and fills, optimised jointly (the thesis' method)
  CutOnly,  // only cuts may change (fills stay background)
  FillOnly, // only fills may change (cuts stay shape)
  Greedy    // flip one node at a time while it helps (thesis 2.7.1 baseline)
};

SolverMode solverModeFromName(const std::string& name);
const char* solverModeName(SolverMode mode);

/// Lexicographic energy: topology (b0 + b1 + b2) first, then geometry.
struct Energy
{
  int64_t topology = 0;
  double geometry = 0.0;
  bool operator<(const Energy& o) const
  {
    return this->topology < o.topology ||
      (this->topology == o.topology && this->geometry < o.geometry - 1e-9 * (1.0 + o.geometry));
  }
};

struct LabellingOptions
{
  SolverMode mode = SolverMode::Global;
  int exactLimit = 20;            // free nodes of a piece solved exhaustively
  int windowSize = 12;            // free nodes re-optimised exactly at once in large pieces
  double timeLimitSeconds = 60.0; // for the whole solve; past it, pieces of more than 12 free
                                  // nodes get the local search even when below exactLimit
};

struct LabellingStatistics
{
  int64_t freeNodes = 0;
  int64_t pieces = 0;
  int64_t exactPieces = 0;
  int64_t heuristicPieces = 0;
  int64_t exactFreeNodes = 0;
  int64_t heuristicFreeNodes = 0;
  int64_t largestPiece = 0;
  bool timeLimitReached = false;
};

struct LabellingResult
{
  std::vector<uint8_t> labels; // per node
  Energy energy;               // of `labels`, over the whole graph
  int64_t b0 = 0, b1 = 0, b2 = 0, euler = 0; // what the graph says the result is
  LabellingStatistics statistics;
};

/// The unmodified shape: kernels and cuts 1, fills and neighbourhood 0.
std::vector<uint8_t> originalLabels(const TopologyGraph& g);

bool isProper(const TopologyGraph& g, const std::vector<uint8_t>& labels);

/// Energy and Betti numbers of a proper labelling, from the graph (Prop. 1).
LabellingResult evaluateLabelling(const TopologyGraph& g, const std::vector<uint8_t>& labels);

/// With `previous` and `changed` (per node of g): pieces holding no changed
/// node take their labels from `previous` instead of being solved again (the
/// solver is deterministic, so an unchanged piece would get them anyway).
LabellingResult solveLabelling(const TopologyGraph& g, const LabellingOptions& options,
  const ProgressRange& progress, const std::vector<uint8_t>* previous = nullptr,
  const std::vector<uint8_t>* changed = nullptr);

/// Exhaustive search over all proper labellings of the free nodes of the
/// whole graph (no decomposition). For tests: at most ~24 free nodes.
LabellingResult bruteForceLabelling(const TopologyGraph& g, SolverMode mode);

} // namespace toporoot
