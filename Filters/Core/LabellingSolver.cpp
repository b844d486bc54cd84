#include "LabellingSolver.h"

#include "UnionFind.h"

#include <algorithm>
#include <chrono>
#include <queue>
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
      return isFillLike(c);
    default:
      return c == VoxelClass::Cut || isFillLike(c);
  }
}

using Clock = std::chrono::steady_clock;

// ---------------------------------------------------------------------------
// One piece of the decomposition, with local indices: free nodes 0..n-1, then
// the fixed groups it touches (a group is a set of fixed nodes of one label
// joined by fixed-fixed edges, which are always connected to each other).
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

  /// The unmodified labelling: cuts 1, fills 0.
  std::vector<uint8_t> originalLabels() const { return this->original; }

  /// Free nodes by increasing geometric cost (ties by index).
  std::vector<int> cheapestFirst() const
  {
    std::vector<int> order(this->nodes.size());
    for (size_t i = 0; i < order.size(); ++i)
      order[i] = static_cast<int>(i);
    std::stable_sort(
      order.begin(), order.end(), [&](int a, int b) { return this->cost[a] < this->cost[b]; });
    return order;
  }

  bool proper(const std::vector<uint8_t>& l) const
  {
    for (int v = 0; v < this->size(); ++v)
      if (l[v])
        for (int h : this->higher[v])
          if (!l[h])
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
        p.original.push_back(TopologyGraph::originalLabel(this->G.type[s]));
        p.rank.push_back(static_cast<uint8_t>(this->G.type[s]));
        p.euler.push_back(this->G.euler[s]);
        p.cost.push_back(this->G.cost[s]);
      }
    std::vector<int> groupLocal(n, -1);
    std::vector<int32_t> touched;
    for (Piece& p : out)
    {
      const int size = p.size();
      p.freeNeighbours.assign(size, {});
      p.higher.assign(size, {});
      p.lower.assign(size, {});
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
            if (p.rank[j] > p.rank[i])
              p.higher[i].push_back(j);
            else if (p.rank[j] < p.rank[i])
              p.lower[i].push_back(j);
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
  // A node conflicts with an already assigned neighbour when the lower-class
  // one is 1 and the higher-class one 0.
  auto consistent = [&](int v) {
    for (int h : p.higher[v])
      if (position[h] < position[v] && l[v] && !l[h])
        return false;
    for (int w : p.lower[v])
      if (position[w] < position[v] && l[w] && !l[v])
        return false;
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
    if (!p.forced.empty() && p.forced[v] >= 0 && p.forced[v] != value[depth])
      continue;
    l[v] = static_cast<uint8_t>(value[depth]);
    if (consistent(v))
      ++depth;
  }
  return best;
}

// ---------------------------------------------------------------------------
// Local search for pieces too large to enumerate.
//
// PieceState keeps, for the current labelling, the components of G1 and G0
// and the number of biconnected blocks at every vertex, so that the change of
// energy of flipping one node costs O(degree): removing v from its graph
// splits its component into blocks(v) parts (or deletes it when v is
// isolated); adding v to the other graph merges the distinct components
// among its neighbours there.
class PieceState
{
public:
  PieceState(const Piece& p, std::vector<uint8_t> labels)
    : P(p)
    , L(std::move(labels))
  {
    const int n = p.size();
    this->Vertices = n + p.fixedOnes + p.fixedZeros;
    std::vector<std::vector<int>> adjacency(this->Vertices);
    auto link = [&](int a, int b) {
      adjacency[a].push_back(b);
      adjacency[b].push_back(a);
    };
    for (const auto& [a, b] : p.freeEdges)
      link(a, b);
    for (const auto& [a, g] : p.oneEdges)
      link(a, g);
    for (const auto& [a, g] : p.zeroEdges)
      link(a, g);
    this->Offsets.assign(this->Vertices + 1, 0);
    for (int v = 0; v < this->Vertices; ++v)
      this->Offsets[v + 1] = this->Offsets[v] + static_cast<int>(adjacency[v].size());
    this->Adjacency.reserve(this->Offsets.back());
    for (const auto& list : adjacency)
      this->Adjacency.insert(this->Adjacency.end(), list.begin(), list.end());
    this->Component.assign(this->Vertices, -1);
    this->Blocks.assign(this->Vertices, 0);
    this->rebuild();
  }

  const std::vector<uint8_t>& labels() const { return this->L; }
  const Energy& energy() const { return this->Current; }
  int vertexCount() const { return this->Vertices; }
  int component(int v) const { return this->Component[v]; }
  template <typename Visit>
  void forEachNeighbour(int v, Visit&& visit) const
  {
    for (int e = this->Offsets[v]; e < this->Offsets[v + 1]; ++e)
      visit(this->Adjacency[e]);
  }

  uint8_t label(int v) const
  {
    const int n = this->P.size();
    return v < n ? this->L[v] : (v < n + this->P.fixedOnes ? 1 : 0);
  }

  bool flipIsProper(int v) const
  {
    if (!this->L[v])
    {
      for (int h : this->P.higher[v]) // going to 1: higher neighbours must be 1
        if (!this->L[h])
          return false;
      return true;
    }
    for (int w : this->P.lower[v]) // going to 0: lower neighbours must be 0
      if (this->L[w])
        return false;
    return true;
  }

  Energy flipDelta(int v) const
  {
    const uint8_t from = this->L[v], to = !from;
    bool hasSameNeighbour = false;
    int distinct = 0;
    int seen[64];
    for (int e = this->Offsets[v]; e < this->Offsets[v + 1]; ++e)
    {
      const int w = this->Adjacency[e];
      if (this->label(w) == from)
      {
        hasSameNeighbour = true;
        continue;
      }
      const int c = this->Component[w];
      bool known = false;
      for (int i = 0; i < std::min(distinct, 64) && !known; ++i)
        known = seen[i] == c;
      if (!known)
      {
        if (distinct < 64)
          seen[distinct] = c;
        ++distinct;
      }
    }
    const int leaving = hasSameNeighbour ? this->Blocks[v] - 1 : -1;
    const int joining = 1 - distinct;
    Energy d;
    d.topology = 2 * (leaving + joining) - (to ? this->P.euler[v] : -this->P.euler[v]);
    const bool changedAfter = to != this->P.original[v];
    d.geometry = changedAfter ? this->P.cost[v] : -this->P.cost[v];
    return d;
  }

  void set(const std::vector<uint8_t>& labels)
  {
    this->L = labels;
    this->rebuild();
  }

  void flip(int v)
  {
    this->L[v] = !this->L[v];
    this->rebuild();
  }

  // Components, block counts and energy from scratch (iterative Tarjan over
  // the edges whose ends have the same label).
  void rebuild()
  {
    const int V = this->Vertices;
    std::fill(this->Component.begin(), this->Component.end(), -1);
    std::fill(this->Blocks.begin(), this->Blocks.end(), 0);
    this->Discovery.assign(V, -1);
    this->Low.assign(V, 0);
    this->Cursor.assign(V, 0);
    this->Parent.assign(V, -1);
    int time = 0, components[2] = { 0, 0 };
    std::vector<int>& stack = this->Stack;
    for (int root = 0; root < V; ++root)
    {
      if (this->Discovery[root] >= 0)
        continue;
      const uint8_t x = this->label(root);
      const int id = components[x]++ * 2 + x;
      this->Discovery[root] = this->Low[root] = time++;
      this->Component[root] = id;
      this->Cursor[root] = this->Offsets[root];
      stack.assign(1, root);
      int rootChildren = 0;
      while (!stack.empty())
      {
        const int v = stack.back();
        if (this->Cursor[v] < this->Offsets[v + 1])
        {
          const int w = this->Adjacency[this->Cursor[v]++];
          if (this->label(w) != x)
            continue;
          if (this->Discovery[w] < 0)
          {
            this->Parent[w] = v;
            this->Discovery[w] = this->Low[w] = time++;
            this->Component[w] = id;
            this->Cursor[w] = this->Offsets[w];
            stack.push_back(w);
            if (v == root)
              ++rootChildren;
          }
          else if (w != this->Parent[v])
            this->Low[v] = std::min(this->Low[v], this->Discovery[w]);
          continue;
        }
        stack.pop_back();
        const int p = this->Parent[v];
        if (p < 0)
          continue;
        this->Low[p] = std::min(this->Low[p], this->Low[v]);
        if (p != root && this->Low[v] >= this->Discovery[p])
          ++this->Blocks[p]; // v's subtree hangs off p as a block of its own
      }
      // Non-root vertices with a parent are in one more block (the one above);
      // the root is in one block per child.
      this->Blocks[root] = rootChildren;
    }
    for (int v = 0; v < V; ++v)
      if (this->Parent[v] >= 0)
        ++this->Blocks[v];
    Energy e;
    e.topology = 2 * (components[0] + components[1]);
    for (int i = 0; i < this->P.size(); ++i)
    {
      if (this->L[i])
        e.topology -= this->P.euler[i];
      if (this->L[i] != this->P.original[i])
        e.geometry += this->P.cost[i];
    }
    this->Current = e;
  }

private:
  const Piece& P;
  std::vector<uint8_t> L;
  int Vertices = 0;
  std::vector<int> Offsets, Adjacency;
  std::vector<int> Component, Blocks;
  std::vector<int> Discovery, Low, Cursor, Parent, Stack;
  Energy Current;
};

// First-improvement descent over single proper flips, in the given order,
// until no flip helps. Returns whether anything changed.
bool descend(PieceState& state, const std::vector<int>& order, Clock::time_point deadline,
  bool& timedOut)
{
  const Energy zero;
  bool changed = false;
  for (bool improved = true; improved;)
  {
    improved = false;
    for (int v : order)
    {
      if (!state.flipIsProper(v))
        continue;
      if (state.flipDelta(v) < zero)
      {
        state.flip(v);
        improved = changed = true;
      }
    }
    if (Clock::now() > deadline)
    {
      timedOut = true;
      break;
    }
  }
  return changed;
}

// Exact re-optimisation of a window of free nodes with every other node fixed
// at its current label: the nodes outside the window collapse into their
// components, which become the fixed groups of a small piece. Returns whether
// the window found a better labelling (and applied it).
bool improveWindow(PieceState& state, const Piece& p, const std::vector<int>& window)
{
  const int n = p.size();
  const int V = n + p.fixedOnes + p.fixedZeros;
  std::vector<int> inWindow(n, -1);
  for (size_t i = 0; i < window.size(); ++i)
    inWindow[window[i]] = static_cast<int>(i);
  auto label = [&](int v) { return state.label(v); };
  // Components of the graph without the window, per label.
  UnionFind uf(static_cast<size_t>(V));
  for (const auto& [a, b] : p.freeEdges)
    if (inWindow[a] < 0 && inWindow[b] < 0 && label(a) == label(b))
      uf.unite(a, b);
  for (const auto& [a, g] : p.oneEdges)
    if (inWindow[a] < 0 && label(a) == 1)
      uf.unite(a, g);
  for (const auto& [a, g] : p.zeroEdges)
    if (inWindow[a] < 0 && label(a) == 0)
      uf.unite(a, g);

  Piece sub;
  const int k = static_cast<int>(window.size());
  sub.forced.assign(k, -1);
  for (int v : window)
  {
    sub.nodes.push_back(p.nodes[v]);
    sub.original.push_back(p.original[v]);
    sub.rank.push_back(p.rank[v]);
    sub.euler.push_back(p.euler[v]);
    sub.cost.push_back(p.cost[v]);
  }
  sub.freeNeighbours.assign(k, {});
  sub.higher.assign(k, {});
  sub.lower.assign(k, {});
  std::vector<std::pair<int, int>> ones, zeros; // (outside root, window index)
  auto outside = [&](int wi, int u) {
    (label(u) ? ones : zeros).push_back({ uf.find(u), wi });
  };
  for (int i = 0; i < k; ++i)
  {
    const int v = window[i];
    for (int t : p.freeNeighbours[v])
    {
      if (inWindow[t] >= 0)
      {
        const int j = inWindow[t];
        sub.freeNeighbours[i].push_back(j);
        if (i < j)
          sub.freeEdges.push_back({ i, j });
        if (p.rank[t] > p.rank[v])
          sub.higher[i].push_back(j);
        else if (p.rank[t] < p.rank[v])
          sub.lower[i].push_back(j);
        continue;
      }
      outside(i, t);
      // Properness with fixed outside neighbours.
      if (p.rank[t] < p.rank[v] && label(t))
        sub.forced[i] = 1;
      if (p.rank[t] > p.rank[v] && !label(t))
        sub.forced[i] = 0;
    }
  }
  for (const auto& [a, g] : p.oneEdges)
    if (inWindow[a] >= 0)
      ones.push_back({ uf.find(g), inWindow[a] });
  for (const auto& [a, g] : p.zeroEdges)
    if (inWindow[a] >= 0)
      zeros.push_back({ uf.find(g), inWindow[a] });
  auto localise = [&](std::vector<std::pair<int, int>>& list, int base,
                    std::vector<std::pair<int, int>>& edges) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    int count = 0, previous = -1;
    for (const auto& [root, wi] : list)
    {
      if (root != previous)
      {
        ++count;
        previous = root;
      }
      edges.push_back({ wi, base + count - 1 });
    }
    return count;
  };
  sub.fixedOnes = localise(ones, k, sub.oneEdges);
  sub.fixedZeros = localise(zeros, k + sub.fixedOnes, sub.zeroEdges);

  std::vector<uint8_t> current(k);
  for (int i = 0; i < k; ++i)
    current[i] = state.labels()[window[i]];
  UnionFind scratch;
  const Energy before = sub.evaluate(current, scratch);
  const std::vector<uint8_t> best = solveExactly(sub);
  if (best.empty() || !(sub.evaluate(best, scratch) < before))
    return false;
  std::vector<uint8_t> labels = state.labels();
  for (int i = 0; i < k; ++i)
    labels[window[i]] = best[i];
  state.set(labels);
  return true;
}

// Sets l[v] = value and whatever properness then forces, transitively: a
// node going to 1 takes its higher-class neighbours to 1, a node going to 0
// its lower-class neighbours to 0.
void assignWithForced(const Piece& p, std::vector<uint8_t>& l, int v, uint8_t value)
{
  std::vector<int> stack{ v };
  l[v] = value;
  while (!stack.empty())
  {
    const int u = stack.back();
    stack.pop_back();
    for (int w : value ? p.higher[u] : p.lower[u])
      if (l[w] != value)
      {
        l[w] = value;
        stack.push_back(w);
      }
  }
}

// Tries `labels`; keeps them when the energy is lower. Returns whether it did.
bool tryLabels(PieceState& state, const Piece& p, const std::vector<uint8_t>& labels, UnionFind& uf)
{
  if (!p.proper(labels) || !(p.evaluate(labels, uf) < state.energy()))
    return false;
  state.set(labels);
  return true;
}

// Moves that need many nodes to change together, which single flips and
// small windows miss:
// - joining two components of G_x (x = 1: shape pieces, x = 0: background
//   pieces, i.e. a cavity and the outside) along the cheapest path of free
//   nodes of the other label (Dijkstra on node costs);
// - deleting a component of G_x that holds no fixed node (an island made of
//   cuts only, or a cavity made of fills only).
bool groupMoves(PieceState& state, const Piece& p, Clock::time_point deadline, bool& timedOut)
{
  const int n = p.size();
  UnionFind uf;
  bool improved = false;
  for (uint8_t x : { uint8_t(1), uint8_t(0) })
  {
    // Components of G_x and their members, in a deterministic order.
    std::vector<int> ids;
    for (int v = 0; v < state.vertexCount(); ++v)
      if (state.label(v) == x)
        ids.push_back(state.component(v));
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    for (int id : ids)
    {
      if (Clock::now() > deadline)
      {
        timedOut = true;
        return improved;
      }
      // Members may have changed since `ids` was taken; skip stale ones.
      std::vector<int> members;
      bool hasFixed = false;
      for (int v = 0; v < state.vertexCount(); ++v)
        if (state.label(v) == x && state.component(v) == id)
        {
          members.push_back(v);
          hasFixed = hasFixed || v >= n;
        }
      if (members.empty())
        continue;
      if (!hasFixed)
      {
        std::vector<uint8_t> l = state.labels();
        for (int v : members)
          assignWithForced(p, l, v, !x);
        if (tryLabels(state, p, l, uf))
        {
          improved = true;
          continue;
        }
      }
      // Dijkstra from the component over free nodes of the other label.
      std::vector<double> dist(n, 1e300);
      std::vector<int> previous(n, -1);
      using Item = std::pair<double, int>;
      std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
      for (int v : members)
        state.forEachNeighbour(v, [&](int w) {
          if (w < n && state.label(w) != x && p.cost[w] + 1e-9 < dist[w])
          {
            dist[w] = p.cost[w] + 1e-9;
            previous[w] = -1;
            queue.push({ dist[w], w });
          }
        });
      int target = -1;
      while (!queue.empty() && target < 0)
      {
        const auto [d, v] = queue.top();
        queue.pop();
        if (d > dist[v])
          continue;
        state.forEachNeighbour(v, [&](int w) {
          if (target >= 0)
            return;
          if (state.label(w) == x && state.component(w) != id)
          {
            target = v;
            return;
          }
          if (w < n && state.label(w) != x && d + p.cost[w] + 1e-9 < dist[w])
          {
            dist[w] = d + p.cost[w] + 1e-9;
            previous[w] = v;
            queue.push({ dist[w], w });
          }
        });
      }
      if (target < 0)
        continue;
      std::vector<uint8_t> l = state.labels();
      for (int v = target; v >= 0; v = previous[v])
        assignWithForced(p, l, v, x);
      improved = tryLabels(state, p, l, uf) || improved;
    }
  }
  return improved;
}

// Large pieces: descent over single flips, then group moves and exact
// re-optimisation of windows of `windowSize` free nodes around every node,
// repeated while they help. Deterministic; the deadline may cut it short.
std::vector<uint8_t> solveHeuristically(
  const Piece& p, int windowSize, Clock::time_point deadline, bool& timedOut)
{
  const int n = p.size();
  PieceState state(p, p.originalLabels());
  const std::vector<int> order = p.cheapestFirst();
  descend(state, order, deadline, timedOut);
  std::vector<int> window, queueIndex(n, -1);
  for (bool improved = true; improved && !timedOut;)
  {
    improved = false;
    if (groupMoves(state, p, deadline, timedOut))
    {
      improved = true;
      descend(state, order, deadline, timedOut);
    }
    for (int centre = 0; centre < n && !timedOut; ++centre)
    {
      // Breadth-first ball of free nodes around the centre.
      window.assign(1, centre);
      queueIndex[centre] = centre;
      for (size_t q = 0; q < window.size() && static_cast<int>(window.size()) < windowSize; ++q)
        for (int t : p.freeNeighbours[window[q]])
          if (queueIndex[t] != centre && static_cast<int>(window.size()) < windowSize)
          {
            queueIndex[t] = centre;
            window.push_back(t);
          }
      if (improveWindow(state, p, window))
      {
        improved = true;
        descend(state, order, deadline, timedOut);
      }
      if (Clock::now() > deadline)
        timedOut = true;
    }
  }
  return state.labels();
}

// The greedy baseline: single flips while they help, cheapest nodes first.
std::vector<uint8_t> solveGreedily(const Piece& p, Clock::time_point deadline, bool& timedOut)
{
  PieceState state(p, p.originalLabels());
  descend(state, p.cheapestFirst(), deadline, timedOut);
  return state.labels();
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

LabellingResult solveLabelling(const TopologyGraph& g, const LabellingOptions& options,
  const ProgressRange& progress, const std::vector<uint8_t>* previous,
  const std::vector<uint8_t>* changed)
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
    // Past the deadline even small pieces get the (fast) local search, so that
    // many near-limit pieces cannot run away with the time.
    const bool exact = options.mode != SolverMode::Greedy && p.size() <= options.exactLimit &&
      (p.size() <= 12 || Clock::now() < deadline);
    stats.timeLimitReached = stats.timeLimitReached || (!exact && p.size() <= options.exactLimit &&
      options.mode != SolverMode::Greedy);
    const bool unchanged = previous && changed &&
      std::none_of(p.nodes.begin(), p.nodes.end(), [&](int32_t s) { return (*changed)[s] != 0; });
    if (unchanged)
    {
      local.resize(p.nodes.size());
      for (size_t i = 0; i < p.nodes.size(); ++i)
        local[i] = (*previous)[p.nodes[i]];
    }
    else if (options.mode == SolverMode::Greedy)
      local = solveGreedily(p, deadline, timedOut);
    else if (exact)
      local = solveExactly(p);
    else
      local = solveHeuristically(p, options.windowSize, deadline, timedOut);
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
