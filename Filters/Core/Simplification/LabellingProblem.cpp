#include "LabellingProblem.h"

#include <algorithm>
#include <stdexcept>

namespace toporoot
{

SolverMode solverModeFromName(const std::string& name)
{
  if (name == "global")
    return SolverMode::Global;
  if (name == "cut")
    return SolverMode::CutOnly;
  if (name == "fill")
    return SolverMode::FillOnly;
  if (name == "greedy")
    return SolverMode::Greedy;
  throw std::invalid_argument("solver mode must be global, cut, fill or greedy, not '" + name + "'");
}

const char* solverModeName(SolverMode mode)
{
  switch (mode)
  {
    case SolverMode::Global:
      return "global";
    case SolverMode::CutOnly:
      return "cut";
    case SolverMode::FillOnly:
      return "fill";
    case SolverMode::Greedy:
      return "greedy";
  }
  return "?";
}

bool isFreeClass(VoxelClass c, SolverMode mode)
{
  switch (mode)
  {
    case SolverMode::CutOnly:
      return c == VoxelClass::Cut;
    case SolverMode::FillOnly:
      return isFillLike(c);
    default:
      return c == VoxelClass::Cut || isFillLike(c);
  }
}

std::vector<uint8_t> originalLabels(const TopologyGraph& g)
{
  std::vector<uint8_t> l(g.nodeCount());
  for (int32_t s = 0; s < g.nodeCount(); ++s)
    l[s] = TopologyGraph::originalLabel(g.type[s]);
  return l;
}

bool isProper(const TopologyGraph& g, const std::vector<uint8_t>& labels)
{
  for (int32_t s = 0; s < g.nodeCount(); ++s)
  {
    if (!labels[s])
      continue;
    for (int64_t e = g.offsets[s]; e < g.offsets[s + 1]; ++e)
    {
      const int32_t t = g.adjacency[e];
      if (g.type[t] > g.type[s] && !labels[t])
        return false;
    }
  }
  return true;
}

LabellingResult evaluateLabelling(const TopologyGraph& g, const std::vector<uint8_t>& labels)
{
  const int32_t n = g.nodeCount();
  UnionFind uf(static_cast<size_t>(n));
  int64_t components[2] = { 0, 0 };
  LabellingResult r;
  r.labels = labels;
  for (int32_t s = 0; s < n; ++s)
  {
    ++components[labels[s] ? 1 : 0];
    if (labels[s])
      r.euler += g.euler[s];
    if (labels[s] != TopologyGraph::originalLabel(g.type[s]))
      r.energy.geometry += g.cost[s];
  }
  for (int32_t s = 0; s < n; ++s)
    for (int64_t e = g.offsets[s]; e < g.offsets[s + 1]; ++e)
    {
      const int32_t t = g.adjacency[e];
      if (s < t && labels[s] == labels[t] && uf.unite(s, t))
        --components[labels[s] ? 1 : 0];
    }
  r.b0 = components[1];
  r.b2 = components[0] - 1;
  r.b1 = r.b0 + r.b2 - r.euler;
  r.energy.topology = r.b0 + r.b1 + r.b2;
  return r;
}

LabellingResult bruteForceLabelling(const TopologyGraph& g, SolverMode mode)
{
  std::vector<int32_t> free;
  for (int32_t s = 0; s < g.nodeCount(); ++s)
    if (isFreeClass(g.type[s], mode))
      free.push_back(s);
  if (free.size() > 26)
    throw std::invalid_argument("brute force over more than 26 free nodes");
  std::vector<uint8_t> labels = originalLabels(g);
  LabellingResult best = evaluateLabelling(g, labels);
  const uint64_t combinations = uint64_t(1) << free.size();
  for (uint64_t m = 0; m < combinations; ++m)
  {
    for (size_t i = 0; i < free.size(); ++i)
      labels[free[i]] = (m >> i) & 1;
    if (!isProper(g, labels))
      continue;
    const LabellingResult r = evaluateLabelling(g, labels);
    if (r.energy < best.energy)
      best = r;
  }
  best.statistics.freeNodes = static_cast<int64_t>(free.size());
  return best;
}

// ---------------------------------------------------------------------------

std::vector<int> Piece::cheapestFirst() const
{
  std::vector<int> order(this->nodes.size());
  for (size_t i = 0; i < order.size(); ++i)
    order[i] = static_cast<int>(i);
  std::stable_sort(
    order.begin(), order.end(), [&](int a, int b) { return this->cost[a] < this->cost[b]; });
  return order;
}

bool Piece::proper(const std::vector<uint8_t>& l) const
{
  for (int v = 0; v < this->size(); ++v)
    if (l[v])
      for (int h : this->higher[v])
        if (!l[h])
          return false;
  return true;
}

Energy Piece::evaluate(const std::vector<uint8_t>& l, UnionFind& uf) const
{
  const int n = this->size();
  uf.reset(static_cast<size_t>(this->vertexCount()));
  int components1 = this->fixedOnes, components0 = this->fixedZeros;
  Energy e;
  for (int i = 0; i < n; ++i)
  {
    const bool one = l[i] != 0;
    (one ? components1 : components0)++;
    if (one)
      e.topology -= this->euler[i];
    if (l[i] != this->original[i])
      e.geometry += this->cost[i];
  }
  for (const auto& [a, b] : this->freeEdges)
    if (l[a] == l[b] && uf.unite(a, b))
      --(l[a] ? components1 : components0);
  for (const auto& [a, g] : this->oneEdges)
    if (l[a] && uf.unite(a, g))
      --components1;
  for (const auto& [a, g] : this->zeroEdges)
    if (!l[a] && uf.unite(a, g))
      --components0;
  e.topology += 2 * components1 + 2 * components0;
  return e;
}

// ---------------------------------------------------------------------------

PieceBuilder::PieceBuilder(int freeNodes)
{
  const size_t n = static_cast<size_t>(freeNodes);
  this->P.nodes.assign(n, -1);
  this->P.original.assign(n, 0);
  this->P.rank.assign(n, 0);
  this->P.euler.assign(n, 0);
  this->P.cost.assign(n, 0.0);
  this->P.freeNeighbours.assign(n, {});
  this->P.higher.assign(n, {});
  this->P.lower.assign(n, {});
}

void PieceBuilder::setNode(
  int i, int32_t graphNode, uint8_t original, uint8_t rank, int64_t euler, double cost)
{
  this->P.nodes[i] = graphNode;
  this->P.original[i] = original;
  this->P.rank[i] = rank;
  this->P.euler[i] = euler;
  this->P.cost[i] = cost;
}

void PieceBuilder::linkFree(int i, int j)
{
  Piece& p = this->P;
  p.freeNeighbours[i].push_back(j);
  if (i < j)
    p.freeEdges.push_back({ i, j });
  if (p.rank[j] > p.rank[i])
    p.higher[i].push_back(j);
  else if (p.rank[j] < p.rank[i])
    p.lower[i].push_back(j);
}

void PieceBuilder::linkFixed(int i, int64_t group, uint8_t label)
{
  (label ? this->Ones : this->Zeros).push_back({ group, i });
}

void PieceBuilder::force(int i, uint8_t label)
{
  if (this->P.forced.empty())
    this->P.forced.assign(this->P.nodes.size(), -1);
  this->P.forced[i] = static_cast<int8_t>(label);
}

Piece PieceBuilder::build()
{
  Piece& p = this->P;
  // Groups get consecutive local ids after the free nodes, in order of their ids.
  auto localise = [](std::vector<std::pair<int64_t, int>>& list, int base,
                    std::vector<std::pair<int, int>>& edges) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    int count = 0;
    for (size_t k = 0; k < list.size(); ++k)
    {
      if (k == 0 || list[k].first != list[k - 1].first)
        ++count;
      edges.push_back({ list[k].second, base + count - 1 });
    }
    return count;
  };
  p.fixedOnes = localise(this->Ones, p.size(), p.oneEdges);
  p.fixedZeros = localise(this->Zeros, p.size() + p.fixedOnes, p.zeroEdges);
  return std::move(p);
}

} // namespace toporoot
