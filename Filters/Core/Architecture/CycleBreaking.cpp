#include "CycleBreaking.h"

#include "PointGraph.h"
#include "RootCrossings.h"
#include "SkeletonBranches.h"
#include "SkeletonStretch.h"
#include "UnionFind.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace toporoot
{
namespace
{
struct Arc
{
  int32_t junction;  // point id
  int32_t branch;    // index
  bool atFront;      // which end of the branch
  Point3 tangent;    // unit, along the branch towards the junction
  double weight = 0;
  bool forced = false; // on the stem path
};

// Unit direction, along the branch, into its end (front or back): from the
// point about `reach` away along the branch to the end point.
Point3 tangentInto(const RootSkeleton& s, const std::vector<int32_t>& branch, bool front, double reach)
{
  const int32_t end = front ? branch.front() : branch.back();
  int32_t from = end;
  double along = 0;
  for (size_t k = 1; k < branch.size(); ++k)
  {
    const int32_t a = front ? branch[k - 1] : branch[branch.size() - k];
    const int32_t b = front ? branch[k] : branch[branch.size() - 1 - k];
    along += distance(s.points[a], s.points[b]);
    from = b;
    if (along >= reach)
      break;
  }
  return unit(subtract(s.points[end], s.points[from]));
}

} // namespace

CycleBreakingResult breakCycles(const RootSkeleton& s, const CycleBreakingParameters& p)
{
  validateSkeleton(s);
  if (!(p.lambda >= 0) || !std::isfinite(p.lambda))
    throw std::invalid_argument("lambda (the weight of the distance to the stem) must be a number >= 0");
  if (!(p.resolution >= 0) || !std::isfinite(p.resolution))
    throw std::invalid_argument("the resolution must be a finite length >= 0 (0: radii as measured)");
  CycleBreakingResult r;
  const int32_t n = s.pointCount();
  const PointGraph g(s);
  int32_t count = 0;
  const std::vector<int32_t> component = g.components(count);
  r.components = count;
  // The longest component.
  std::vector<double> length(count, 0);
  for (int32_t a = 0; a < n; ++a)
    g.forEachNeighbour(a, [&](int32_t b, double l) {
      if (a < b)
        length[component[a]] += l;
    });
  const int32_t kept = static_cast<int32_t>(std::max_element(length.begin(), length.end()) - length.begin());
  std::vector<uint8_t> inKept(n, 0);
  int64_t keptPoints = 0, keptEdges = 0;
  for (int32_t a = 0; a < n; ++a)
    if (component[a] == kept)
    {
      inKept[a] = 1;
      ++keptPoints;
      keptEdges += g.degree(a);
    }
  keptEdges /= 2;
  r.lengthKept = length[kept];
  r.lengthDropped = std::accumulate(length.begin(), length.end(), 0.0) - length[kept];
  r.componentsDropped = count - 1;
  r.cyclesBefore = keptEdges - keptPoints + 1;

  if (!p.taproot)
    r.stem = detectStems(s, g, inKept, p.stem);

  // Crossings first: one root of each passes over the other (not in the
  // stem region, where the nodal roots' bases meet). Then the rest works on
  // that skeleton, whose points are the input's and the crossings' copies.
  std::vector<uint8_t> stemRegion(n, 0);
  for (int32_t q = 0; q < n && !r.stem.stemOf.empty(); ++q)
    stemRegion[q] = r.stem.stemOf[q] >= 0;
  CrossingResult crossed;
  if (p.passOverCrossings)
    crossed = passOverCrossings(s, inKept, stemRegion, p.crossings);
  else
  {
    crossed.skeleton.points = s.points;
    crossed.skeleton.radius = s.radius;
    crossed.skeleton.polylines = splitIntoBranches(g, inKept);
    crossed.sourcePoint.resize(n);
    std::iota(crossed.sourcePoint.begin(), crossed.sourcePoint.end(), 0);
  }
  r.crossingsPassedOver = crossed.crossings;
  const RootSkeleton& w = crossed.skeleton;
  const int32_t m = w.pointCount();
  const PointGraph wg(w);
  const std::vector<uint8_t> all;
  const std::vector<std::vector<int32_t>> branches = splitIntoBranches(wg, all);
  r.branches = static_cast<int64_t>(branches.size());
  auto inStemRegion = [&](int32_t q) { return stemRegion[crossed.sourcePoint[q]] != 0; };

  // Stem-path points, and each junction's distance to the nearest of them.
  std::vector<uint8_t> onStem(m, 0);
  std::vector<int32_t> stemPoints;
  for (const auto& path : r.stem.paths)
    for (int32_t q : path)
    {
      onStem[q] = 1;
      stemPoints.push_back(q);
    }
  std::vector<int32_t> junctionOf(m, -1); // point -> junction index
  std::vector<int32_t> junctionPoints;
  for (int32_t a = 0; a < m; ++a)
    if (wg.degree(a) >= 3)
    {
      junctionOf[a] = static_cast<int32_t>(junctionPoints.size());
      junctionPoints.push_back(a);
    }
  // A ring without junctions has an anchor (degree 2) at both ends of its branch.
  for (const auto& b : branches)
    for (int32_t end : { b.front(), b.back() })
      if (junctionOf[end] < 0 && wg.degree(end) >= 2)
      {
        junctionOf[end] = static_cast<int32_t>(junctionPoints.size());
        junctionPoints.push_back(end);
      }
  r.junctions = static_cast<int64_t>(junctionPoints.size());
  std::vector<double> stemDistance(junctionPoints.size(), 0);
  double farthest = 0;
  if (!stemPoints.empty())
    for (size_t j = 0; j < junctionPoints.size(); ++j)
    {
      double d = std::numeric_limits<double>::infinity();
      for (int32_t q : stemPoints)
        d = std::min(d, distance(w.points[junctionPoints[j]], w.points[q]));
      stemDistance[j] = d;
      farthest = std::max(farthest, d);
    }

  // Arcs and their weights (Eq. 3.2, 3.3).
  const double spacing = medianEdgeLength(w);
  std::vector<Arc> arcs;
  std::vector<std::vector<int>> arcsAt(junctionPoints.size());
  for (size_t b = 0; b < branches.size(); ++b)
  {
    const auto& branch = branches[b];
    bool branchOnStem = true;
    for (int32_t q : branch)
      branchOnStem = branchOnStem && onStem[q];
    for (bool front : { true, false })
    {
      const int32_t end = front ? branch.front() : branch.back();
      if (junctionOf[end] < 0)
        continue;
      Arc a;
      a.junction = end;
      a.branch = static_cast<int32_t>(b);
      a.atFront = front;
      a.tangent = tangentInto(w, branch, front, 2 * w.radius[end] + 2 * spacing);
      a.forced = branchOnStem && onStem[end];
      arcsAt[junctionOf[end]].push_back(static_cast<int>(arcs.size()));
      arcs.push_back(a);
    }
  }
  for (Arc& a : arcs)
  {
    const int32_t j = junctionOf[a.junction];
    double angle = 2;
    for (int other : arcsAt[j])
    {
      const Arc& o = arcs[other];
      if (&o == &a)
        continue;
      angle = std::min(angle, 1 + dot(a.tangent, o.tangent));
    }
    const double dis = farthest > 0 ? stemDistance[j] / farthest : 0;
    // Arcs in the stem region (where nodal roots leave the stem) come right
    // after the stem path's own: a cycle through the stem region is broken
    // outside it, so a nodal root stays on the stem.
    if (a.forced)
      a.weight = -2;
    else if (inStemRegion(a.junction))
      a.weight = -1 + std::max(0.0, angle) / 3;
    else
      a.weight = std::max(0.0, angle) + p.lambda * dis;
  }
  r.arcs = static_cast<int64_t>(arcs.size());

  // Kruskal over the bipartite graph: junctions 0..J-1, branches J.. .
  std::vector<int> order(arcs.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return arcs[x].weight < arcs[y].weight; });
  const int32_t J = static_cast<int32_t>(junctionPoints.size());
  UnionFind uf(static_cast<size_t>(J) + branches.size());
  std::vector<uint8_t> keep(arcs.size(), 0);
  for (int k : order)
    keep[k] = uf.unite(junctionOf[arcs[k].junction], J + arcs[k].branch);

  // The tree: detached ends get a copy of their junction point.
  r.tree.points = w.points;
  r.tree.radius = w.radius;
  r.sourcePoint = crossed.sourcePoint;
  r.tree.polylines = branches;
  for (size_t k = 0; k < arcs.size(); ++k)
  {
    if (keep[k])
      continue;
    const Arc& a = arcs[k];
    const int32_t copy = r.tree.pointCount();
    r.tree.points.push_back(w.points[a.junction]);
    r.tree.radius.push_back(w.radius[a.junction]);
    r.sourcePoint.push_back(crossed.sourcePoint[a.junction]);
    auto& line = r.tree.polylines[a.branch];
    (a.atFront ? line.front() : line.back()) = copy;
    ++r.arcsDetached;
  }

  // Short pieces left hanging by a detachment are removed (a branch keeps at
  // least one arc of the spanning tree, so its other end is attached).
  if (p.minimumAspectRatio > 0)
  {
    std::vector<int> degree(static_cast<size_t>(r.tree.pointCount()), 0);
    for (const auto& line : r.tree.polylines)
    {
      ++degree[line.front()];
      ++degree[line.back()];
    }
    std::vector<uint8_t> detachedBranch(branches.size(), 0);
    for (size_t k = 0; k < arcs.size(); ++k)
      if (!keep[k])
        detachedBranch[arcs[k].branch] = 1;
    std::vector<std::vector<int32_t>> kept;
    for (size_t b = 0; b < r.tree.polylines.size(); ++b)
    {
      const auto& line = r.tree.polylines[b];
      const bool hanging = detachedBranch[b] && (degree[line.front()] == 1) != (degree[line.back()] == 1);
      const int32_t attached = degree[line.front()] == 1 ? line.back() : line.front();
      double radius = 0;
      for (int32_t q : line)
        radius += r.tree.radius[q];
      radius /= static_cast<double>(line.size());
      if (hanging && degree[attached] >= 3 &&
        polylineLength(r.tree, line) < p.minimumAspectRatio * std::max(radius, p.resolution))
      {
        --degree[line.front()];
        --degree[line.back()];
        ++r.detachedPiecesRemoved;
        continue;
      }
      kept.push_back(line);
    }
    r.tree.polylines = std::move(kept);
  }

  // The promise, checked: one component, no cycle.
  const PointGraph::Topology left = PointGraph(r.tree).topology();
  if (left.components != 1 || left.cycles != 0)
    throw std::logic_error("cycle breaking left " + std::to_string(left.components) + " components and " +
      std::to_string(left.cycles) + " cycles");
  return r;
}

} // namespace toporoot
