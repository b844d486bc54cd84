// The topological labelling problem (thesis 2.5-2.6) in the form the solvers
// work on: the energy of a labelling of the whole graph, and the independent
// pieces the graph splits into.
//
// A labelling gives every cut and fill node 1 (shape) or 0 (background); kernel
// nodes are 1 and neighbourhood nodes 0. It is proper when a node labelled 1
// has all its higher-class neighbours at 1 (with two ranks: no cut at 0 next to
// a fill at 1). For a proper labelling (Proposition 1)
//   b0 + b1 + b2 = 2 b0(G1) + 2 b0(G0) - 2 - sum_{L(s)=1} euler(s),
// and the solvers minimise the pair (that total, geometric cost of the changed
// nodes) lexicographically.
#pragma once

#include "Progress.h"
#include "TopologyGraph.h"
#include "UnionFind.h"

#include <chrono>
#include <cstdint>
#include <stdexcept>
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

/// Whether nodes of class `c` may change their label in `mode`.
bool isFreeClass(VoxelClass c, SolverMode mode);

/// When a search must stop: at the deadline (it then returns the best it
/// has), or when `progress` asks to abort (it then throws Aborted).
/// The moment `seconds` from now on the steady clock: never for +infinity
/// or a time past the clock's range (1e10 s once wrapped into the past);
/// std::invalid_argument for NaN and negative times.
inline std::chrono::steady_clock::time_point deadlineAfter(double seconds)
{
  using Clock = std::chrono::steady_clock;
  if (!(seconds >= 0))
    throw std::invalid_argument("the time limit must be a number of seconds, at least 0 (inf: no limit)");
  const Clock::time_point now = Clock::now();
  const double room = std::chrono::duration<double>(Clock::time_point::max() - now).count();
  if (!(seconds < 0.5 * room))
    return Clock::time_point::max();
  return now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

struct SearchBudget
{
  using Clock = std::chrono::steady_clock;
  Clock::time_point deadline = Clock::time_point::max();
  ProgressRange progress = ProgressRange(nullptr, 0, 1);

  /// True past the deadline; throws Aborted on request.
  bool exhausted() const
  {
    this->progress.checkAbort();
    return Clock::now() > this->deadline;
  }
};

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

/// Exhaustive search over all proper labellings of the free nodes of the
/// whole graph (no decomposition). For tests: at most 26 free nodes.
LabellingResult bruteForceLabelling(const TopologyGraph& g, SolverMode mode);

/// One independent piece of the problem, with local indices: free nodes
/// 0..n-1, then the fixed groups it touches (a group is a set of fixed nodes
/// of one label that are always connected to each other). Its energy
/// differs from the whole graph's by a constant.
struct Piece
{
  std::vector<int32_t> nodes;    // graph node of each free node
  std::vector<uint8_t> original; // its label in the unmodified shape
  std::vector<uint8_t> rank;     // its class (VoxelClass order)
  std::vector<int64_t> euler;
  std::vector<double> cost;
  int fixedOnes = 0;  // local ids n .. n + fixedOnes - 1
  int fixedZeros = 0; // local ids n + fixedOnes .. n + fixedOnes + fixedZeros - 1
  // Edges between two free nodes, and from a free node to a fixed group.
  std::vector<std::pair<int, int>> freeEdges;
  std::vector<std::pair<int, int>> oneEdges;  // (free, local id of a fixed-1 group)
  std::vector<std::pair<int, int>> zeroEdges; // (free, local id of a fixed-0 group)
  std::vector<std::vector<int>> freeNeighbours;
  // Properness: a node labelled 1 needs its higher-class neighbours at 1; a
  // node labelled 0 needs its lower-class neighbours at 0.
  std::vector<std::vector<int>> higher;
  std::vector<std::vector<int>> lower;
  std::vector<int8_t> forced; // empty, or per free node -1 (free), 0 or 1

  int size() const { return static_cast<int>(this->nodes.size()); }
  int vertexCount() const { return this->size() + this->fixedOnes + this->fixedZeros; }

  /// Free nodes by increasing geometric cost (ties by index).
  std::vector<int> cheapestFirst() const;

  bool proper(const std::vector<uint8_t>& labels) const;

  /// Local energy: 2 b0(G1) + 2 b0(G0) - sum of euler over free 1-nodes, and
  /// the cost of the free nodes whose label differs from the original. Any
  /// labelling (proper or not) has this energy; `uf` is scratch space.
  Energy evaluate(const std::vector<uint8_t>& labels, UnionFind& uf) const;
};

/// Assembles a Piece: its free nodes, the edges among them, and edges to
/// fixed groups named by any id (repeated edges are merged).
class PieceBuilder
{
public:
  explicit PieceBuilder(int freeNodes);
  void setNode(int i, int32_t graphNode, uint8_t original, uint8_t rank, int64_t euler, double cost);
  /// Free node j is a neighbour of free node i. Call it from both sides
  /// (i, j) and (j, i), after setNode of both.
  void linkFree(int i, int j);
  /// An edge from free node i to the fixed group `group` of label `label`.
  void linkFixed(int i, int64_t group, uint8_t label);
  /// Sets the forced label (0 or 1) of free node i.
  void force(int i, uint8_t label);
  Piece build();

private:
  Piece P;
  std::vector<std::pair<int64_t, int>> Ones, Zeros; // (group, free)
};

} // namespace toporoot
