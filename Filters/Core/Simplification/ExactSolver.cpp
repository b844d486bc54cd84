#include "ExactSolver.h"

namespace toporoot
{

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
  std::vector<int> value(n, -1);
  int depth = 0;
  for (uint32_t steps = 1; depth >= 0; ++steps)
  {
    if ((steps & 0xffff) == 0 && budget.exhausted())
      return result;
    if (depth == n)
    {
      const Energy e = p.evaluate(l, uf);
      if (result.labels.empty() || e < bestEnergy)
      {
        bestEnergy = e;
        result.labels = l;
      }
      ++result.leaves;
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
  result.complete = true;
  return result;
}

} // namespace toporoot
