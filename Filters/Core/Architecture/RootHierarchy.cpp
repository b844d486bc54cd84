#include "RootHierarchy.h"

#include "PointGraph.h"
#include "RootContinuation.h"
#include "SkeletonStretch.h"
#include "SkeletonBranches.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace toporoot
{
namespace
{
// The top of a taproot system: the end point whose branch (up to its first
// junction) is thickest (median radius), the free end of the primary root;
// ties go to the end nearest the thickest point. The thickest point itself
// when there is no end.
int32_t taprootTop(const RootSkeleton& s, const PointGraph& g)
{
  int32_t thickest = -1;
  for (int32_t q = 0; q < s.pointCount(); ++q)
    if (g.degree(q) > 0 && (thickest < 0 || s.radius[q] > s.radius[thickest]))
      thickest = q;
  const std::vector<double> fromThickest = g.distancesFrom({ thickest }, {});
  int32_t top = -1;
  double topRadius = 0;
  for (int32_t q = 0; q < s.pointCount(); ++q)
  {
    if (g.degree(q) != 1)
      continue;
    std::vector<double> radii{ s.radius[q] };
    for (int32_t previous = q, current = q; radii.size() < 100000;)
    {
      int32_t next = -1;
      g.forEachNeighbour(current, [&](int32_t t, double) {
        if (t != previous && next < 0)
          next = t;
      });
      if (next < 0 || g.degree(next) != 2)
        break;
      previous = current;
      current = next;
      radii.push_back(s.radius[current]);
    }
    const double r = medianOf(std::move(radii));
    if (top < 0 || r > topRadius || (r == topRadius && fromThickest[q] < fromThickest[top]))
      top = q, topRadius = r;
  }
  return top < 0 ? thickest : top;
}
// Roots without laterals that reach less than twice their radius plus two
// point spacings beyond their base are no roots: stubs where the stem
// region's edge cuts through the skeleton of a junction (a nodal root's
// base widens into the stem), which would count as nodal roots of a
// millimetre (and of zero length once measured from the parent's surface).
// Their points go to their parent.
void dropStubs(const RootSkeleton& s, HierarchyResult& r)
{
  const double spacing = medianEdgeLength(s);
  std::vector<uint8_t> keep(r.roots.size(), 1);
  for (bool changed = true; changed;)
  {
    changed = false;
    std::vector<int> children(r.roots.size(), 0);
    for (size_t k = 0; k < r.roots.size(); ++k)
      if (keep[k] && r.roots[k].parent >= 0)
        ++children[static_cast<size_t>(r.roots[k].parent)];
    for (size_t k = static_cast<size_t>(r.stems); k < r.roots.size(); ++k)
    {
      HierarchyRoot& root = r.roots[k];
      if (!keep[k] || children[k] > 0 || root.parent < 0 || root.points.size() < 2)
        continue;
      std::vector<double> radii;
      for (size_t i = 1; i < root.points.size(); ++i)
        radii.push_back(s.radius[root.points[i]]);
      if (polylineLength(s, root.points) >= 2 * medianOf(radii) + 2 * spacing)
        continue;
      keep[k] = 0;
      changed = true;
      const HierarchyRoot& parent = r.roots[static_cast<size_t>(root.parent)];
      for (size_t i = 1; i < root.points.size(); ++i)
      {
        r.level[root.points[i]] = parent.level;
        r.rootId[root.points[i]] = parent.id;
      }
    }
  }
  std::vector<int32_t> newIndex(r.roots.size(), -1);
  std::vector<HierarchyRoot> kept;
  for (size_t k = 0; k < r.roots.size(); ++k)
    if (keep[k])
    {
      newIndex[k] = static_cast<int32_t>(kept.size());
      kept.push_back(std::move(r.roots[k]));
    }
  for (HierarchyRoot& root : kept)
  {
    root.id = newIndex[static_cast<size_t>(root.id)];
    root.parent = root.parent >= 0 ? newIndex[static_cast<size_t>(root.parent)] : -1;
  }
  for (int32_t& id : r.rootId)
    if (id >= 0)
      id = newIndex[static_cast<size_t>(id)];
  r.roots = std::move(kept);
  r.levels = 0;
  for (const HierarchyRoot& root : r.roots)
    r.levels = std::max(r.levels, root.level);
}
} // namespace

// The direction of a stem path, from its free end towards the root mass:
// the principal axis of its thick part (points at least half its largest
// radius), so that a path which runs on into a nodal root's base does not
// tilt it; the chord from end to end when that part is too short.
Point3 axisOf(const RootSkeleton& s, const std::vector<int32_t>& path)
{
  const Point3& a = s.points[path.front()];
  const Point3& b = s.points[path.back()];
  const Point3 chord = subtract(b, a);
  double thickest = 0;
  for (int32_t q : path)
    thickest = std::max(thickest, s.radius[q]);
  std::vector<Point3> thick;
  for (int32_t q : path)
    if (s.radius[q] >= 0.5 * thickest)
      thick.push_back(s.points[q]);
  if (thick.size() < 3)
    return unit(chord);
  Point3 mean{ 0, 0, 0 };
  for (const Point3& x : thick)
    for (int k = 0; k < 3; ++k)
      mean[k] += x[k] / static_cast<double>(thick.size());
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  for (const Point3& x : thick)
  {
    const Eigen::Vector3d d(x[0] - mean[0], x[1] - mean[1], x[2] - mean[2]);
    c += d * d.transpose();
  }
  // The covariance's leading eigenvector (eigenvalues come in increasing order).
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(c);
  if (solver.info() != Eigen::Success || !(solver.eigenvalues()[2] > 0))
    return unit(chord);
  const Eigen::Vector3d axis = solver.eigenvectors().col(2);
  const Point3 v{ axis[0], axis[1], axis[2] };
  return dot(v, chord) < 0 ? Point3{ -v[0], -v[1], -v[2] } : v;
}

std::vector<int32_t> renumberRoots(const RootSkeleton& s, HierarchyResult& r)
{
  const int32_t bases = r.stems;
  std::vector<int32_t> order;
  for (int32_t k = bases; k < static_cast<int32_t>(r.roots.size()); ++k)
    order.push_back(k);
  // Parents must be renumbered before children are sorted by them: sort by
  // level first, then by the parent's new id, level by level.
  std::vector<int32_t> newId(r.roots.size(), -1);
  for (int32_t k = 0; k < bases; ++k)
    newId[k] = k;
  std::stable_sort(order.begin(), order.end(),
    [&](int32_t a, int32_t b) { return r.roots[a].level < r.roots[b].level; });
  int32_t assigned = bases;
  for (size_t i = 0; i < order.size();)
  {
    size_t j = i;
    while (j < order.size() && r.roots[order[j]].level == r.roots[order[i]].level)
      ++j;
    std::stable_sort(order.begin() + i, order.begin() + j, [&](int32_t a, int32_t b) {
      const int32_t pa = r.roots[a].parent >= 0 ? newId[r.roots[a].parent] : -1;
      const int32_t pb = r.roots[b].parent >= 0 ? newId[r.roots[b].parent] : -1;
      if (pa != pb)
        return pa < pb;
      const double ha = dot(s.points[r.roots[a].points.front()], r.growth);
      const double hb = dot(s.points[r.roots[b].points.front()], r.growth);
      if (ha != hb)
        return ha < hb;
      // Ties (bases at one height) by the points, so the order does not depend on the input's.
      if (r.roots[a].points.front() != r.roots[b].points.front())
        return r.roots[a].points.front() < r.roots[b].points.front();
      return r.roots[a].points.back() < r.roots[b].points.back();
    });
    for (size_t k = i; k < j; ++k)
      newId[order[k]] = assigned++;
    i = j;
  }
  std::vector<HierarchyRoot> renumbered(r.roots.size());
  for (size_t k = 0; k < r.roots.size(); ++k)
  {
    HierarchyRoot root = std::move(r.roots[k]);
    root.id = newId[k];
    root.parent = root.parent >= 0 ? newId[root.parent] : -1;
    renumbered[newId[k]] = std::move(root);
  }
  r.roots = std::move(renumbered);
  for (size_t q = 0; q < r.rootId.size(); ++q)
    if (r.rootId[q] >= 0)
      r.rootId[q] = newId[r.rootId[q]];
  return newId;
}

HierarchyResult computeHierarchy(const RootSkeleton& s, const HierarchyParameters& p)
{
  validateSkeleton(s);
  const int32_t n = s.pointCount();
  const PointGraph g(s);
  const PointGraph::Topology topology = g.topology();
  if (topology.components != 1 || topology.cycles != 0)
    throw std::invalid_argument("the skeleton is not a tree (" + std::to_string(topology.components) +
      " components, " + std::to_string(topology.cycles) + " cycles): break its cycles first");

  HierarchyResult r;
  r.level.assign(n, -1);
  r.rootId.assign(n, -1);
  // The base set: stem regions; in taproot mode the top, from which the
  // primary root is continued as any root is.
  std::vector<int32_t> baseOf(n, -1); // the stem a point's region belongs to
  std::vector<int32_t> stemPoints;
  const int32_t top = p.taproot ? taprootTop(s, g) : -1;
  if (!p.taproot)
  {
    const StemResult stems = p.stemPaths.empty() ? detectStems(s, g, {}, p.stem)
                                                 : stemsFromPaths(s, g, {}, p.stemPaths, p.stem);
    baseOf = stems.stemOf;
    for (size_t k = 0; k < stems.paths.size(); ++k)
    {
      HierarchyRoot stem;
      stem.id = static_cast<int32_t>(k);
      stem.level = 0;
      stem.points = stems.paths[k];
      stemPoints.insert(stemPoints.end(), stem.points.begin(), stem.points.end());
      r.roots.push_back(std::move(stem));
    }
    r.stems = static_cast<int32_t>(stems.paths.size());
    r.stemThreshold = stems.threshold;
    r.stemThresholdRaised = stems.raised;
  }
  for (int32_t q = 0; q < n; ++q)
    if (baseOf[q] >= 0)
    {
      r.level[q] = 0;
      r.rootId[q] = baseOf[q];
    }

  // Branches of the forest hanging off the base set, parents before children.
  std::vector<TreeBranch> branches;
  std::vector<uint8_t> seen(n, 0);
  for (int32_t q = 0; q < n; ++q)
    seen[q] = baseOf[q] >= 0 || q == top;
  struct Start
  {
    int32_t from, first;
    int parent;
  };
  std::vector<Start> stack;
  for (int32_t q = n - 1; q >= 0; --q)
    if (baseOf[q] >= 0 || q == top)
      g.forEachNeighbour(q, [&](int32_t t, double) {
        if (baseOf[t] < 0 && t != top)
          stack.push_back({ q, t, -1 });
      });
  std::reverse(stack.begin(), stack.end());
  for (size_t next = 0; next < stack.size(); ++next)
  {
    const Start start = stack[next];
    TreeBranch b;
    b.parent = start.parent;
    b.points = { start.from };
    int32_t previous = start.from, current = start.first;
    for (;;)
    {
      seen[current] = 1;
      b.length += distance(s.points[previous], s.points[current]);
      b.points.push_back(current);
      std::vector<int32_t> children;
      g.forEachNeighbour(current, [&](int32_t t, double) {
        if (t != previous && !seen[t])
          children.push_back(t);
      });
      if (children.size() != 1)
      {
        const int id = static_cast<int>(branches.size());
        for (int32_t c : children)
          stack.push_back({ current, c, id });
        break;
      }
      previous = current;
      current = children[0];
    }
    if (b.parent >= 0)
      branches[b.parent].children.push_back(static_cast<int>(branches.size()));
    branches.push_back(std::move(b));
  }

  // A nodal root's way in: from the stem path through the stem region.
  if (!stemPoints.empty())
  {
    std::vector<uint8_t> region(n, 0);
    for (int32_t q = 0; q < n; ++q)
      region[q] = baseOf[q] >= 0;
    std::vector<int32_t> previous;
    g.distancesFrom(stemPoints, region, &previous);
    for (TreeBranch& b : branches)
      if (b.parent < 0)
        for (int32_t q = previous[b.points.front()]; q >= 0 && b.leadIn.size() < 64; q = previous[q])
          b.leadIn.push_back(q);
  }

  // Which child continues each branch's root, then top-down levels, and
  // roots as chains of continued branches.
  const std::vector<int> continuation = chooseContinuations(s, branches, p.continuation);
  std::vector<int> branchLevel(branches.size(), 0), branchRoot(branches.size(), -1);
  for (size_t k = 0; k < branches.size(); ++k)
  {
    const TreeBranch& b = branches[k];
    if (b.parent < 0)
      branchLevel[k] = 1;
    const bool continues = b.parent >= 0 && continuation[b.parent] == static_cast<int>(k);
    if (continues)
    {
      branchRoot[k] = branchRoot[b.parent];
      auto& points = r.roots[branchRoot[k]].points;
      points.insert(points.end(), b.points.begin() + 1, b.points.end());
    }
    else
    {
      HierarchyRoot root;
      root.id = static_cast<int32_t>(r.roots.size());
      root.level = branchLevel[k];
      root.parent = b.parent >= 0 ? branchRoot[b.parent] : baseOf[b.points.front()];
      root.points = b.points;
      branchRoot[k] = root.id;
      r.roots.push_back(std::move(root));
    }
    for (int c : b.children)
      branchLevel[c] = c == continuation[k] ? branchLevel[k] : branchLevel[k] + 1;
    for (size_t i = 1; i < b.points.size(); ++i)
    {
      r.level[b.points[i]] = branchLevel[k];
      r.rootId[b.points[i]] = branchRoot[k];
    }
    r.levels = std::max(r.levels, branchLevel[k]);
  }
  if (p.taproot)
  {
    r.level[top] = 1;
    r.rootId[top] = r.roots.empty() ? -1 : 0;
  }
  dropStubs(s, r);

  // Growth direction: given, or along the stem (the primary root) from its
  // free end (its top) towards the roots.
  const bool given = p.growth[0] != 0 || p.growth[1] != 0 || p.growth[2] != 0;
  if (given)
  {
    r.growth = unit(p.growth);
    r.growthFromSkeleton = false;
  }
  else if (!r.roots.empty())
    r.growth = axisOf(s, r.roots[0].points);

  renumberRoots(s, r);

  // The stem region off the stem paths.
  if (!p.taproot)
  {
    std::vector<uint8_t> inRegion(n, 0), onPath(n, 0);
    for (int32_t q = 0; q < n; ++q)
      inRegion[q] = baseOf[q] >= 0;
    for (int32_t k = 0; k < r.stems; ++k)
      for (int32_t q : r.roots[k].points)
        onPath[q] = 1;
    for (auto& b : splitIntoBranches(g, inRegion))
    {
      bool off = false;
      for (size_t i = 1; i < b.size(); ++i)
        off = off || !onPath[b[i]] || !onPath[b[i - 1]];
      if (off)
        r.stemRegion.push_back(std::move(b));
    }
  }
  return r;
}

std::string levelName(int32_t level)
{
  if (level < 0)
    return "unassigned";
  if (level == 0)
    return "stem";
  if (level == 1)
    return "nodal";
  return "lateral " + std::to_string(level - 1);
}

} // namespace toporoot
