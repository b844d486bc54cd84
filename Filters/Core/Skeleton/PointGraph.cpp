#include "PointGraph.h"

#include "UnionFind.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <utility>

namespace toporoot
{

PointGraph::PointGraph(const RootSkeleton& s)
{
  std::vector<std::pair<int32_t, int32_t>> edges;
  for (const auto& line : s.polylines)
    for (size_t i = 1; i < line.size(); ++i)
      if (line[i - 1] != line[i])
      {
        edges.push_back({ line[i - 1], line[i] });
        edges.push_back({ line[i], line[i - 1] });
      }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  this->Offsets.assign(static_cast<size_t>(s.pointCount()) + 1, 0);
  for (const auto& e : edges)
    ++this->Offsets[e.first + 1];
  for (size_t p = 1; p < this->Offsets.size(); ++p)
    this->Offsets[p] += this->Offsets[p - 1];
  this->Neighbours.reserve(edges.size());
  this->Lengths.reserve(edges.size());
  for (const auto& [a, b] : edges)
  {
    this->Neighbours.push_back(b);
    this->Lengths.push_back(distance(s.points[a], s.points[b]));
  }
}

std::vector<int32_t> PointGraph::components(int32_t& count) const
{
  const int32_t n = this->pointCount();
  UnionFind uf(static_cast<size_t>(n));
  for (int32_t p = 0; p < n; ++p)
    this->forEachNeighbour(p, [&](int32_t q, double) { uf.unite(p, q); });
  std::vector<int64_t> size(n, 0);
  for (int32_t p = 0; p < n; ++p)
    if (this->degree(p) > 0)
      ++size[uf.find(p)];
  std::vector<int32_t> roots;
  for (int32_t p = 0; p < n; ++p)
    if (size[p] > 0)
      roots.push_back(p);
  std::stable_sort(roots.begin(), roots.end(), [&](int32_t a, int32_t b) { return size[a] > size[b]; });
  std::vector<int32_t> rank(n, -1);
  for (size_t k = 0; k < roots.size(); ++k)
    rank[roots[k]] = static_cast<int32_t>(k);
  std::vector<int32_t> out(n, -1);
  for (int32_t p = 0; p < n; ++p)
    if (this->degree(p) > 0)
      out[p] = rank[uf.find(p)];
  count = static_cast<int32_t>(roots.size());
  return out;
}

PointGraph::Topology PointGraph::topology() const
{
  Topology t;
  this->components(t.components);
  int64_t used = 0;
  for (int32_t p = 0; p < this->pointCount(); ++p)
    used += this->degree(p) > 0;
  t.cycles = this->edgeCount() - used + t.components;
  return t;
}

std::vector<double> PointGraph::distancesFrom(const std::vector<int32_t>& sources,
  const std::vector<uint8_t>& allowed, std::vector<int32_t>* previous) const
{
  const int32_t n = this->pointCount();
  std::vector<double> d(n, std::numeric_limits<double>::infinity());
  if (previous)
    previous->assign(n, -1);
  using Item = std::pair<double, int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int32_t s : sources)
    if (allowed.empty() || allowed[s])
    {
      d[s] = 0;
      queue.push({ 0.0, s });
    }
  while (!queue.empty())
  {
    const auto dp = queue.top().first; // plain names: the lambda below captures them
    const auto p = queue.top().second;
    queue.pop();
    if (dp > d[p])
      continue;
    this->forEachNeighbour(p, [&](int32_t q, double length) {
      if (!allowed.empty() && !allowed[q])
        return;
      if (dp + length < d[q])
      {
        d[q] = dp + length;
        if (previous)
          (*previous)[q] = p;
        queue.push({ d[q], q });
      }
    });
  }
  return d;
}

} // namespace toporoot
