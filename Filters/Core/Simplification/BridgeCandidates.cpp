#include "BridgeCandidates.h"

#include "UnionFind.h"

#include <queue>
#include <unordered_map>

namespace toporoot
{

int64_t carveBridges(const TopologyGraph& g, const std::vector<uint8_t>& labels,
  uint8_t* classes, const GridDims& d, Connectivity c, const GeometricCost& cost,
  std::vector<uint8_t>& considered)
{
  const int32_t n = g.nodeCount();
  UnionFind shape(static_cast<size_t>(n));
  for (int32_t s = 0; s < n; ++s)
    if (labels[s])
      for (int64_t e = g.offsets[s]; e < g.offsets[s + 1]; ++e)
        if (labels[g.adjacency[e]])
          shape.unite(s, g.adjacency[e]);
  // Candidate fills and the component each path starts from.
  std::vector<int32_t> startOf(static_cast<size_t>(n), -1);
  std::vector<int32_t> candidates;
  for (int32_t s = 0; s < n; ++s)
  {
    if (g.type[s] != VoxelClass::Fill || labels[s])
      continue;
    int32_t first = -1;
    bool several = false;
    for (int64_t e = g.offsets[s]; e < g.offsets[s + 1]; ++e)
    {
      const int32_t t = g.adjacency[e];
      if (!labels[t])
        continue;
      const int32_t comp = shape.find(t);
      if (first < 0)
        first = comp;
      else if (comp != first)
        several = true;
    }
    if (several)
    {
      startOf[s] = first;
      candidates.push_back(s);
    }
  }
  considered.assign(static_cast<size_t>(n), 0);
  for (int32_t s : candidates)
    considered[s] = 1;
  if (candidates.empty())
    return 0;
  std::vector<int32_t> slot(static_cast<size_t>(n), -1);
  for (size_t k = 0; k < candidates.size(); ++k)
    slot[candidates[k]] = static_cast<int32_t>(k);
  std::vector<std::vector<int64_t>> voxelsOf(candidates.size());
  for (int64_t i = 0; i < d.voxelCount(); ++i)
  {
    if (!isFillLike(static_cast<VoxelClass>(classes[i])))
      continue; // candidates are fills: no need to look the others up
    const int32_t k = slot[g.nodeOfVoxel[i]];
    if (k >= 0)
      voxelsOf[k].push_back(i);
  }
  auto forEachAdjacent = [&](int64_t i, auto&& visit) { d.forEachNeighbourOf(i, c, visit); };
  int64_t carved = 0;
  for (size_t k = 0; k < candidates.size(); ++k)
  {
    const int32_t node = candidates[k];
    const std::vector<int64_t>& voxels = voxelsOf[k];
    const int32_t from = startOf[node];
    auto componentOf = [&](int64_t j) {
      const int32_t t = g.nodeOfVoxel[j];
      return labels[t] ? shape.find(t) : -1;
    };
    std::unordered_map<int64_t, double> dist;
    std::unordered_map<int64_t, int64_t> previous;
    using Item = std::pair<double, int64_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    for (int64_t i : voxels)
    {
      bool touches = false;
      forEachAdjacent(i, [&](int64_t j) { touches = touches || componentOf(j) == from; });
      if (touches)
      {
        dist[i] = cost.at(i) + 1e-6;
        queue.push({ dist[i], i });
      }
    }
    int64_t target = -1;
    while (!queue.empty() && target < 0)
    {
      // Plain names, not a structured binding: the lambda below captures
      // them, which C++17 (and clang) do not allow for bindings.
      const double du = queue.top().first;
      const int64_t u = queue.top().second;
      queue.pop();
      if (du > dist[u])
        continue;
      forEachAdjacent(u, [&](int64_t j) {
        if (target >= 0)
          return;
        const int32_t comp = componentOf(j);
        if (comp >= 0 && comp != from)
        {
          target = u;
          return;
        }
        if (g.nodeOfVoxel[j] != node)
          return;
        const double dj = du + cost.at(j) + 1e-6;
        const auto it = dist.find(j);
        if (it == dist.end() || dj < it->second)
        {
          dist[j] = dj;
          previous[j] = u;
          queue.push({ dj, j });
        }
      });
    }
    for (int64_t v = target; v >= 0;)
    {
      classes[v] = static_cast<uint8_t>(VoxelClass::Bridge);
      ++carved;
      const auto it = previous.find(v);
      v = it == previous.end() ? -1 : it->second;
    }
  }
  return carved;
}

} // namespace toporoot
