#include "CurveSkeleton.h"

#include "DistanceTransform.h"
#include "SkeletonGraph.h"
#include "SkeletonTips.h"
#include "VoxelBits.h"
#include "SimplePoint.h"
#include "UnionFind.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>

namespace toporoot
{
namespace
{
using skeleton::Branch;
using skeleton::Sample;
using skeleton::SkeletonGraph;

void prune(SkeletonGraph& g, const SkeletonParameters& p, double voxelSize, int64_t& pruned)
{
  const double floor = std::max(p.minimumLength, p.noiseVoxels * std::max(voxelSize, p.resolution));
  // Bumps are thin next to the thickest part (the stem): the aspect rule
  // spares branches at least half as thick, such as the stem's own free end.
  double thickest = 0;
  for (const skeleton::Node& n : g.nodes)
    thickest = std::max(thickest, static_cast<double>(n.sample.radius));
  for (const Branch& b : g.branches)
    for (const Sample& sample : b.interior)
      thickest = std::max(thickest, static_cast<double>(sample.radius));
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
      // The branch's own thickness is the largest radius of its part outside
      // the junction's ball: inside it the samples measure the parent (a
      // nodal root's first centimetre runs through the stem), and how much of
      // the branch lies inside depends on where the voxel graph put the
      // junction; the largest, not the mean, because a bump tapers to its tip.
      const Sample& end = g.nodes[b.a == junction ? b.b : b.a].sample;
      double branchRadius = end.radius;
      for (const Sample& sample : b.interior)
      {
        const double d = distance(sample.position, centre.position);
        reach = std::max(reach, sample.radius + d);
        if (d > centre.radius)
          branchRadius = std::max(branchRadius, static_cast<double>(sample.radius));
      }
      const double protrusion = reach - centre.radius;
      // A branch at least half as thick as the thickest point is the stem's
      // own end (below its lowest whorl, above its top one), which the ratio
      // to its junction's radius would take for a spur: only the floor holds.
      const bool stemThick = branchRadius >= 0.5 * thickest;
      const double aspectLimit =
        stemThick ? 0.0 : p.minimumAspectRatio * std::max(branchRadius, p.resolution);
      const double limit = std::max({ floor, stemThick ? 0.0 : p.pruneRatio * centre.radius, aspectLimit });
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

namespace
{
// Distance-ordered thinning with directional passes for equal distances.
//
// Boundary voxels are deleted in order of increasing distance, only when
// they are simple points and not curve ends (at most one neighbour). Voxels
// of equal distance are taken together, in rounds of six passes (+x, -x,
// +y, -y, +z, -z), each pass deleting only the voxels whose neighbour on
// its side was background when the pass began and none of whose neighbours
// went earlier in the pass. Deleted one by one in index order instead, a
// plateau of equal distances is eaten in that order: a root two voxels
// thick (all its voxels one voxel from the background) lost up to 22
// voxels at its tip, and its skeleton hooked sideways, depending on the
// root's direction. By passes, such a tip loses a few voxels while the root
// thins to one voxel.
template <typename Key>
void thin(VoxelBits& mask, const Key& distance2, const GridDims& d, Connectivity connectivity,
  const ProgressRange& progress)
{
  const int64_t n = d.voxelCount();
  VoxelBits queued(n);
  // Voxels next to one deleted in the current pass wait for the next pass:
  // a pass then deletes no two neighbours, as a parallel step would, and
  // cannot run along a row it opens up.
  VoxelBits frozen(n);
  // Pending voxels by key, smallest first.
  std::map<float, std::vector<int64_t>> pending;
  auto enqueue = [&](int64_t i) {
    queued.set(i, true);
    pending[distance2[i]].push_back(i);
  };
  double shape = 0; // voxels at the start: progress is the share deleted
  mask.forEachSet([&](int64_t i) {
    shape += 1;
    const std::array<int64_t, 3> c = d.coordinates(i);
    bool touches = d.onBorder(c[0], c[1], c[2]);
    d.forEachNeighbour26(c[0], c[1], c[2], [&](int64_t j) { touches = touches || !mask.test(j); });
    if (touches)
      enqueue(i);
  });
  auto isEnd = [&](int64_t i) {
    int neighbours = 0;
    d.forEachNeighbourOf(i, connectivity, [&](int64_t j) { neighbours += mask.test(j); });
    return neighbours <= 1;
  };
  // Background (or outside the grid) on side `side` (0..5: +x, -x, +y, -y, +z, -z) of voxel i.
  auto openOn = [&](int64_t i, int side) {
    std::array<int64_t, 3> c = d.coordinates(i);
    c[side / 2] += side % 2 == 0 ? 1 : -1;
    return !d.contains(c[0], c[1], c[2]) || !mask.test(d.index(c[0], c[1], c[2]));
  };
  double levels = 0, deleted = 0;
  while (!pending.empty())
  {
    const float key = pending.begin()->first;
    std::vector<int64_t> batch = std::move(pending.begin()->second);
    pending.erase(pending.begin());
    for (bool changed = true; changed;)
    {
      changed = false;
      std::sort(batch.begin(), batch.end());
      batch.erase(std::unique(batch.begin(), batch.end()), batch.end());
      for (int side = 0; side < 6; ++side)
      {
        std::vector<int64_t> open;
        for (int64_t i : batch)
          if (mask.test(i) && openOn(i, side))
            open.push_back(i);
        std::vector<int64_t> touched;
        for (int64_t i : open)
        {
          const std::array<int64_t, 3> c = d.coordinates(i);
          if (!mask.test(i) || frozen.test(i) || isEnd(i) ||
            !isSimplePoint(neighbourhoodCode(mask, d, c[0], c[1], c[2]), connectivity))
            continue;
          mask.set(i, false);
          deleted += 1;
          changed = true;
          d.forEachNeighbour26(c[0], c[1], c[2], [&](int64_t j) {
            if (!mask.test(j))
              return;
            if (!frozen.test(j))
            {
              frozen.set(j, true);
              touched.push_back(j);
            }
            if (queued.test(j))
              return;
            queued.set(j, true);
            if (distance2[j] <= key)
              batch.push_back(j); // this level's next round
            else
              pending[distance2[j]].push_back(j);
          });
        }
        for (int64_t j : touched)
          frozen.set(j, false);
      }
      std::vector<int64_t> left;
      for (int64_t i : batch)
        if (mask.test(i))
          left.push_back(i);
      batch = std::move(left);
    }
    // What is left of this level waits for a neighbour to change.
    for (int64_t i : batch)
      queued.set(i, false);
    levels += 1;
    // Often enough that an abort lands within a few levels of thinning.
    if (std::fmod(levels, 8.0) == 0)
      progress.update(std::min(0.99, deleted / std::max(1.0, shape)));
  }
  progress.update(1.0);
}
} // namespace

namespace
{
template <typename Key>
void thinBytes(std::vector<uint8_t>& mask, const Key& distance2, const GridDims& d, Connectivity connectivity,
  const ProgressRange& progress)
{
  VoxelBits bits = VoxelBits::of(mask);
  thin(bits, distance2, d, connectivity, progress);
  for (size_t i = 0; i < mask.size(); ++i)
    if (mask[i] && !bits.test(static_cast<int64_t>(i)))
      mask[i] = 0; // deleted; what is left keeps its value
}
} // namespace

void thinToCurves(std::vector<uint8_t>& mask, ScalarField distance2, const GridDims& d,
  Connectivity connectivity, const ProgressRange& progress)
{
  thinBytes(mask, distance2, d, connectivity, progress);
}

void thinToCurves(std::vector<uint8_t>& mask, const MaskedValues& distance2, const GridDims& d,
  Connectivity connectivity, const ProgressRange& progress)
{
  thinBytes(mask, distance2, d, connectivity, progress);
}

void thinToCurves(VoxelBits& mask, const MaskedValues& distance2, const GridDims& d,
  Connectivity connectivity, const ProgressRange& progress)
{
  thin(mask, distance2, d, connectivity, progress);
}

Skeleton computeCurveSkeleton(std::vector<uint8_t>&& shape, const GridDims& d, const double spacing[3],
  const double origin[3], const SkeletonParameters& p, ProgressSink* sink)
{
  if (shape.size() != static_cast<size_t>(d.voxelCount()))
    throw std::invalid_argument("the mask must cover the grid");
  const std::vector<uint8_t> mask = std::move(shape); // freed on return
  return computeCurveSkeleton(mask.data(), d, spacing, origin, p, sink);
}

Skeleton computeCurveSkeleton(const uint8_t* input, const GridDims& d, const double spacing[3],
  const double origin[3], const SkeletonParameters& p, ProgressSink* sink)
{
  const ProgressRange progress(sink, 0.0, 1.0);
  if (!(p.pruneRatio >= 0) || !(p.minimumLength >= 0) || !(p.noiseVoxels >= 0) || !(p.minimumAspectRatio >= 0) ||
    !(p.resolution >= 0) || !std::isfinite(p.resolution) || p.smoothingIterations < 0)
    throw std::invalid_argument(
      "pruning ratio, minimum length, noise length, resolution and smoothing must not be negative "
      "(and the resolution finite)");
  // The shape is read where it is and thinned in bits: no byte copy of the grid.
  VoxelBits mask = VoxelBits::of(input, d.voxelCount());
  if (!mask.any())
    throw std::invalid_argument("the mask is empty: there is no shape to skeletonise");

  // On the shape's voxels only: a quarter of a byte per grid voxel, not 4.
  const MaskedValues distance2 = squaredDistanceInside(input, d, spacing, true);
  progress.update(0.15);
  thinToCurves(mask, distance2, d, p.connectivity, progress.sub(0.15, 0.85));

  // Radius: distance to the nearest background voxel centre. Measured on
  // digitised cylinders of radius 1.5 to 12 with random axis offsets it is
  // 0.2 voxel below the true radius on average (the skeleton voxel sits up to
  // half a voxel off the axis), closer than any fixed correction.
  Skeleton s;
  s.skeletonVoxels = mask.count();
  SkeletonGraph g = skeleton::buildSkeletonGraph(mask, distance2, d, spacing, origin, p.connectivity);
  progress.update(0.9);
  // Junction clusters of two branches (artefacts of the voxel graph) merge first.
  for (size_t n = 0; n < g.nodes.size(); ++n)
    if (g.nodes[n].alive && g.nodes[n].junction && g.degree(static_cast<int>(n)) == 2)
      g.mergeThrough(static_cast<int>(n));
  // Tips the thinning ate into come back out first, so that the pruning
  // sees how far each branch really reaches.
  s.tipsExtended = skeleton::extendTips(g, distance2, d, spacing, origin);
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
    s.branchLength.push_back(skeleton::lengthOf(b, g.nodes));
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
