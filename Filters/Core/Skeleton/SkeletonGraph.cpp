#include "SkeletonGraph.h"

#include "BettiNumbers.h"
#include "UnionFind.h"
#include "VoxelCycles.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace toporoot
{
namespace skeleton
{

double lengthOf(const Branch& b, const std::vector<Node>& nodes)
{
  double length = 0;
  const std::array<double, 3>* previous = &nodes[b.a].sample.position;
  for (const Sample& s : b.interior)
  {
    length += distance(*previous, s.position);
    previous = &s.position;
  }
  return length + distance(*previous, nodes[b.b].sample.position);
}

void SkeletonGraph::detach(int branch)
{
  Branch& b = this->branches[branch];
  b.alive = false;
  for (int n : { b.a, b.b })
  {
    auto& list = this->nodes[n].branches;
    const auto it = std::find(list.begin(), list.end(), branch);
    if (it != list.end())
      list.erase(it);
  }
}

void SkeletonGraph::mergeThrough(int n)
{
  Node& node = this->nodes[n];
  if (node.branches.size() != 2 || node.branches[0] == node.branches[1])
    return;
  const int first = node.branches[0], second = node.branches[1];
  Branch& p = this->branches[first];
  Branch& q = this->branches[second];
  // Orient p to end at n and q to start at n.
  if (p.a == n && p.b != n)
  {
    std::swap(p.a, p.b);
    std::reverse(p.interior.begin(), p.interior.end());
  }
  if (q.b == n && q.a != n)
  {
    std::swap(q.a, q.b);
    std::reverse(q.interior.begin(), q.interior.end());
  }
  Branch merged;
  merged.a = p.a;
  merged.b = q.b;
  merged.interior = p.interior;
  merged.interior.push_back(node.sample);
  merged.interior.insert(merged.interior.end(), q.interior.begin(), q.interior.end());
  this->detach(first);
  this->detach(second);
  const int id = static_cast<int>(this->branches.size());
  this->branches.push_back(std::move(merged));
  this->nodes[this->branches[id].a].branches.push_back(id);
  this->nodes[this->branches[id].b].branches.push_back(id);
  node.junction = false;
  node.alive = false; // now a point inside the merged branch
}

// Builds the graph of a thinned voxel set.
SkeletonGraph buildSkeletonGraph(const VoxelBits& skeleton,
  const MaskedValues& distance2, const GridDims& d, const double spacing[3],
  const double origin[3], Connectivity connectivity)
{
  std::vector<int64_t> voxels;
  skeleton.forEachSet([&](int64_t i) { voxels.push_back(i); });
  std::unordered_map<int64_t, int> local;
  local.reserve(voxels.size() * 2);
  for (size_t k = 0; k < voxels.size(); ++k)
    local[voxels[k]] = static_cast<int>(k);
  const int count = static_cast<int>(voxels.size());
  std::vector<std::vector<int>> neighbours(count);
  for (int k = 0; k < count; ++k)
  {
    d.forEachNeighbourOf(voxels[k], connectivity, [&](int64_t j) {
      if (skeleton.test(j))
        neighbours[k].push_back(local.at(j));
    });
  }
  auto sampleOf = [&](int k) {
    const std::array<int64_t, 3> c = d.coordinates(voxels[k]);
    return Sample{ { origin[0] + c[0] * spacing[0], origin[1] + c[1] * spacing[1],
                     origin[2] + c[2] * spacing[2] },
      std::sqrt(distance2[voxels[k]]) };
  };

  // Junction voxels (degree >= 3) in adjacent clusters form one junction.
  UnionFind clusters(static_cast<size_t>(count));
  for (int k = 0; k < count; ++k)
    if (neighbours[k].size() >= 3)
      for (int j : neighbours[k])
        if (neighbours[j].size() >= 3)
          clusters.unite(k, j);
  SkeletonGraph g;
  std::vector<int> nodeOf(count, -1);
  std::unordered_map<int, int> clusterNode;
  for (int k = 0; k < count; ++k)
  {
    const size_t degree = neighbours[k].size();
    if (degree == 2)
      continue;
    if (degree >= 3)
    {
      const int root = clusters.find(k);
      auto it = clusterNode.find(root);
      if (it == clusterNode.end())
      {
        it = clusterNode.emplace(root, static_cast<int>(g.nodes.size())).first;
        g.nodes.push_back({});
        g.nodes.back().junction = true;
        g.nodes.back().sample = { { 0, 0, 0 }, 0.f };
      }
      nodeOf[k] = it->second;
    }
    else
    {
      nodeOf[k] = static_cast<int>(g.nodes.size());
      g.nodes.push_back({ sampleOf(k), false, {}, true });
    }
  }
  // Junction position: centroid of the cluster; radius: the largest.
  {
    std::vector<int> members(g.nodes.size(), 0);
    for (int k = 0; k < count; ++k)
    {
      const int n = nodeOf[k];
      if (n < 0 || !g.nodes[n].junction)
        continue;
      const Sample s = sampleOf(k);
      for (int a = 0; a < 3; ++a)
        g.nodes[n].sample.position[a] += s.position[a];
      g.nodes[n].sample.radius = std::max(g.nodes[n].sample.radius, s.radius);
      ++members[n];
    }
    for (size_t n = 0; n < g.nodes.size(); ++n)
      if (g.nodes[n].junction)
        for (int a = 0; a < 3; ++a)
          g.nodes[n].sample.position[a] /= members[n];
  }

  // A cluster may itself hold loops (a small ring of junction voxels); they
  // survive the collapse as loops of the junction through its voxels.
  std::vector<std::vector<int>> clusterMembers(g.nodes.size());
  for (int k = 0; k < count; ++k)
    if (nodeOf[k] >= 0 && g.nodes[nodeOf[k]].junction)
      clusterMembers[nodeOf[k]].push_back(k);
  std::vector<int64_t> clusterLoops(g.nodes.size(), 0);
  for (size_t n = 0; n < g.nodes.size(); ++n)
  {
    const auto& members = clusterMembers[n];
    if (members.size() < 4)
      continue; // fewer than four voxels cannot surround a hole
    int64_t lo[3] = { d.nx, d.ny, d.nz }, hi[3] = { -1, -1, -1 };
    for (int k : members)
    {
      const std::array<int64_t, 3> c = d.coordinates(voxels[k]);
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = std::min(lo[a], c[a]);
        hi[a] = std::max(hi[a], c[a]);
      }
    }
    const GridDims box{ hi[0] - lo[0] + 1, hi[1] - lo[1] + 1, hi[2] - lo[2] + 1 };
    std::vector<uint8_t> crop(static_cast<size_t>(box.voxelCount()), 0);
    for (int k : members)
    {
      const std::array<int64_t, 3> c = d.coordinates(voxels[k]);
      crop[box.index(c[0] - lo[0], c[1] - lo[1], c[2] - lo[2])] = 1;
    }
    clusterLoops[n] = computeBettiNumbers(crop.data(), box, connectivity).b1;
  }

  auto addBranch = [&](int a, int b, std::vector<Sample> interior) {
    const int id = static_cast<int>(g.branches.size());
    Branch branch;
    branch.a = a;
    branch.b = b;
    branch.interior = std::move(interior);
    g.branches.push_back(std::move(branch));
    g.nodes[a].branches.push_back(id);
    g.nodes[b].branches.push_back(id);
  };
  std::vector<uint8_t> visited(count, 0);
  // The shortest path of cluster voxels from `from` to `to` (both in the
  // cluster), both included, breadth first over the cluster's voxels.
  std::vector<int> queueMark(count, -1);
  std::vector<int> cameFrom(count, -1);
  auto pathInCluster = [&](int from, int to) {
    std::vector<int> queue{ from };
    queueMark[from] = from;
    cameFrom[from] = -1;
    for (size_t q = 0; q < queue.size() && queueMark[to] != from; ++q)
      for (int w : neighbours[queue[q]])
        if (queueMark[w] != from && nodeOf[w] == nodeOf[from])
        {
          queueMark[w] = from;
          cameFrom[w] = queue[q];
          queue.push_back(w);
        }
    std::vector<int> path;
    for (int x = to; x >= 0; x = cameFrom[x])
      path.push_back(x);
    std::reverse(path.begin(), path.end());
    for (int x : queue)
      queueMark[x] = -1;
    return path;
  };
  // Walks from node voxel `start` into neighbour `first` along degree-2
  // voxels until it reaches a node voxel (a chain next to a node is a path).
  // A walk that comes back to its cluster at another voxel closes its ring
  // along the cluster, so the loop's polyline goes around the hole.
  auto walk = [&](int start, int first) {
    std::vector<Sample> interior;
    int previous = start, current = first;
    while (nodeOf[current] < 0)
    {
      visited[current] = 1;
      interior.push_back(sampleOf(current));
      const auto& n = neighbours[current];
      const int next = n[0] == previous ? n[1] : n[0];
      previous = current;
      current = next;
    }
    if (nodeOf[current] == nodeOf[start] && current != start)
      for (int k : pathInCluster(current, start))
        interior.push_back(sampleOf(k));
    addBranch(nodeOf[start], nodeOf[current], std::move(interior));
  };
  for (int k = 0; k < count; ++k)
  {
    if (nodeOf[k] < 0)
      continue;
    for (int j : neighbours[k])
    {
      if (nodeOf[j] >= 0)
      {
        // Two node voxels side by side: a branch without interior, once,
        // unless they are the same junction.
        if (nodeOf[j] != nodeOf[k] && k < j)
          addBranch(nodeOf[k], nodeOf[j], {});
        continue;
      }
      if (!visited[j])
        walk(k, j);
    }
  }
  // Holes inside a cluster: loops around them, in ring order.
  for (size_t n = 0; n < clusterLoops.size(); ++n)
  {
    if (clusterLoops[n] == 0)
      continue;
    std::vector<std::array<int64_t, 3>> positions;
    for (int k : clusterMembers[n])
      positions.push_back(d.coordinates(voxels[k]));
    const auto cycles =
      independentVoxelCycles(positions, connectivity, static_cast<int>(clusterLoops[n]));
    if (static_cast<int64_t>(cycles.size()) != clusterLoops[n])
      throw std::logic_error("a junction cluster with " + std::to_string(clusterLoops[n]) +
        " holes yielded " + std::to_string(cycles.size()) + " independent cycles");
    for (const auto& cycle : cycles)
    {
      std::vector<Sample> interior;
      for (int i : cycle)
        interior.push_back(sampleOf(clusterMembers[n][i]));
      addBranch(static_cast<int>(n), static_cast<int>(n), std::move(interior));
    }
  }
  // Cycles made only of degree-2 voxels: anchor a junction-like node.
  for (int k = 0; k < count; ++k)
  {
    if (nodeOf[k] >= 0 || visited[k])
      continue;
    visited[k] = 1;
    nodeOf[k] = static_cast<int>(g.nodes.size());
    g.nodes.push_back({ sampleOf(k), true, {}, true });
    walk(k, neighbours[k][0]); // around the ring, back to the anchor
  }
  return g;
}

} // namespace skeleton
} // namespace toporoot
