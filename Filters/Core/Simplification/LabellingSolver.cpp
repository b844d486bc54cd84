#include "LabellingSolver.h"

#include "ExactSolver.h"
#include "LocalSearch.h"
#include "PieceDecomposition.h"
#include "Parallel.h"

#include <algorithm>
#include <stdexcept>

namespace toporoot
{
namespace
{
// Pieces this small are solved exactly even past the deadline: at most 2^12
// leaves, so they cannot run away with the time.
constexpr int kAlwaysExact = 12;

PieceLabelling solvePieceOnce(const Piece& p, const LabellingOptions& options, const SearchBudget& budget)
{
  PieceLabelling s;
  if (options.mode == SolverMode::Greedy)
  {
    s.labels = solveGreedily(p, budget, s.timedOut);
    return s;
  }
  if (p.size() <= options.exactLimit)
  {
    // Past the deadline only the smallest pieces are enumerated.
    SearchBudget search = budget;
    if (p.size() <= kAlwaysExact)
      search.deadline = SearchBudget::Clock::time_point::max();
    const bool started = p.size() <= kAlwaysExact || !budget.exhausted();
    if (started)
    {
      ExactSearchResult exact = solveExactly(p, search);
      if (exact.complete)
      {
        s.labels = std::move(exact.labels);
        s.exact = true;
        return s;
      }
      s.labels = std::move(exact.labels);
    }
    s.timedOut = true;
  }
  bool timedOut = false;
  std::vector<uint8_t> local = solveHeuristically(p, options.windowSize, budget, timedOut);
  s.timedOut = s.timedOut || timedOut;
  UnionFind uf;
  if (s.labels.empty() || p.evaluate(local, uf) < p.evaluate(s.labels, uf))
    s.labels = std::move(local);
  return s;
}
} // namespace

PieceLabelling solvePiece(const Piece& p, const LabellingOptions& options, const SearchBudget& budget)
{
  PieceLabelling solution = solvePieceOnce(p, options, budget);
  // Never worse than the unmodified shape, whatever a heuristic did.
  UnionFind uf;
  if (p.evaluate(p.original, uf) < p.evaluate(solution.labels, uf))
    solution.labels = p.original;
  return solution;
}

SearchBudget searchBudget(const LabellingOptions& options, const ProgressRange& progress)
{
  if (options.exactLimit < 0 || options.exactLimit > 30)
    throw std::invalid_argument("the exact limit must be between 0 and 30 free nodes");
  SearchBudget budget;
  budget.deadline = deadlineAfter(options.timeLimitSeconds);
  budget.progress = progress;
  return budget;
}

LabellingResult solveLabelling(const TopologyGraph& g, const LabellingOptions& options,
  const ProgressRange& progress, const std::vector<uint8_t>* previous,
  const std::vector<uint8_t>* changed)
{
  const SearchBudget budget = searchBudget(options, progress);
  std::vector<Piece> pieces = decomposeIntoPieces(g, options.mode);
  progress.update(0.05);

  LabellingStatistics stats;
  std::vector<uint8_t> labels = originalLabels(g);
  // Small pieces first (they are exact and quick), then the large ones.
  std::vector<size_t> order(pieces.size());
  for (size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::stable_sort(order.begin(), order.end(),
    [&](size_t a, size_t b) { return pieces[a].size() < pieces[b].size(); });
  int64_t totalFree = 0;
  for (const Piece& p : pieces)
    totalFree += p.size();
  // Pieces are independent (no node in two): those left unchanged by a
  // bridge round keep their labels, the others are solved in parallel, and
  // everything is gathered in the order above (the statistics and labels do
  // not depend on which thread solved what). They are solved in that order
  // too, small first, so that the time limit, when it is reached, falls on the
  // large pieces as it always did; with several threads the pieces beyond
  // the exact limit go largest first instead, so that no thread is left
  // with the largest at the end.
  std::vector<PieceLabelling> solutions(pieces.size());
  std::vector<size_t> toSolve;
  for (size_t k = 0; k < order.size(); ++k)
  {
    const Piece& p = pieces[order[k]];
    const bool unchanged = previous && changed &&
      std::none_of(p.nodes.begin(), p.nodes.end(), [&](int32_t s) { return (*changed)[s] != 0; });
    if (!unchanged)
    {
      toSolve.push_back(order[k]);
      continue;
    }
    PieceLabelling& solution = solutions[order[k]];
    solution.labels.resize(p.nodes.size());
    for (size_t i = 0; i < p.nodes.size(); ++i)
      solution.labels[i] = (*previous)[p.nodes[i]];
    solution.exact = options.mode != SolverMode::Greedy && p.size() <= options.exactLimit;
  }
  if (workerCount() > 1)
  {
    const auto large = std::stable_partition(toSolve.begin(), toSolve.end(),
      [&](size_t i) { return pieces[i].size() <= options.exactLimit; });
    std::reverse(large, toSolve.end());
  }
  parallelForEach(static_cast<int64_t>(toSolve.size()), progress.sub(0.05, 0.95),
    [&](int64_t k, const ProgressRange& workerProgress) {
      SearchBudget own = budget;
      own.progress = workerProgress;
      solutions[toSolve[static_cast<size_t>(k)]] = solvePiece(pieces[toSolve[static_cast<size_t>(k)]], options, own);
    });
  for (size_t k = 0; k < order.size(); ++k)
  {
    const Piece& p = pieces[order[k]];
    const PieceLabelling& solution = solutions[order[k]];
    stats.timeLimitReached = stats.timeLimitReached || solution.timedOut;
    (solution.exact ? stats.exactPieces : stats.heuristicPieces)++;
    (solution.exact ? stats.exactFreeNodes : stats.heuristicFreeNodes) += p.size();
    stats.largestPiece = std::max<int64_t>(stats.largestPiece, p.size());
    for (int i = 0; i < p.size(); ++i)
      labels[p.nodes[i]] = solution.labels[i];
  }
  stats.pieces = static_cast<int64_t>(pieces.size());
  stats.freeNodes = totalFree;
  if (!isProper(g, labels))
    throw std::logic_error("the labelling solver produced an improper labelling");
  LabellingResult result = evaluateLabelling(g, labels);
  result.statistics = stats;
  progress.update(1.0);
  return result;
}

} // namespace toporoot
