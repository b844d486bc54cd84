#include "SkeletonBranches.h"

namespace toporoot
{

std::vector<std::vector<int32_t>> splitIntoBranches(const PointGraph& g, const std::vector<uint8_t>& allowed)
{
  const int32_t n = g.pointCount();
  auto in = [&](int32_t p) { return allowed.empty() || allowed[p] != 0; };
  // Degrees within the allowed points.
  std::vector<int> degree(n, 0);
  for (int32_t p = 0; p < n; ++p)
    if (in(p))
      g.forEachNeighbour(p, [&](int32_t q, double) { degree[p] += in(q); });
  auto usable = [&](int32_t p) { return in(p) && degree[p] > 0; };
  std::vector<uint8_t> node(n, 0), visited(n, 0);
  for (int32_t p = 0; p < n; ++p)
    node[p] = usable(p) && degree[p] != 2;
  std::vector<std::vector<int32_t>> branches;
  auto walk = [&](int32_t start, int32_t first) {
    std::vector<int32_t> branch{ start };
    int32_t previous = start, current = first;
    while (!node[current])
    {
      visited[current] = 1;
      branch.push_back(current);
      int32_t next = -1;
      g.forEachNeighbour(current, [&](int32_t q, double) {
        if (next < 0 && q != previous && in(q))
          next = q;
      });
      previous = current;
      current = next;
    }
    branch.push_back(current);
    branches.push_back(std::move(branch));
  };
  for (int32_t p = 0; p < n; ++p)
  {
    if (!node[p])
      continue;
    g.forEachNeighbour(p, [&](int32_t q, double) {
      if (!in(q))
        return;
      if (node[q])
      {
        if (p < q)
          branches.push_back({ p, q });
      }
      else if (!visited[q])
        walk(p, q);
    });
  }
  for (int32_t p = 0; p < n; ++p)
    if (usable(p) && !node[p] && !visited[p])
    {
      node[p] = 1; // a ring: anchored at its smallest point
      int32_t first = -1;
      g.forEachNeighbour(p, [&](int32_t q, double) {
        if (first < 0 && in(q))
          first = q;
      });
      walk(p, first);
    }
  return branches;
}

} // namespace toporoot
