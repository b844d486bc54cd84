#include "LocalSearch.h"

#include "ExactSolver.h"

#include <algorithm>
#include <queue>

namespace toporoot
{

bool descend(PieceState& state, const std::vector<int>& order, const SearchBudget& budget,
  bool& timedOut)
{
  const Energy zero;
  bool changed = false;
  for (bool improved = true; improved;)
  {
    improved = false;
    for (int v : order)
    {
      if (!state.flipIsProper(v) || !(state.flipDelta(v) < zero))
        continue;
      const Energy before = state.energy();
      state.flip(v);
      if (!(state.energy() < before))
      {
        state.flip(v); // flipDelta is exact, so this does not happen; the energy never rises
        continue;
      }
      improved = changed = true;
    }
    if (budget.exhausted())
    {
      timedOut = true;
      break;
    }
  }
  return changed;
}

namespace
{
// Exact re-optimisation of a window of free nodes with every other node fixed
// at its current label: the nodes outside the window collapse into their
// components, which become the fixed groups of a small piece. Returns whether
// the window found a better labelling (and applied it).
bool improveWindow(
  PieceState& state, const Piece& p, const std::vector<int>& window, const SearchBudget& budget)
{
  const int n = p.size();
  const int V = p.vertexCount();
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

  const int k = static_cast<int>(window.size());
  PieceBuilder sub(k);
  for (int i = 0; i < k; ++i)
  {
    const int v = window[i];
    sub.setNode(i, p.nodes[v], p.original[v], p.rank[v], p.euler[v], p.cost[v]);
  }
  for (int i = 0; i < k; ++i)
  {
    const int v = window[i];
    for (int t : p.freeNeighbours[v])
    {
      if (inWindow[t] >= 0)
      {
        sub.linkFree(i, inWindow[t]);
        continue;
      }
      sub.linkFixed(i, uf.find(t), label(t));
      // Properness with fixed outside neighbours.
      if (p.rank[t] < p.rank[v] && label(t))
        sub.force(i, 1);
      if (p.rank[t] > p.rank[v] && !label(t))
        sub.force(i, 0);
    }
  }
  for (const auto& [a, g] : p.oneEdges)
    if (inWindow[a] >= 0)
      sub.linkFixed(inWindow[a], uf.find(g), 1);
  for (const auto& [a, g] : p.zeroEdges)
    if (inWindow[a] >= 0)
      sub.linkFixed(inWindow[a], uf.find(g), 0);
  const Piece small = sub.build();

  std::vector<uint8_t> current(k);
  for (int i = 0; i < k; ++i)
    current[i] = state.labels()[window[i]];
  UnionFind scratch;
  const Energy before = small.evaluate(current, scratch);
  const std::vector<uint8_t> best = solveExactly(small, budget).labels;
  if (best.empty() || !(small.evaluate(best, scratch) < before))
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
bool groupMoves(PieceState& state, const Piece& p, const SearchBudget& budget, bool& timedOut)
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
      if (budget.exhausted())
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
        // Plain names: the lambda below captures them (not allowed for bindings).
        const auto d = queue.top().first;
        const auto v = queue.top().second;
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

} // namespace

namespace
{
// The breadth-first ball of at most `size` free nodes around `centre`.
// `mark` (one entry per free node) is scratch space; `stamp` must differ
// from every earlier call's (entries equal to it mean "in this ball").
void ballAround(const Piece& p, int centre, int size, std::vector<int64_t>& mark, int64_t stamp,
  std::vector<int>& ball)
{
  ball.assign(1, centre);
  mark[centre] = stamp;
  for (size_t q = 0; q < ball.size() && static_cast<int>(ball.size()) < size; ++q)
    for (int t : p.freeNeighbours[ball[q]])
      if (mark[t] != stamp && static_cast<int>(ball.size()) < size)
      {
        mark[t] = stamp;
        ball.push_back(t);
      }
}
} // namespace

std::vector<uint8_t> improveLocally(const Piece& p, const std::vector<uint8_t>& start,
  const std::vector<int>& focus, int windowSize, const SearchBudget& budget, bool& timedOut)
{
  PieceState state(p, start);
  const std::vector<int> order = p.cheapestFirst();
  descend(state, order, budget, timedOut);
  std::vector<int> window;
  std::vector<int64_t> mark(static_cast<size_t>(p.size()), -1);
  int64_t stamp = 0;
  for (bool improved = true; improved && !timedOut;)
  {
    improved = false;
    if (groupMoves(state, p, budget, timedOut))
    {
      improved = true;
      descend(state, order, budget, timedOut);
    }
    for (size_t k = 0; k < focus.size() && !timedOut; ++k)
    {
      ballAround(p, focus[k], windowSize, mark, stamp++, window);
      if (improveWindow(state, p, window, budget))
      {
        improved = true;
        descend(state, order, budget, timedOut);
      }
      if (budget.exhausted())
        timedOut = true;
    }
  }
  return state.labels();
}

std::vector<uint8_t> solveHeuristically(
  const Piece& p, int windowSize, const SearchBudget& budget, bool& timedOut)
{
  std::vector<int> everyNode(static_cast<size_t>(p.size()));
  for (int v = 0; v < p.size(); ++v)
    everyNode[v] = v;
  return improveLocally(p, p.original, everyNode, windowSize, budget, timedOut);
}

std::vector<uint8_t> solveGreedily(const Piece& p, const SearchBudget& budget, bool& timedOut)
{
  PieceState state(p, p.original);
  descend(state, p.cheapestFirst(), budget, timedOut);
  return state.labels();
}

} // namespace toporoot
