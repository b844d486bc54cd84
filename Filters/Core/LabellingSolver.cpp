#include "LabellingSolver.h"

#include "UnionFind.h"

#include <algorithm>
#include <chrono>
#include <random>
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

namespace
{
bool isFree(VoxelClass c, SolverMode mode)
{
  switch (mode)
  {
    case SolverMode::CutOnly:
      return c == VoxelClass::Cut;
    case SolverMode::FillOnly:
      return c == VoxelClass::Fill;
    default:
      return c == VoxelClass::Cut || c == VoxelClass::Fill;
  }
}

using Clock = std::chrono::steady_clock;

// ---------------------------------------------------------------------------
// One piece of the decomposition, with local indices: free nodes 0..n-1, then
// the fixed groups it touches (a group is a set of fixed nodes of one label
// joined by fixed-fixed edges, which are always connected to each other).
struct Piece
{
  std::vector<int32_t> nodes; // graph node of each free node
  std::vector<uint8_t> isCut;
  std::vector<int64_t> euler;
  std::vector<double> cost;
  int fixedOnes = 0;  // local ids n .. n + fixedOnes - 1
  int fixedZeros = 0; // local ids n + fixedOnes .. n + fixedOnes + fixedZeros - 1
  // Edges between two free nodes, and from a free node to a fixed group.
  std::vector<std::pair<int, int>> freeEdges;
  std::vector<std::pair<int, int>> oneEdges;  // (free, local id of a fixed-1 group)
  std::vector<std::pair<int, int>> zeroEdges; // (free, local id of a fixed-0 group)
  std::vector<std::vector<int>> freeNeighbours;
  std::vector<std::vector<int>> cutFillConflicts; // for a cut: adjacent free fills

  int size() const { return static_cast<int>(this->nodes.size()); }

  bool proper(const std::vector<uint8_t>& l) const
  {
    for (int c = 0; c < this->size(); ++c)
      if (this->isCut[c] && !l[c])
        for (int f : this->cutFillConflicts[c])
          if (l[f])
            return false;
    return true;
  }

  // Local energy: 2 b0(G1) + 2 b0(G0) - sum euler over free 1-nodes, geometry.
  Energy evaluate(const std::vector<uint8_t>& l, UnionFind& uf) const
  {
    const int n = this->size();
    const int total = n + this->fixedOnes + this->fixedZeros;
    uf.reset(static_cast<size_t>(total));
    int components1 = this->fixedOnes, components0 = this->fixedZeros;
    Energy e;
    for (int i = 0; i < n; ++i)
    {
      const bool one = l[i] != 0;
      (one ? components1 : components0)++;
      if (one)
        e.topology -= this->euler[i];
      if (one != (this->isCut[i] != 0))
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
};

// ---------------------------------------------------------------------------
// Decomposition.
class Decomposition
{
public:
  Decomposition(const TopologyGraph& g, SolverMode mode)
    : G(g)
  {
    const int32_t n = g.nodeCount();
    this->Free.resize(n);
    this->Label.resize(n);
    for (int32_t s = 0; s < n; ++s)
    {
      this->Free[s] = isFree(g.type[s], mode);
      this->Label[s] = TopologyGraph::originalLabel(g.type[s]);
    }
    this->groupFixedNodes();
    this->groupFreeNodes();
    this->mergeCycles();
  }

  std::vector<Piece> pieces() const
  {
    const int32_t n = this->G.nodeCount();
    std::vector<int32_t> pieceOf(n, -1);
    std::vector<Piece> out;
    std::vector<int32_t> rootToPiece(n, -1);
    for (int32_t s = 0; s < n; ++s)
    {
      if (!this->Free[s])
        continue;
      const int32_t root = this->FreeSets.find(s);
      if (rootToPiece[root] < 0)
      {
        rootToPiece[root] = static_cast<int32_t>(out.size());
        out.emplace_back();
      }
      pieceOf[s] = rootToPiece[root];
    }
    std::vector<int> localOf(n, -1);
    for (int32_t s = 0; s < n; ++s)
      if (pieceOf[s] >= 0)
      {
        Piece& p = out[pieceOf[s]];
        localOf[s] = p.size();
        p.nodes.push_back(s);
        p.isCut.push_back(this->G.type[s] == VoxelClass::Cut);
        p.euler.push_back(this->G.euler[s]);
        p.cost.push_back(this->G.cost[s]);
      }
    std::vector<int> groupLocal(n, -1);
    std::vector<int32_t> touched;
    for (Piece& p : out)
    {
      const int size = p.size();
      p.freeNeighbours.assign(size, {});
      p.cutFillConflicts.assign(size, {});
      std::vector<std::pair<int32_t, int>> ones, zeros; // (group root, free)
      for (int i = 0; i < size; ++i)
      {
        const int32_t s = p.nodes[i];
        for (int64_t e = this->G.offsets[s]; e < this->G.offsets[s + 1]; ++e)
        {
          const int32_t t = this->G.adjacency[e];
          if (this->Free[t])
          {
            const int j = localOf[t];
            p.freeNeighbours[i].push_back(j);
            if (i < j)
              p.freeEdges.push_back({ i, j });
            if (p.isCut[i] && !p.isCut[j])
              p.cutFillConflicts[i].push_back(j);
          }
          else
          {
            (this->Label[t] ? ones : zeros).push_back({ this->FixedSets.find(t), i });
          }
        }
      }
      auto localise = [&](std::vector<std::pair<int32_t, int>>& list, int base,
                        std::vector<std::pair<int, int>>& edges) {
        std::sort(list.begin(), list.end());
        list.erase(std::unique(list.begin(), list.end()), list.end());
        int count = 0;
        for (const auto& [group, free] : list)
        {
          if (groupLocal[group] < 0)
          {
            groupLocal[group] = base + count++;
            touched.push_back(group);
          }
          edges.push_back({ free, groupLocal[group] });
        }
        for (int32_t t : touched)
          groupLocal[t] = -1;
        touched.clear();
        return count;
      };
      p.fixedOnes = localise(ones, size, p.oneEdges);
      p.fixedZeros = localise(zeros, size + p.fixedOnes, p.zeroEdges);
    }
    return out;
  }

  const std::vector<uint8_t>& freeMask() const { return this->Free; }

private:
  // Fixed nodes of one label joined by an edge are in the same group.
  void groupFixedNodes()
  {
    const int32_t n = this->G.nodeCount();
    this->FixedSets.reset(n);
    for (int32_t s = 0; s < n; ++s)
      if (!this->Free[s])
        for (int64_t e = this->G.offsets[s]; e < this->G.offsets[s + 1]; ++e)
        {
          const int32_t t = this->G.adjacency[e];
          if (!this->Free[t] && this->Label[t] == this->Label[s])
            this->FixedSets.unite(s, t);
        }
  }

  void groupFreeNodes()
  {
    const int32_t n = this->G.nodeCount();
    this->FreeSets.reset(n);
    for (int32_t s = 0; s < n; ++s)
      if (this->Free[s])
        for (int64_t e = this->G.offsets[s]; e < this->G.offsets[s + 1]; ++e)
        {
          const int32_t t = this->G.adjacency[e];
          if (this->Free[t])
            this->FreeSets.unite(s, t);
        }
  }

  // Merges groups of free nodes that lie in one biconnected block of the
  // bipartite graph (groups of free nodes) x (fixed groups of one label),
  // for each label, until nothing changes.
  void mergeCycles()
  {
    for (bool changed = true; changed;)
    {
      changed = false;
      for (uint8_t label : { uint8_t(1), uint8_t(0) })
        changed = this->mergeBlocks(label) || changed;
    }
  }

  bool mergeBlocks(uint8_t label)
  {
    const int32_t n = this->G.nodeCount();
    // Vertices: free-group roots and fixed-group roots, renumbered densely.
    std::vector<int32_t> vertexOf(n, -1);
    std::vector<int32_t> nodeOfVertex;
    std::vector<uint8_t> isFreeVertex;
    auto vertex = [&](int32_t root, bool free) {
      if (vertexOf[root] < 0)
      {
        vertexOf[root] = static_cast<int32_t>(nodeOfVertex.size());
        nodeOfVertex.push_back(root);
        isFreeVertex.push_back(free);
      }
      return vertexOf[root];
    };
    std::vector<std::pair<int32_t, int32_t>> edges;
    for (int32_t s = 0; s < n; ++s)
    {
      if (!this->Free[s])
        continue;
      const int32_t a = vertex(this->FreeSets.find(s), true);
      for (int64_t e = this->G.offsets[s]; e < this->G.offsets[s + 1]; ++e)
      {
        const int32_t t = this->G.adjacency[e];
        if (!this->Free[t] && this->Label[t] == label)
          edges.push_back({ a, vertex(this->FixedSets.find(t), false) });
      }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    const int32_t vertices = static_cast<int32_t>(nodeOfVertex.size());
    std::vector<int64_t> offsets(vertices + 1, 0);
    for (const auto& [a, b] : edges)
    {
      ++offsets[a + 1];
      ++offsets[b + 1];
    }
    for (int32_t v = 0; v < vertices; ++v)
      offsets[v + 1] += offsets[v];
    std::vector<int32_t> adjacency(edges.size() * 2);
    {
      std::vector<int64_t> fill(offsets.begin(), offsets.end() - 1);
      for (const auto& [a, b] : edges)
      {
        adjacency[fill[a]++] = b;
        adjacency[fill[b]++] = a;
      }
    }

    // Iterative Tarjan: blocks are popped from an edge stack.
    bool merged = false;
    std::vector<int32_t> discovery(vertices, -1), low(vertices, 0), parent(vertices, -1);
    std::vector<int64_t> cursor(vertices, 0);
    std::vector<std::pair<int32_t, int32_t>> edgeStack;
    std::vector<int32_t> callStack;
    int32_t time = 0;
    for (int32_t root = 0; root < vertices; ++root)
    {
      if (discovery[root] >= 0)
        continue;
      discovery[root] = low[root] = time++;
      cursor[root] = offsets[root];
      callStack.assign(1, root);
      while (!callStack.empty())
      {
        const int32_t v = callStack.back();
        if (cursor[v] < offsets[v + 1])
        {
          const int32_t w = adjacency[cursor[v]++];
          if (discovery[w] < 0)
          {
            parent[w] = v;
            discovery[w] = low[w] = time++;
            cursor[w] = offsets[w];
            edgeStack.push_back({ v, w });
            callStack.push_back(w);
          }
          else if (w != parent[v] && discovery[w] < discovery[v])
          {
            edgeStack.push_back({ v, w });
            low[v] = std::min(low[v], discovery[w]);
          }
          continue;
        }
        callStack.pop_back();
        const int32_t p = parent[v];
        if (p < 0)
          continue;
        low[p] = std::min(low[p], low[v]);
        if (low[v] >= discovery[p])
        {
          // Block: edges down to (p, v). Merge the free groups in it.
          int32_t firstFree = -1;
          for (;;)
          {
            const auto [a, b] = edgeStack.back();
            edgeStack.pop_back();
            for (int32_t x : { a, b })
              if (isFreeVertex[x])
              {
                if (firstFree < 0)
                  firstFree = nodeOfVertex[x];
                else
                  merged = this->FreeSets.unite(firstFree, nodeOfVertex[x]) || merged;
              }
            if (a == p && b == v)
              break;
          }
        }
      }
    }
    return merged;
  }

  const TopologyGraph& G;
  std::vector<uint8_t> Free;
  std::vector<uint8_t> Label;
  mutable UnionFind FixedSets; // find() compresses paths
  mutable UnionFind FreeSets;
};

// ---------------------------------------------------------------------------
// Solvers for one piece. Labels are local (one per free node).

// Exhaustive depth-first search; improper partial labellings are pruned.
std::vector<uint8_t> solveExactly(const Piece& p)
{
  const int n = p.size();
  std::vector<uint8_t> l(n, 0), best;
  Energy bestEnergy;
  bool found = false;
  UnionFind uf;
  // Order: breadth-first over free edges, so conflicts are checked early.
  std::vector<int> order;
  {
    std::vector<uint8_t> seen(n, 0);
    for (int s = 0; s < n; ++s)
    {
      if (seen[s])
        continue;
      seen[s] = 1;
      order.push_back(s);
      for (size_t q = order.size() - 1; q < order.size(); ++q)
        for (int t : p.freeNeighbours[order[q]])
          if (!seen[t])
          {
            seen[t] = 1;
            order.push_back(t);
          }
    }
  }
  std::vector<int> position(n);
  for (int i = 0; i < n; ++i)
    position[order[i]] = i;
  // A node conflicts with an already assigned neighbour: cut 0 next to fill 1.
  auto consistent = [&](int v) {
    for (int t : p.freeNeighbours[v])
    {
      if (position[t] > position[v])
        continue;
      const int cut = p.isCut[v] ? v : t, fill = p.isCut[v] ? t : v;
      if (p.isCut[cut] && !p.isCut[fill] && !l[cut] && l[fill])
        return false;
    }
    return true;
  };
  std::vector<int> value(n, -1);
  int depth = 0;
  while (depth >= 0)
  {
    if (depth == n)
    {
      const Energy e = p.evaluate(l, uf);
      if (!found || e < bestEnergy)
      {
        found = true;
        bestEnergy = e;
        best = l;
      }
      --depth;
      continue;
    }
    const int v = order[depth];
    if (++value[depth] > 1)
    {
      value[depth] = -1;
      --depth;
      continue;
    }
    l[v] = static_cast<uint8_t>(value[depth]);
    if (consistent(v))
      ++depth;
  }
  return best;
}

// Flips node v and whatever properness forces with it (a cut going to 0 takes
// its adjacent fills to 0; a fill going to 1 takes its adjacent cuts to 1).
void flipWithForced(const Piece& p, std::vector<uint8_t>& l, int v)
{
  l[v] = !l[v];
  if (p.isCut[v] && !l[v])
  {
    for (int f : p.cutFillConflicts[v])
      l[f] = 0;
  }
  else if (!p.isCut[v] && l[v])
  {
    for (int t : p.freeNeighbours[v])
      if (p.isCut[t])
        l[t] = 1;
  }
}

// First-improvement descent over single (forced) flips. Returns the energy.
Energy descend(const Piece& p, std::vector<uint8_t>& l, Energy current, UnionFind& uf,
  const std::vector<int>& order, bool forced, Clock::time_point deadline, bool& timedOut)
{
  std::vector<uint8_t> trial;
  for (bool improved = true; improved;)
  {
    improved = false;
    for (int v : order)
    {
      trial = l;
      if (forced)
        flipWithForced(p, trial, v);
      else
        trial[v] = !trial[v];
      if (!forced && !p.proper(trial))
        continue;
      const Energy e = p.evaluate(trial, uf);
      if (e < current)
      {
        l.swap(trial);
        current = e;
        improved = true;
      }
    }
    if (Clock::now() > deadline)
    {
      timedOut = true;
      break;
    }
  }
  return current;
}

// Iterated local search: descend, then repeatedly perturb a few nodes and
// descend again, keeping the best. Deterministic for a given seed unless the
// deadline cuts it short.
std::vector<uint8_t> solveHeuristically(const Piece& p, uint64_t seed, Clock::time_point deadline,
  bool& timedOut)
{
  const int n = p.size();
  UnionFind uf;
  std::vector<uint8_t> l(n);
  for (int i = 0; i < n; ++i)
    l[i] = p.isCut[i];
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i)
    order[i] = i;
  // Cheap changes first.
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return p.cost[a] < p.cost[b]; });
  Energy best = descend(p, l, p.evaluate(l, uf), uf, order, true, deadline, timedOut);
  std::vector<uint8_t> bestLabels = l;
  std::mt19937_64 rng(seed);
  const int rounds = std::min(2000, 20 + 4 * n);
  for (int round = 0; round < rounds && !timedOut; ++round)
  {
    l = bestLabels;
    const int kicks = 2 + static_cast<int>(rng() % 3);
    for (int k = 0; k < kicks; ++k)
      flipWithForced(p, l, static_cast<int>(rng() % n));
    const Energy e = descend(p, l, p.evaluate(l, uf), uf, order, true, deadline, timedOut);
    if (e < best)
    {
      best = e;
      bestLabels = l;
    }
  }
  return bestLabels;
}

// The greedy baseline: single flips (no forced companions) while they help.
std::vector<uint8_t> solveGreedily(const Piece& p, Clock::time_point deadline, bool& timedOut)
{
  const int n = p.size();
  UnionFind uf;
  std::vector<uint8_t> l(n);
  for (int i = 0; i < n; ++i)
    l[i] = p.isCut[i];
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i)
    order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return p.cost[a] < p.cost[b]; });
  descend(p, l, p.evaluate(l, uf), uf, order, false, deadline, timedOut);
  return l;
}
} // namespace

// ---------------------------------------------------------------------------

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
    if (g.type[s] != VoxelClass::Cut || labels[s])
      continue;
    for (int64_t e = g.offsets[s]; e < g.offsets[s + 1]; ++e)
    {
      const int32_t t = g.adjacency[e];
      if (g.type[t] == VoxelClass::Fill && labels[t])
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

LabellingResult solveLabelling(
  const TopologyGraph& g, const LabellingOptions& options, const ProgressRange& progress)
{
  if (options.exactLimit < 0 || options.exactLimit > 30)
    throw std::invalid_argument("the exact limit must be between 0 and 30 free nodes");
  const Clock::time_point deadline = Clock::now() +
    std::chrono::microseconds(static_cast<int64_t>(std::max(0.0, options.timeLimitSeconds) * 1e6));
  const Decomposition decomposition(g, options.mode);
  std::vector<Piece> pieces = decomposition.pieces();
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
  int64_t done = 0;
  for (size_t k = 0; k < order.size(); ++k)
  {
    const Piece& p = pieces[order[k]];
    std::vector<uint8_t> local;
    bool timedOut = false;
    const bool exact = options.mode != SolverMode::Greedy && p.size() <= options.exactLimit;
    if (options.mode == SolverMode::Greedy)
      local = solveGreedily(p, deadline, timedOut);
    else if (exact)
      local = solveExactly(p);
    else
      local = solveHeuristically(p, options.seed + order[k], deadline, timedOut);
    stats.timeLimitReached = stats.timeLimitReached || timedOut;
    (exact ? stats.exactPieces : stats.heuristicPieces)++;
    (exact ? stats.exactFreeNodes : stats.heuristicFreeNodes) += p.size();
    stats.largestPiece = std::max<int64_t>(stats.largestPiece, p.size());
    for (int i = 0; i < p.size(); ++i)
      labels[p.nodes[i]] = local[i];
    done += p.size();
    if ((k & 63) == 0 || p.size() > 64)
      progress.update(0.05 + 0.9 * static_cast<double>(done) / std::max<int64_t>(1, totalFree));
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

LabellingResult bruteForceLabelling(const TopologyGraph& g, SolverMode mode)
{
  std::vector<int32_t> free;
  for (int32_t s = 0; s < g.nodeCount(); ++s)
    if (isFree(g.type[s], mode))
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

} // namespace toporoot
