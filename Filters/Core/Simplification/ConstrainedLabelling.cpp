#include "ConstrainedLabelling.h"

#include "LocalSearch.h"
#include "PieceDecomposition.h"

#include <algorithm>
#include <string>
#include <stdexcept>

namespace toporoot
{

ConstrainedLabelling::ConstrainedLabelling(TopologyGraph graph, const LabellingOptions& options,
  const ProgressRange& progress, const std::vector<uint8_t>* unconstrained)
  : Graph(std::move(graph))
  , Options(options)
{
  const TopologyGraph& g = this->Graph;
  const int32_t n = g.nodeCount();
  if (unconstrained && unconstrained->size() != static_cast<size_t>(n))
    throw std::invalid_argument("the unconstrained labelling must give every node a label");
  this->Pieces = decomposeIntoPieces(g, options.mode);
  this->CandidateOfNode.assign(static_cast<size_t>(n), -1);
  for (int32_t p = 0; p < static_cast<int32_t>(this->Pieces.size()); ++p)
    for (int local = 0; local < this->Pieces[p].size(); ++local)
    {
      const int32_t node = this->Pieces[p].nodes[local];
      this->CandidateOfNode[node] = static_cast<int32_t>(this->Candidates.size());
      this->Candidates.push_back(node);
      this->PieceOfCandidate.push_back(p);
    }

  const SearchBudget budget = searchBudget(options, progress);
  this->Unconstrained.assign(this->Candidates.size(), 0);
  this->UnconstrainedPieceEnergy.resize(this->Pieces.size());
  for (size_t p = 0; p < this->Pieces.size(); ++p)
  {
    const Piece& piece = this->Pieces[p];
    std::vector<uint8_t> labels(static_cast<size_t>(piece.size()));
    if (unconstrained)
      for (int local = 0; local < piece.size(); ++local)
        labels[local] = (*unconstrained)[piece.nodes[local]];
    else
      labels = solvePiece(piece, options, budget).labels;
    for (int local = 0; local < piece.size(); ++local)
      this->Unconstrained[this->CandidateOfNode[piece.nodes[local]]] = labels[local];
    this->UnconstrainedPieceEnergy[p] = this->pieceEnergy(static_cast<int32_t>(p), labels);
  }
  const std::vector<uint8_t> nodes = this->nodeLabels(this->Unconstrained);
  if (!isProper(g, nodes))
    throw std::invalid_argument("the unconstrained labelling is not proper");
  this->UnconstrainedEnergy = evaluateLabelling(g, nodes).energy;
}

Energy ConstrainedLabelling::pieceEnergy(int32_t piece, const std::vector<uint8_t>& labels) const
{
  UnionFind uf;
  return this->Pieces[piece].evaluate(labels, uf);
}

std::vector<uint8_t> ConstrainedLabelling::nodeLabels(const std::vector<uint8_t>& candidateLabels) const
{
  std::vector<uint8_t> labels = originalLabels(this->Graph);
  for (size_t c = 0; c < this->Candidates.size(); ++c)
    labels[this->Candidates[c]] = candidateLabels[c];
  return labels;
}

ConstrainedLabelling::SolvedPiece ConstrainedLabelling::solvePieceUnder(int32_t p,
  const std::vector<int8_t>& forced, const SearchBudget& budget, const std::vector<uint8_t>* start) const
{
  const Piece& piece = this->Pieces[p];
  const int size = piece.size();
  // Local ids 0..size-1 are the piece's free nodes, then its fixed groups;
  // constrained free nodes join the fixed groups they touch at their label.
  std::vector<int8_t> fixedLabel(static_cast<size_t>(piece.vertexCount()), -1);
  for (int v = 0; v < size; ++v)
    fixedLabel[v] = forced[this->CandidateOfNode[piece.nodes[v]]];
  for (int v = size; v < size + piece.fixedOnes; ++v)
    fixedLabel[v] = 1;
  for (int v = size + piece.fixedOnes; v < piece.vertexCount(); ++v)
    fixedLabel[v] = 0;
  UnionFind groups(static_cast<size_t>(piece.vertexCount()));
  auto joinFixed = [&](int a, int b) {
    if (fixedLabel[a] >= 0 && fixedLabel[a] == fixedLabel[b])
      groups.unite(a, b);
  };
  for (const auto& [a, b] : piece.freeEdges)
    joinFixed(a, b);
  for (const auto& [a, b] : piece.oneEdges)
    joinFixed(a, b);
  for (const auto& [a, b] : piece.zeroEdges)
    joinFixed(a, b);

  std::vector<int> localOf(static_cast<size_t>(piece.vertexCount()), -1), freeNodes;
  for (int v = 0; v < size; ++v)
    if (fixedLabel[v] < 0)
    {
      localOf[v] = static_cast<int>(freeNodes.size());
      freeNodes.push_back(v);
    }
  PieceBuilder builder(static_cast<int>(freeNodes.size()));
  for (size_t k = 0; k < freeNodes.size(); ++k)
  {
    const int v = freeNodes[k];
    builder.setNode(static_cast<int>(k), piece.nodes[v], piece.original[v], piece.rank[v],
      piece.euler[v], piece.cost[v]);
  }
  auto link = [&](int a, int b) { // a free in the sub-piece
    if (localOf[b] >= 0)
      builder.linkFree(localOf[a], localOf[b]);
    else
      builder.linkFixed(localOf[a], static_cast<int64_t>(groups.find(b)),
        static_cast<uint8_t>(fixedLabel[b]));
  };
  for (const auto& [a, b] : piece.freeEdges)
  {
    if (localOf[a] >= 0)
      link(a, b);
    if (localOf[b] >= 0)
      link(b, a);
  }
  for (const auto& edges : { &piece.oneEdges, &piece.zeroEdges })
    for (const auto& [a, b] : *edges)
      if (localOf[a] >= 0)
        link(a, b);
  const Piece sub = builder.build();
  std::vector<uint8_t> pieceLabels(static_cast<size_t>(size));
  for (int v = 0; v < size; ++v)
    pieceLabels[v] = static_cast<uint8_t>(std::max<int8_t>(0, fixedLabel[v]));
  bool exact = sub.size() == 0; // nothing left to choose
  if (sub.size() > this->Options.exactLimit && start && this->Options.mode != SolverMode::Greedy)
  {
    // Near the earlier result: it is proper on the free nodes left (the
    // closure made every node whose label the constraints bear on fixed).
    std::vector<uint8_t> from(static_cast<size_t>(sub.size()));
    for (int k = 0; k < sub.size(); ++k)
      from[k] = (*start)[this->CandidateOfNode[piece.nodes[freeNodes[k]]]];
    std::vector<int> focus;
    for (const auto& [a, b] : piece.freeEdges)
      for (const auto& [u, v] : { std::pair<int, int>(a, b), std::pair<int, int>(b, a) })
        if (localOf[u] >= 0 && localOf[v] < 0)
          focus.push_back(localOf[u]);
    std::sort(focus.begin(), focus.end());
    focus.erase(std::unique(focus.begin(), focus.end()), focus.end());
    bool timedOut = false;
    std::vector<uint8_t> improved =
      improveLocally(sub, from, focus, this->Options.windowSize, budget, timedOut);
    UnionFind uf;
    if (sub.evaluate(sub.original, uf) < sub.evaluate(improved, uf))
      improved = sub.original;
    for (int k = 0; k < sub.size(); ++k)
      pieceLabels[freeNodes[k]] = improved[k];
  }
  else if (sub.size() > 0)
  {
    const PieceLabelling solved = solvePiece(sub, this->Options, budget);
    exact = solved.exact;
    this->TimedOut = this->TimedOut || solved.timedOut;
    for (int k = 0; k < sub.size(); ++k)
      pieceLabels[freeNodes[k]] = solved.labels[k];
  }
  SolvedPiece result;
  result.energy = this->pieceEnergy(p, pieceLabels);
  result.labels = std::move(pieceLabels);
  result.exact = exact;
  return result;
}

bool ConstrainedLabelling::solve(const std::vector<std::pair<int32_t, uint8_t>>& constraints,
  const SearchBudget& budget, std::vector<uint8_t>& labels, Energy& energy,
  const std::vector<uint8_t>* start) const
{
  const TopologyGraph& g = this->Graph;
  // Close the constraints under properness: for adjacent nodes of classes
  // a < b, L(a) = 1 forces L(b) = 1 and L(b) = 0 forces L(a) = 0.
  std::vector<int8_t> forced(this->Candidates.size(), -1);
  std::vector<int32_t> stack;
  for (const auto& [candidate, label] : constraints)
  {
    if (candidate < 0 || candidate >= this->candidateCount() || label > 1)
      throw std::invalid_argument("a constraint names no candidate of this shape");
    if (forced[candidate] >= 0 && forced[candidate] != label)
      return false;
    if (forced[candidate] < 0)
    {
      forced[candidate] = static_cast<int8_t>(label);
      stack.push_back(candidate);
    }
  }
  std::vector<int32_t> touched;
  while (!stack.empty())
  {
    const int32_t c = stack.back();
    stack.pop_back();
    touched.push_back(c);
    const int32_t s = this->Candidates[c];
    const int8_t label = forced[c];
    for (int64_t e = g.offsets[s]; e < g.offsets[s + 1]; ++e)
    {
      const int32_t t = g.adjacency[e];
      const bool implied = label ? g.type[t] > g.type[s] : g.type[t] < g.type[s];
      if (!implied)
        continue;
      const int32_t ct = this->CandidateOfNode[t];
      if (ct < 0)
      {
        if (TopologyGraph::originalLabel(g.type[t]) != label)
          return false; // a kernel or neighbourhood node would have to change
        continue;
      }
      if (forced[ct] >= 0 && forced[ct] != label)
        return false;
      if (forced[ct] < 0)
      {
        forced[ct] = label;
        stack.push_back(ct);
      }
    }
  }

  std::vector<int32_t> pieces;
  for (int32_t c : touched)
    pieces.push_back(this->PieceOfCandidate[c]);
  std::sort(pieces.begin(), pieces.end());
  pieces.erase(std::unique(pieces.begin(), pieces.end()), pieces.end());

  labels = this->Unconstrained;
  std::vector<Energy> pieceEnergies = this->UnconstrainedPieceEnergy;
  for (int32_t p : pieces)
  {
    budget.progress.checkAbort();
    const Piece& piece = this->Pieces[p];
    // Labels of the earlier result that already meet this piece's
    // constraints stay: they were the piece's solution under a subset of
    // them (the search's states only add constraints), so they solve it.
    if (start)
    {
      bool meets = true;
      for (int v = 0; v < piece.size() && meets; ++v)
      {
        const int32_t c = this->CandidateOfNode[piece.nodes[v]];
        meets = forced[c] < 0 || (*start)[c] == forced[c];
      }
      if (meets)
      {
        std::vector<uint8_t> kept(static_cast<size_t>(piece.size()));
        for (int v = 0; v < piece.size(); ++v)
        {
          const int32_t c = this->CandidateOfNode[piece.nodes[v]];
          kept[v] = labels[c] = (*start)[c];
        }
        pieceEnergies[p] = this->pieceEnergy(p, kept);
        continue;
      }
    }
    // The same piece under the same constraints recurs across search states:
    // exact solutions (a function of the constraints alone) are remembered.
    std::string key(reinterpret_cast<const char*>(&p), sizeof p);
    for (int v = 0; v < piece.size(); ++v)
    {
      const int8_t f = forced[this->CandidateOfNode[piece.nodes[v]]];
      if (f >= 0)
      {
        key.append(reinterpret_cast<const char*>(&v), sizeof v);
        key.push_back(static_cast<char>(f));
      }
    }
    auto cached = this->Cache.find(key);
    SolvedPiece solved;
    if (cached != this->Cache.end())
      solved = cached->second;
    else
    {
      solved = this->solvePieceUnder(p, forced, budget, start);
      if (solved.exact)
      {
        const size_t bytes = key.size() + solved.labels.size() + sizeof(SolvedPiece);
        if (this->CacheBytes + bytes > kCacheBytes)
        {
          this->Cache.clear();
          this->CacheBytes = 0;
        }
        this->CacheBytes += bytes;
        this->Cache.emplace(std::move(key), solved);
      }
    }
    for (int v = 0; v < piece.size(); ++v)
      labels[this->CandidateOfNode[piece.nodes[v]]] = solved.labels[v];
    pieceEnergies[p] = solved.energy;
  }

  // Whole-graph energy = sum of the pieces' + a constant (the decomposition's
  // fact); summed in piece order so that equal labellings give equal sums.
  Energy sum, unconstrainedSum;
  for (size_t p = 0; p < pieceEnergies.size(); ++p)
  {
    sum.topology += pieceEnergies[p].topology;
    sum.geometry += pieceEnergies[p].geometry;
    unconstrainedSum.topology += this->UnconstrainedPieceEnergy[p].topology;
    unconstrainedSum.geometry += this->UnconstrainedPieceEnergy[p].geometry;
  }
  energy.topology = this->UnconstrainedEnergy.topology + sum.topology - unconstrainedSum.topology;
  energy.geometry = this->UnconstrainedEnergy.geometry + sum.geometry - unconstrainedSum.geometry;
  return true;
}

} // namespace toporoot
