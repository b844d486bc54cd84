#include "ExactSolver.h"

#include <utility>

namespace toporoot
{
namespace
{
// Union-find that can take back its last unions (union by size, no path
// compression): the search's partial labelling grows and shrinks by one node.
class RollbackUnionFind
{
public:
  explicit RollbackUnionFind(int n)
    : Parent(static_cast<size_t>(n))
    , Size(static_cast<size_t>(n), 1)
  {
    for (int i = 0; i < n; ++i)
      this->Parent[static_cast<size_t>(i)] = i;
  }
  int find(int a) const
  {
    while (this->Parent[static_cast<size_t>(a)] != a)
      a = this->Parent[static_cast<size_t>(a)];
    return a;
  }
  bool unite(int a, int b)
  {
    a = this->find(a);
    b = this->find(b);
    if (a == b)
      return false;
    if (this->Size[static_cast<size_t>(a)] < this->Size[static_cast<size_t>(b)])
      std::swap(a, b);
    this->Parent[static_cast<size_t>(b)] = a;
    this->Size[static_cast<size_t>(a)] += this->Size[static_cast<size_t>(b)];
    this->Joined.push_back(b);
    return true;
  }
  size_t unions() const { return this->Joined.size(); }
  void undoTo(size_t mark)
  {
    while (this->Joined.size() > mark)
    {
      const int b = this->Joined.back();
      this->Joined.pop_back();
      const int a = this->Parent[static_cast<size_t>(b)];
      this->Size[static_cast<size_t>(a)] -= this->Size[static_cast<size_t>(b)];
      this->Parent[static_cast<size_t>(b)] = b;
    }
  }

private:
  std::vector<int> Parent, Size, Joined;
};
} // namespace

ExactSearchResult solveExactly(const Piece& p, const SearchBudget& budget)
{
  const int n = p.size();
  ExactSearchResult result;
  std::vector<uint8_t> l(n, 0);
  Energy bestEnergy;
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
  // The topological energy of the assigned nodes, kept as they come and go
  // (2 per component of either label, less the Euler characteristic of the
  // 1-nodes). A leaf whose topology is worse than the best cannot win, so only
  // the others are evaluated in full: same leaves, same energies, same result.
  // Each node's fixed groups, with the label a node needs to join one.
  std::vector<std::vector<std::pair<int, uint8_t>>> groups(static_cast<size_t>(n));
  for (const auto& [a, g] : p.oneEdges)
    groups[static_cast<size_t>(a)].push_back({ g, 1 });
  for (const auto& [a, g] : p.zeroEdges)
    groups[static_cast<size_t>(a)].push_back({ g, 0 });
  RollbackUnionFind components(p.vertexCount());
  int64_t topology = 2 * static_cast<int64_t>(p.fixedOnes + p.fixedZeros);
  std::vector<int64_t> topologyBefore(static_cast<size_t>(n), 0);
  std::vector<size_t> unionsBefore(static_cast<size_t>(n), 0);
  std::vector<uint8_t> applied(static_cast<size_t>(n), 0);
  auto apply = [&](int d, int v) {
    topologyBefore[static_cast<size_t>(d)] = topology;
    unionsBefore[static_cast<size_t>(d)] = components.unions();
    applied[static_cast<size_t>(d)] = 1;
    const uint8_t x = l[v];
    topology += 2 - (x ? p.euler[v] : 0);
    for (int u : p.freeNeighbours[v])
      if (position[u] < position[v] && l[u] == x && components.unite(u, v))
        topology -= 2;
    for (const auto& [group, label] : groups[static_cast<size_t>(v)])
      if (label == x && components.unite(v, group))
        topology -= 2;
  };
  auto undo = [&](int d) {
    components.undoTo(unionsBefore[static_cast<size_t>(d)]);
    topology = topologyBefore[static_cast<size_t>(d)];
    applied[static_cast<size_t>(d)] = 0;
  };
  std::vector<int> value(n, -1);
  int depth = 0;
  for (uint32_t steps = 1; depth >= 0; ++steps)
  {
    if ((steps & 0xffff) == 0 && budget.exhausted())
      return result;
    if (depth == n)
    {
      if (result.labels.empty() || topology <= bestEnergy.topology)
      {
        const Energy e = p.evaluate(l, uf);
        if (result.labels.empty() || e < bestEnergy)
        {
          bestEnergy = e;
          result.labels = l;
        }
      }
      ++result.leaves;
      --depth;
      continue;
    }
    if (applied[static_cast<size_t>(depth)])
      undo(depth);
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
    {
      apply(depth, v);
      ++depth;
    }
  }
  result.complete = true;
  return result;
}

} // namespace toporoot
