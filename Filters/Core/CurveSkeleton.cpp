#include "CurveSkeleton.h"

#include "BettiNumbers.h"
#include "DistanceTransform.h"
#include "TopologyPreservingFront.h"
#include "UnionFind.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace toporoot
{
namespace
{
struct Coordinates
{
  int64_t x, y, z;
};
Coordinates coordinatesOf(int64_t i, const GridDims& d)
{
  return { i % d.nx, (i / d.nx) % d.ny, i / (d.nx * d.ny) };
}

// ---------------------------------------------------------------------------
// The graph while it is being pruned.
struct Sample
{
  std::array<double, 3> position;
  float radius;
};

struct Node
{
  Sample sample;
  bool junction = false;
  std::vector<int> branches; // incident branch ids (a loop appears twice)
  bool alive = true;         // false once pruned away or merged into a branch
};

struct Branch
{
  int a = -1, b = -1;
  std::vector<Sample> interior; // from a to b, node samples excluded
  bool alive = true;
};

double distance(const std::array<double, 3>& p, const std::array<double, 3>& q)
{
  return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
    (p[2] - q[2]) * (p[2] - q[2]));
}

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

class SkeletonGraph
{
public:
  std::vector<Node> nodes;
  std::vector<Branch> branches;

  int degree(int n) const { return static_cast<int>(this->nodes[n].branches.size()); }

  void detach(int branch)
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

  // A junction left with two branches (not a loop on itself) is no junction:
  // the two become one branch through it.
  void mergeThrough(int n)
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
};

// Builds the graph of a thinned voxel set.
SkeletonGraph buildGraph(const std::vector<uint8_t>& skeleton, const std::vector<float>& distance2,
  const GridDims& d, const double spacing[3], const double origin[3], Connectivity connectivity)
{
  std::vector<int64_t> voxels;
  for (int64_t i = 0; i < d.voxelCount(); ++i)
    if (skeleton[i])
      voxels.push_back(i);
  std::unordered_map<int64_t, int> local;
  local.reserve(voxels.size() * 2);
  for (size_t k = 0; k < voxels.size(); ++k)
    local[voxels[k]] = static_cast<int>(k);
  const int count = static_cast<int>(voxels.size());
  std::vector<std::vector<int>> neighbours(count);
  for (int k = 0; k < count; ++k)
  {
    const Coordinates c = coordinatesOf(voxels[k], d);
    d.forEachNeighbour(c.x, c.y, c.z, connectivity, [&](int64_t j) {
      if (skeleton[j])
        neighbours[k].push_back(local.at(j));
    });
  }
  auto sampleOf = [&](int k) {
    const Coordinates c = coordinatesOf(voxels[k], d);
    return Sample{ { origin[0] + c.x * spacing[0], origin[1] + c.y * spacing[1],
                     origin[2] + c.z * spacing[2] },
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
      const Coordinates c = coordinatesOf(voxels[k], d);
      const int64_t cc[3] = { c.x, c.y, c.z };
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = std::min(lo[a], cc[a]);
        hi[a] = std::max(hi[a], cc[a]);
      }
    }
    const GridDims box{ hi[0] - lo[0] + 1, hi[1] - lo[1] + 1, hi[2] - lo[2] + 1 };
    std::vector<uint8_t> crop(static_cast<size_t>(box.voxelCount()), 0);
    for (int k : members)
    {
      const Coordinates c = coordinatesOf(voxels[k], d);
      crop[box.index(c.x - lo[0], c.y - lo[1], c.z - lo[2])] = 1;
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
  // Walks from node voxel `start` into neighbour `first` along degree-2
  // voxels until it reaches a node voxel (a chain next to a node is a path).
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
  for (size_t n = 0; n < clusterLoops.size(); ++n)
    for (int64_t loop = 0; loop < clusterLoops[n]; ++loop)
    {
      std::vector<Sample> interior;
      for (int k : clusterMembers[n])
        interior.push_back(sampleOf(k));
      addBranch(static_cast<int>(n), static_cast<int>(n), std::move(interior));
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

void prune(SkeletonGraph& g, const SkeletonParameters& p, double voxelSize, int64_t& pruned)
{
  const double floor = std::max(p.minimumLength, p.noiseVoxels * voxelSize);
  for (bool changed = true; changed;)
  {
    changed = false;
    struct Candidate
    {
      double score;
      int branch;
      int junction;
    };
    std::vector<Candidate> candidates;
    for (size_t id = 0; id < g.branches.size(); ++id)
    {
      const Branch& b = g.branches[id];
      if (!b.alive || b.a == b.b)
        continue;
      const int da = g.degree(b.a), db = g.degree(b.b);
      if ((da == 1) == (db == 1))
        continue; // not an end branch (both ends free, or none)
      const int junction = da == 1 ? b.b : b.a;
      if (g.degree(junction) < 3)
        continue;
      // How far the branch's balls reach beyond the junction's ball: about
      // the bump height for a spur grown from surface noise, about the
      // length for a real branch.
      const Sample& centre = g.nodes[junction].sample;
      double reach = g.nodes[b.a == junction ? b.b : b.a].sample.radius +
        distance(g.nodes[b.a == junction ? b.b : b.a].sample.position, centre.position);
      for (const Sample& sample : b.interior)
        reach = std::max(reach, sample.radius + distance(sample.position, centre.position));
      const double protrusion = reach - centre.radius;
      const double limit = std::max(floor, p.pruneRatio * centre.radius);
      if (protrusion < limit)
        candidates.push_back({ protrusion / std::max(limit, 1e-12), static_cast<int>(id), junction });
    }
    std::stable_sort(candidates.begin(), candidates.end(),
      [](const Candidate& a, const Candidate& b) { return a.score < b.score; });
    std::vector<int> touched;
    for (const Candidate& c : candidates)
    {
      if (!g.branches[c.branch].alive || g.degree(c.junction) < 3)
        continue;
      const Branch& b = g.branches[c.branch];
      g.nodes[b.a == c.junction ? b.b : b.a].alive = false; // the end goes with it
      g.detach(c.branch);
      ++pruned;
      changed = true;
      touched.push_back(c.junction);
    }
    for (int n : touched)
      g.mergeThrough(n);
  }
}

void smooth(std::vector<Sample>& line, const Sample& a, const Sample& b, int iterations)
{
  const size_t n = line.size();
  if (n == 0)
    return;
  std::vector<std::array<double, 3>> next(n);
  for (int it = 0; it < iterations; ++it)
  {
    for (size_t i = 0; i < n; ++i)
    {
      const auto& left = i == 0 ? a.position : line[i - 1].position;
      const auto& right = i + 1 == n ? b.position : line[i + 1].position;
      for (int k = 0; k < 3; ++k)
        next[i][k] = 0.25 * left[k] + 0.5 * line[i].position[k] + 0.25 * right[k];
    }
    for (size_t i = 0; i < n; ++i)
      line[i].position = next[i];
  }
}
} // namespace

void thinToCurves(std::vector<uint8_t>& mask, const std::vector<float>& distance2,
  const GridDims& d, Connectivity connectivity, const ProgressRange& progress)
{
  // Distance-ordered deletion of simple points is a shrinking front keyed by
  // the distance; curve ends (and isolated voxels) are held back, and left to
  // the pruning to judge.
  propagateFront(mask, nullptr, distance2.data(), d, connectivity, FrontDirection::Shrink, progress,
    [&](int64_t i) {
      const Coordinates c = coordinatesOf(i, d);
      int neighbours = 0;
      d.forEachNeighbour(c.x, c.y, c.z, connectivity, [&](int64_t j) { neighbours += mask[j] != 0; });
      return neighbours <= 1;
    });
}

Skeleton computeCurveSkeleton(const uint8_t* input, const GridDims& d, const double spacing[3],
  const double origin[3], const SkeletonParameters& p, ProgressSink* sink)
{
  const ProgressRange progress(sink, 0.0, 1.0);
  std::vector<uint8_t> mask(input, input + d.voxelCount());
  for (uint8_t& v : mask)
    v = v != 0;
  if (std::find(mask.begin(), mask.end(), uint8_t(1)) == mask.end())
    throw std::invalid_argument("the mask is empty: there is no shape to skeletonise");
  if (!(p.pruneRatio >= 0) || !(p.minimumLength >= 0) || !(p.noiseVoxels >= 0) ||
    p.smoothingIterations < 0)
    throw std::invalid_argument(
      "pruning ratio, minimum length, noise length and smoothing must not be negative");

  const std::vector<float> distance2 = squaredDistanceTransform(mask.data(), d, spacing, false, true);
  progress.update(0.15);
  thinToCurves(mask, distance2, d, p.connectivity, progress.sub(0.15, 0.85));

  // Radius: distance to the nearest background voxel centre. Measured on
  // digitised cylinders of radius 1.5 to 12 with random axis offsets it is
  // 0.2 voxel below the true radius on average (the skeleton voxel sits up to
  // half a voxel off the axis), closer than any fixed correction.
  Skeleton s;
  s.skeletonVoxels = std::count(mask.begin(), mask.end(), uint8_t(1));
  SkeletonGraph g = buildGraph(mask, distance2, d, spacing, origin, p.connectivity);
  progress.update(0.9);
  // Junction clusters of two branches (artefacts of the voxel graph) merge first.
  for (size_t n = 0; n < g.nodes.size(); ++n)
    if (g.nodes[n].alive && g.nodes[n].junction && g.degree(static_cast<int>(n)) == 2)
      g.mergeThrough(static_cast<int>(n));
  prune(g, p, (spacing[0] + spacing[1] + spacing[2]) / 3.0, s.prunedBranches);

  // Export: node points first (as they are used), then interiors.
  std::vector<int32_t> pointOfNode(g.nodes.size(), -1);
  auto nodePoint = [&](int n) {
    if (pointOfNode[n] < 0)
    {
      pointOfNode[n] = static_cast<int32_t>(s.points.size());
      s.points.push_back(g.nodes[n].sample.position);
      s.radius.push_back(g.nodes[n].sample.radius);
      const int degree = g.degree(n);
      s.type.push_back(degree <= 1 ? SkeletonPointType::End : SkeletonPointType::Junction);
      if (degree <= 1)
        ++s.ends;
      else
        ++s.junctions;
    }
    return pointOfNode[n];
  };
  UnionFind components(g.nodes.size());
  int64_t edges = 0;
  for (Branch& b : g.branches)
  {
    if (!b.alive)
      continue;
    smooth(b.interior, g.nodes[b.a].sample, g.nodes[b.b].sample, p.smoothingIterations);
    std::vector<int32_t> ids;
    ids.push_back(nodePoint(b.a));
    for (const Sample& sample : b.interior)
    {
      ids.push_back(static_cast<int32_t>(s.points.size()));
      s.points.push_back(sample.position);
      s.radius.push_back(sample.radius);
      s.type.push_back(SkeletonPointType::Branch);
    }
    ids.push_back(nodePoint(b.b));
    s.branchLength.push_back(lengthOf(b, g.nodes));
    s.totalLength += s.branchLength.back();
    s.branches.push_back(std::move(ids));
    components.unite(b.a, b.b);
    ++edges;
  }
  int64_t nodesUsed = 0;
  for (size_t n = 0; n < g.nodes.size(); ++n)
  {
    if (!g.nodes[n].alive)
      continue;
    if (g.degree(static_cast<int>(n)) == 0)
      s.isolatedPoints.push_back(nodePoint(static_cast<int>(n)));
    ++nodesUsed;
    if (components.find(static_cast<int32_t>(n)) == static_cast<int32_t>(n))
      ++s.components;
  }
  s.cycles = edges - nodesUsed + s.components;
  progress.update(1.0);
  return s;
}

} // namespace toporoot
