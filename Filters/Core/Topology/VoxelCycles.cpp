#include "VoxelCycles.h"

#include <algorithm>
#include <map>
#include <numeric>

namespace toporoot
{
namespace
{
// Rows of GF(2) vectors over the edges, kept reduced by their lowest set bit.
class EdgeSpace
{
public:
  explicit EdgeSpace(size_t edges)
    : Words((edges + 63) / 64)
  {
  }
  std::vector<uint64_t> row(const std::vector<int>& edges) const
  {
    std::vector<uint64_t> r(this->Words, 0);
    for (int e : edges)
      r[e / 64] ^= uint64_t(1) << (e % 64);
    return r;
  }
  /// Reduces `r` by the basis; adds it when independent. Returns whether it was.
  bool insert(std::vector<uint64_t> r)
  {
    for (size_t w = 0; w < this->Words; ++w)
      while (r[w])
      {
        const int bit = static_cast<int>(w * 64) + __builtin_ctzll(r[w]);
        const auto it = this->Pivot.find(bit);
        if (it == this->Pivot.end())
        {
          this->Pivot.emplace(bit, std::move(r));
          return true;
        }
        const std::vector<uint64_t>& b = it->second;
        for (size_t k = w; k < this->Words; ++k)
          r[k] ^= b[k];
      }
    return false;
  }

private:
  size_t Words;
  std::map<int, std::vector<uint64_t>> Pivot;
};
} // namespace

std::vector<std::vector<int>> independentVoxelCycles(
  const std::vector<std::array<int64_t, 3>>& voxels, Connectivity connectivity, int count)
{
  std::vector<std::vector<int>> cycles;
  const int n = static_cast<int>(voxels.size());
  if (count <= 0 || n < 3)
    return cycles;
  std::map<std::array<int64_t, 3>, int> indexOf;
  for (int i = 0; i < n; ++i)
    indexOf.emplace(voxels[i], i);
  auto find = [&](std::array<int64_t, 3> p) {
    const auto it = indexOf.find(p);
    return it == indexOf.end() ? -1 : it->second;
  };
  // Edges a < b, and each voxel's incident edges.
  std::vector<std::pair<int, int>> edges;
  std::map<std::pair<int, int>, int> edgeOf;
  std::vector<std::vector<std::pair<int, int>>> incident(n); // (neighbour, edge)
  const bool faces = connectivity == Connectivity::Six;
  for (int a = 0; a < n; ++a)
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
        {
          const int moved = (dx != 0) + (dy != 0) + (dz != 0);
          if (moved == 0 || (faces && moved > 1))
            continue;
          const int b = find({ voxels[a][0] + dx, voxels[a][1] + dy, voxels[a][2] + dz });
          if (b <= a)
            continue;
          const int e = static_cast<int>(edges.size());
          edges.push_back({ a, b });
          edgeOf.emplace(std::make_pair(a, b), e);
          incident[a].push_back({ b, e });
          incident[b].push_back({ a, e });
        }
  auto edge = [&](int a, int b) {
    const auto it = edgeOf.find({ std::min(a, b), std::max(a, b) });
    return it == edgeOf.end() ? -1 : it->second;
  };
  EdgeSpace space(edges.size());
  // Boundaries of the 2-cells span the trivial cycles.
  if (faces)
  {
    for (int a = 0; a < n; ++a)
      for (int axis1 = 0; axis1 < 3; ++axis1)
        for (int axis2 = axis1 + 1; axis2 < 3; ++axis2)
        {
          std::array<int64_t, 3> p1 = voxels[a], p2 = voxels[a], p3 = voxels[a];
          ++p1[axis1];
          ++p2[axis2];
          ++p3[axis1];
          ++p3[axis2];
          const int b = find(p1), c = find(p2), d = find(p3);
          if (b >= 0 && c >= 0 && d >= 0)
            space.insert(space.row({ edge(a, b), edge(a, c), edge(b, d), edge(c, d) }));
        }
  }
  else
  {
    for (const auto& [a, b] : edges)
      for (const auto& [c, e] : incident[b])
        if (c > b && edge(a, c) >= 0)
          space.insert(space.row({ edge(a, b), edge(b, c), edge(a, c) }));
  }
  // Breadth-first spanning forest.
  std::vector<int> parent(n, -1), parentEdge(n, -1), depth(n, -1);
  std::vector<uint8_t> treeEdge(edges.size(), 0);
  for (int root = 0; root < n; ++root)
  {
    if (depth[root] >= 0)
      continue;
    depth[root] = 0;
    std::vector<int> queue{ root };
    for (size_t q = 0; q < queue.size(); ++q)
      for (const auto& [w, e] : incident[queue[q]])
        if (depth[w] < 0)
        {
          depth[w] = depth[queue[q]] + 1;
          parent[w] = queue[q];
          parentEdge[w] = e;
          treeEdge[e] = 1;
          queue.push_back(w);
        }
  }
  // Fundamental cycles, shortest first.
  struct Fundamental
  {
    int length, edge;
  };
  std::vector<Fundamental> candidates;
  auto lca = [&](int u, int v) {
    while (u != v)
    {
      if (depth[u] >= depth[v])
        u = parent[u];
      else
        v = parent[v];
    }
    return u;
  };
  for (int e = 0; e < static_cast<int>(edges.size()); ++e)
    if (!treeEdge[e])
    {
      const auto [u, v] = edges[e];
      candidates.push_back({ depth[u] + depth[v] - 2 * depth[lca(u, v)] + 1, e });
    }
  std::stable_sort(candidates.begin(), candidates.end(),
    [](const Fundamental& a, const Fundamental& b) { return a.length < b.length; });
  for (const Fundamental& f : candidates)
  {
    const auto [u, v] = edges[f.edge];
    const int top = lca(u, v);
    std::vector<int> up, down, cycleEdges{ f.edge };
    for (int x = u; x != top; x = parent[x])
    {
      up.push_back(x);
      cycleEdges.push_back(parentEdge[x]);
    }
    for (int x = v; x != top; x = parent[x])
    {
      down.push_back(x);
      cycleEdges.push_back(parentEdge[x]);
    }
    if (!space.insert(space.row(cycleEdges)))
      continue;
    // u .. top .. v, and v is adjacent to u.
    up.push_back(top);
    up.insert(up.end(), down.rbegin(), down.rend());
    cycles.push_back(std::move(up));
    if (static_cast<int>(cycles.size()) == count)
      break;
  }
  return cycles;
}

} // namespace toporoot
