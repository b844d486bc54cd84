// Stem, cycle breaking, hierarchy and traits on synthetic root skeletons built
// in code, whose answers follow from their construction.
#include "ConvexHull.h"
#include "CycleBreaking.h"
#include "PointGraph.h"
#include "RootHierarchy.h"
#include "RootTraits.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>

using namespace toporoot;

namespace
{
constexpr double kPi = 3.14159265358979323846;

// The point t along direction d from a.
Point3 along(const Point3& a, const Point3& d, double t)
{
  return { a[0] + t * d[0], a[1] + t * d[1], a[2] + t * d[2] };
}
double angleToZ(const Point3& d)
{
  return std::acos(d[2] / std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])) * 180 / kPi;
}

// A skeleton under construction: straight roots sampled every unit of length.
struct Builder
{
  RootSkeleton s;
  int32_t point(const Point3& p, double r)
  {
    s.points.push_back(p);
    s.radius.push_back(r);
    return s.pointCount() - 1;
  }
  /// A straight line from existing point `from` along unit `d` for `length`;
  /// returns the ids (from included). Sample points every 1.
  std::vector<int32_t> line(int32_t from, const Point3& d, int length, double r)
  {
    std::vector<int32_t> ids{ from };
    for (int t = 1; t <= length; ++t)
      ids.push_back(this->point(along(this->s.points[from], d, t), r));
    this->s.polylines.push_back(ids);
    return ids;
  }
};

struct TruthRoot
{
  int level;
  double length;
  double angle; // of a straight root, to +z
};

// A stem along +z (radius 10, length 100, top at z = 0), three whorls of four
// nodal roots (radius 1.5, 60 degrees from the stem, 160 long) at z = 30, 50,
// 70; on each nodal root three first-order laterals (radius 0.4, 30 long,
// horizontal) at 40, 70, 100, the first two with a second-order lateral
// (radius 0.2, 10 long) at their middle. Each nodal root continues 60 beyond
// its last lateral, so the thesis' association (deepest child, then the
// longest) follows the roots as built.
struct Crown
{
  RootSkeleton skeleton;
  std::vector<TruthRoot> truth;        // every root but the stem
  std::map<int, int> countByLevel;
  std::vector<std::vector<int32_t>> nodal; // ids of each nodal root from the stem axis
};

Crown makeCrown()
{
  Builder b;
  Crown c;
  std::vector<int32_t> stem{ b.point({ 0, 0, 0 }, 10) };
  for (int z = 1; z <= 100; ++z)
    stem.push_back(b.point({ 0, 0, double(z) }, 10));
  b.s.polylines.push_back(stem);
  const double theta = 60 * kPi / 180;
  for (int whorl = 0; whorl < 3; ++whorl)
  {
    const int z0 = 30 + 20 * whorl;
    for (int k = 0; k < 4; ++k)
    {
      const double a = k * kPi / 2;
      const Point3 d{ std::sin(theta) * std::cos(a), std::sin(theta) * std::sin(a), std::cos(theta) };
      const std::vector<int32_t> nodal = b.line(stem[z0], d, 160, 1.5);
      c.nodal.push_back(nodal);
      // A root is measured from where it leaves its parent's surface: the
      // nodal root crosses the stem's (radius 10) at 10 / sin 60 along it.
      c.truth.push_back({ 1, 160 - 10 / std::sin(theta), 60.0 });
      const Point3 h{ -std::sin(a), std::cos(a), 0 };
      int side = 1;
      for (int t : { 40, 70, 100 })
      {
        const Point3 lateralDirection{ side * h[0], side * h[1], 0 };
        side = -side;
        const std::vector<int32_t> lateral = b.line(nodal[t], lateralDirection, 30, 0.4);
        c.truth.push_back({ 2, 30.0 - 1.5, 90.0 }); // perpendicular to a parent of radius 1.5
        if (t != 100)
        {
          const Point3 e = cross(d, lateralDirection);
          b.line(lateral[15], e, 10, 0.2);
          c.truth.push_back({ 3, 10.0 - 0.4, angleToZ(e) });
        }
      }
    }
  }
  for (const TruthRoot& t : c.truth)
    ++c.countByLevel[t.level];
  c.skeleton = b.s;
  return c;
}

bool isTree(const RootSkeleton& s)
{
  const PointGraph::Topology t = PointGraph(s).topology();
  return t.components == 1 && t.cycles == 0;
}
} // namespace

TEST(RootArchitecture, CrownHierarchyLevelsCountsAndLengths)
{
  const Crown crown = makeCrown();
  ASSERT_TRUE(isTree(crown.skeleton));
  EXPECT_EQ(crown.countByLevel.at(1), 12);
  EXPECT_EQ(crown.countByLevel.at(2), 36);
  EXPECT_EQ(crown.countByLevel.at(3), 24);
  const HierarchyResult h = computeHierarchy(crown.skeleton, {});
  ASSERT_EQ(h.stems, 1);
  EXPECT_EQ(h.levels, 3);
  // The stem path: the whole stem, from its top (z = 0) down.
  const auto& stem = h.roots[0].points;
  EXPECT_EQ(stem.size(), 101u);
  EXPECT_NEAR(crown.skeleton.points[stem.front()][2], 0, 1e-12);
  EXPECT_NEAR(crown.skeleton.points[stem.back()][2], 100, 1e-12);
  EXPECT_NEAR(h.growth[2], 1, 1e-12);
  EXPECT_TRUE(h.growthFromSkeleton);
  // Every point has a level; roots per level as built.
  for (int32_t q = 0; q < crown.skeleton.pointCount(); ++q)
    ASSERT_GE(h.level[q], 0) << q;
  std::map<int, int> count;
  for (const HierarchyRoot& r : h.roots)
    ++count[r.level];
  EXPECT_EQ(count[0], 1);
  EXPECT_EQ(count[1], 12);
  EXPECT_EQ(count[2], 36);
  EXPECT_EQ(count[3], 24);
  // Each root's polyline runs from its base on its parent to its tip, and
  // its parent is one level up.
  for (const HierarchyRoot& r : h.roots)
  {
    if (r.level == 0)
      continue;
    ASSERT_GE(r.parent, 0);
    EXPECT_EQ(h.roots[r.parent].level, r.level - 1) << "root " << r.id;
    const int32_t base = r.points.front();
    EXPECT_EQ(h.level[base], r.level - 1) << "the base lies on the parent";
    EXPECT_EQ(h.rootId[r.points.back()], r.id);
  }
  // Lengths: the multiset of lengths per level equals the construction's.
  const TraitsResult t = computeRootTraits(crown.skeleton, h);
  std::map<int, std::vector<double>> measured, expected;
  for (const RootTraitRow& r : t.roots)
    if (r.level > 0)
      measured[r.level].push_back(r.length);
  for (const TruthRoot& r : crown.truth)
    expected[r.level].push_back(r.length);
  for (auto& [level, lengths] : expected)
  {
    std::sort(lengths.begin(), lengths.end());
    std::sort(measured[level].begin(), measured[level].end());
    ASSERT_EQ(measured[level].size(), lengths.size());
    for (size_t i = 0; i < lengths.size(); ++i)
      EXPECT_NEAR(measured[level][i], lengths[i], 1e-9) << "level " << level;
  }
}

TEST(RootArchitecture, CrownTraitsAgainstConstruction)
{
  const Crown crown = makeCrown();
  const HierarchyResult h = computeHierarchy(crown.skeleton, {});
  const TraitsResult t = computeRootTraits(crown.skeleton, h);
  for (const RootTraitRow& r : t.roots)
  {
    if (r.level == 0)
    {
      EXPECT_NEAR(r.length, 100, 1e-9);
      EXPECT_NEAR(r.radius, 10, 1e-9);
      EXPECT_EQ(r.children, 12);
      // No parent, and the growth direction is its own axis: no angles.
      EXPECT_TRUE(std::isnan(r.emergenceAngle) && std::isnan(r.midpointAngle) && std::isnan(r.tipAngle));
      continue;
    }
    EXPECT_NEAR(r.tortuosity, 1, 1e-9);
    const double expectedAngle = r.level == 1 ? 60 : (r.level == 2 ? 90 : -1);
    if (expectedAngle > 0)
    {
      EXPECT_NEAR(r.emergenceAngle, expectedAngle, 1e-6);
      EXPECT_NEAR(r.midpointAngle, expectedAngle, 1e-6);
      EXPECT_NEAR(r.tipAngle, expectedAngle, 1e-6);
    }
    EXPECT_NEAR(r.radius, r.level == 1 ? 1.5 : (r.level == 2 ? 0.4 : 0.2), 1e-9);
    if (r.level == 1)
      EXPECT_EQ(r.children, 3);
    else if (r.level == 2)
      EXPECT_TRUE(r.children == 0 || r.children == 1);
    else
      EXPECT_EQ(r.children, 0);
  }
  // Per level: counts, total lengths, children.
  std::map<std::string, LevelTraitRow> rows;
  for (const LevelTraitRow& row : t.levels)
    rows[row.group] = row;
  EXPECT_EQ(rows.at("stem").count, 1);
  EXPECT_EQ(rows.at("nodal").count, 12);
  EXPECT_EQ(rows.at("lateral 1").count, 36);
  EXPECT_EQ(rows.at("lateral 2").count, 24);
  EXPECT_EQ(rows.at("laterals").count, 60);
  EXPECT_EQ(rows.at("all roots").count, 72);
  // From the parent's surface: perpendicular to parents of radius 1.5 and 0.4.
  EXPECT_NEAR(rows.at("lateral 1").totalLength, 36 * (30.0 - 1.5), 1e-9);
  EXPECT_NEAR(rows.at("lateral 2").totalLength, 24 * (10.0 - 0.4), 1e-9);
  EXPECT_NEAR(rows.at("nodal").averageChildren, 3.0, 1e-12);
  EXPECT_NEAR(rows.at("lateral 1").averageChildren, 24.0 / 36.0, 1e-12);
  EXPECT_NEAR(rows.at("nodal").averageEmergenceAngle, 60, 1e-6);
  EXPECT_NEAR(t.global.stemLength, 100, 1e-9);
  EXPECT_NEAR(t.global.stemRadius, 10, 1e-9);
  EXPECT_EQ(t.global.rootCount, 72);
  double expectedTotal = 0;
  for (const TruthRoot& r : crown.truth)
    expectedTotal += r.length;
  EXPECT_NEAR(t.global.totalLength, expectedTotal, 1e-9);
  // Depth: from the stem top (z = 0) to the deepest nodal tip (70 + 160 cos 60).
  EXPECT_NEAR(t.global.depth, 70 + 160 * 0.5, 1e-9);
  // Width: the largest distance across the growth direction (z here)
  // between two skeleton points, by brute force over every pair.
  const auto& pts = crown.skeleton.points;
  double width = 0;
  for (size_t i = 0; i < pts.size(); ++i)
    for (size_t j = i + 1; j < pts.size(); ++j)
      width = std::max(width, std::hypot(pts[i][0] - pts[j][0], pts[i][1] - pts[j][1]));
  EXPECT_NEAR(t.global.width, width, 1e-9 * width);
  EXPECT_GE(width, 2 * 160 * std::sin(kPi / 3) - 1e-9); // opposite nodal tips at least
  // Hull volume: invariant under a rigid motion, unchanged by a point inside
  // (the centroid), and at most the bounding box.
  std::vector<Point3> moved, inside = pts;
  Point3 centroid{ 0, 0, 0 }, lo = pts[0], hi = pts[0];
  const double c = std::cos(0.3), sn = std::sin(0.3);
  for (const Point3& x : pts)
  {
    moved.push_back({ c * x[0] - sn * x[1] + 7, sn * x[0] + c * x[1] - 3, x[2] + 11 });
    for (int k = 0; k < 3; ++k)
    {
      centroid[k] += x[k] / static_cast<double>(pts.size());
      lo[k] = std::min(lo[k], x[k]);
      hi[k] = std::max(hi[k], x[k]);
    }
  }
  inside.push_back(centroid);
  const double volume = t.global.convexHullVolume;
  EXPECT_GT(volume, 0);
  EXPECT_NEAR(convexHullVolume(moved), volume, 1e-9 * volume);
  EXPECT_NEAR(convexHullVolume(inside), volume, 1e-9 * volume);
  EXPECT_LE(volume, (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]));
}

// A root bent along a circular arc (radius rho, starting horizontal at the
// stem region's edge and curving down): angles and tortuosity in closed form.
TEST(RootArchitecture, BentRootAnglesAndTortuosity)
{
  Builder b;
  std::vector<int32_t> stem{ b.point({ 0, 0, 0 }, 10) };
  for (int z = 1; z <= 100; ++z)
    stem.push_back(b.point({ 0, 0, double(z) }, 10));
  b.s.polylines.push_back(stem);
  // Straight stub inside the stem region, ending exactly 1.6 x 10 from the axis.
  std::vector<int32_t> root = b.line(stem[20], { 1, 0, 0 }, 16, 1.0);
  const double rho = 60, arc = 120; // 2 radians of turning
  const Point3 start = b.s.points[root.back()];
  for (int k = 1; k <= 120; ++k)
  {
    const double phi = k / rho;
    root.push_back(b.point({ start[0] + rho * std::sin(phi), 0, start[2] + rho * (1 - std::cos(phi)) }, 1.0));
  }
  b.s.polylines.back() = root;
  HierarchyParameters p;
  p.growth = { 0, 0, 1 };
  const HierarchyResult h = computeHierarchy(b.s, p);
  ASSERT_EQ(h.roots.size(), 2u);
  const TraitsResult t = computeRootTraits(b.s, h);
  const RootTraitRow& r = t.roots[1];
  // The root leaves the stem's surface (radius 10) on the stub, 10 from the
  // axis: its base, reached from the region's edge through the region.
  EXPECT_NEAR(r.base[0], 10, 1e-9);
  EXPECT_NEAR(r.base[2], 20, 1e-9);
  // The path from the base: the stub's 6, then the arc.
  auto pathPoint = [&](double fromBase) {
    if (fromBase <= 6)
      return Point3{ 10 + fromBase, 0, 20 };
    const double phi = (fromBase - 6) / rho;
    return Point3{ start[0] + rho * std::sin(phi), 0, start[2] + rho * (1 - std::cos(phi)) };
  };
  const double chords = 2 * rho * std::sin(0.5 / rho) * 120; // the sampled arc
  // Lengths are read at the scale of two point spacings (sigma = 2), which
  // shortens an arc of radius rho by about sigma^2 / (2 rho^2) of itself.
  const double atScale = arc * 2.0 * 2.0 / (2 * rho * rho);
  EXPECT_NEAR(r.length, 6 + chords - 0.5 * atScale, 0.5 * atScale);
  const double chord = distance(r.base, pathPoint(6 + arc));
  EXPECT_NEAR(r.tortuosity, (6 + chords - 0.5 * atScale) / chord, 0.5 * atScale / chord);
  auto expected = [&](double fromBase) { return angleToZ(subtract(pathPoint(fromBase), r.base)); };
  // Emergence is read at 10 % of the root, but no nearer its base than two
  // parent radii and four point spacings (the junction's region): 2 x 10 + 4 x 1.
  EXPECT_NEAR(r.emergenceAngle, expected(std::max(0.1 * r.length, 2 * 10.0 + 4 * 1.0)), 0.02);
  EXPECT_NEAR(r.midpointAngle, expected(0.5 * r.length), 0.02);
  EXPECT_NEAR(r.tipAngle, expected(6 + arc), 1e-6);
}

// A lateral branching at 45 degrees from a parent of radius 2 along x, whose
// skeleton leaves the parent square to it (as a medial axis does) and joins
// its true line 4 along it: measured from where the true line leaves the
// parent's surface (2 / sin 45 along it), not from where the skeleton does.
TEST(RootArchitecture, AcuteLateralMeasuredFromItsTrueBase)
{
  Builder b;
  std::vector<int32_t> parent{ b.point({ 0, 0, 0 }, 2) };
  for (int x = 1; x <= 100; ++x)
    parent.push_back(b.point({ double(x), 0, 0 }, 2));
  b.s.polylines.push_back(parent);
  const double c = std::sqrt(0.5);
  auto onLine = [&](double d) { return Point3{ 50 + d * c, d * c, 0 }; };
  std::vector<int32_t> lateral{ parent[50], b.point({ 50, 1, 0 }, 0.5), b.point({ 50, 2, 0 }, 0.5) };
  for (int d = 4; d <= 40; ++d)
    lateral.push_back(b.point(onLine(d), 0.5));
  b.s.polylines.push_back(lateral);
  HierarchyResult h;
  h.roots = { { 0, -1, 0, parent }, { 1, 0, 1, lateral } };
  h.stems = 1;
  h.levels = 1;
  h.level.assign(b.s.points.size(), 1);
  h.rootId.assign(b.s.points.size(), 1);
  h.growth = { 0, 0, -1 };
  const TraitsResult t = computeRootTraits(b.s, h);
  const RootTraitRow& r = t.roots[1];
  EXPECT_NEAR(r.length, 40 - 2 / c, 0.15); // the skeleton's own exit gave 38.95
  EXPECT_NEAR(distance(r.base, onLine(2 / c)), 0, 0.1);
  EXPECT_NEAR(r.tortuosity, 1, 0.01);
}

// Two nodal roots of neighbouring whorls touch: a short link between them
// makes a cycle. The tree must detach the link at one end (so both roots stay
// whole) and keep every nodal root on the stem.
TEST(RootArchitecture, TouchingIsDetachedNotTheStem)
{
  Crown crown = makeCrown();
  RootSkeleton& s = crown.skeleton;
  // Roots 0 (whorl 1, azimuth 0) and 4 (whorl 2, same azimuth) run parallel, 20 apart in z.
  const int32_t a = crown.nodal[0][90], b = crown.nodal[4][90];
  ASSERT_NEAR(distance(s.points[a], s.points[b]), 20, 1e-9);
  std::vector<int32_t> link{ a };
  for (int k = 1; k < 20; ++k)
  {
    s.points.push_back(along(s.points[a], { 0, 0, 1 }, k));
    s.radius.push_back(1.5);
    link.push_back(s.pointCount() - 1);
  }
  link.push_back(b);
  s.polylines.push_back(link);
  ASSERT_FALSE(isTree(s));
  const CycleBreakingResult cb = breakCycles(s, {});
  EXPECT_EQ(cb.cyclesBefore, 1);
  EXPECT_EQ(cb.arcsDetached, 1);
  EXPECT_EQ(cb.componentsDropped, 0);
  ASSERT_TRUE(isTree(cb.tree));
  // The detached end is one of the link's: a copy of a or of b.
  const int32_t copy = cb.tree.pointCount() - 1;
  EXPECT_TRUE(cb.sourcePoint[copy] == a || cb.sourcePoint[copy] == b);
  const HierarchyResult h = computeHierarchy(cb.tree, {});
  int nodal = 0;
  for (const HierarchyRoot& r : h.roots)
    nodal += r.level == 1;
  EXPECT_EQ(nodal, 12);
  // Both touched roots are still whole nodal roots reaching their tips.
  EXPECT_EQ(h.level[crown.nodal[0].back()], 1);
  EXPECT_EQ(h.level[crown.nodal[4].back()], 1);
  EXPECT_EQ(h.rootId[crown.nodal[0][95]], h.rootId[crown.nodal[0].back()]);
  EXPECT_EQ(h.rootId[crown.nodal[4][95]], h.rootId[crown.nodal[4].back()]);
}

// A small loop on a nodal root (a bump that closed on itself, as noise
// makes them): detaching its bent side leaves a short piece hanging, which
// is removed unless MinimumAspectRatio is 0 - then it would count as a root.
TEST(RootArchitecture, ShortDetachedPiecesAreRemoved)
{
  Crown crown = makeCrown();
  RootSkeleton& s = crown.skeleton;
  const int32_t a = crown.nodal[1][50], b = crown.nodal[1][53];
  const Point3 ab = subtract(s.points[b], s.points[a]);
  const Point3 side = cross(ab, { 0, 0, 1 });
  const double norm = std::sqrt(dot(side, side));
  std::vector<int32_t> arc{ a };
  for (int k = 1; k <= 2; ++k)
  {
    s.points.push_back(along(along(s.points[a], ab, k / 3.0), side, 1.2 / norm));
    s.radius.push_back(1.0);
    arc.push_back(s.pointCount() - 1);
  }
  arc.push_back(b);
  s.polylines.push_back(arc);
  ASSERT_FALSE(isTree(s));
  CycleBreakingParameters p;
  const CycleBreakingResult removed = breakCycles(s, p);
  EXPECT_EQ(removed.arcsDetached, 1);
  EXPECT_EQ(removed.detachedPiecesRemoved, 1);
  ASSERT_TRUE(isTree(removed.tree));
  p.minimumAspectRatio = 0;
  const CycleBreakingResult kept = breakCycles(s, p);
  EXPECT_EQ(kept.detachedPiecesRemoved, 0);
  auto count = [](const RootSkeleton& tree) {
    std::map<int, int> perLevel;
    for (const HierarchyRoot& r : computeHierarchy(tree, {}).roots)
      ++perLevel[r.level];
    return perLevel;
  };
  // Without the piece the crown's roots are as built; with it, one more.
  std::map<int, int> expected{ { 0, 1 } };
  for (const auto& [level, n] : crown.countByLevel)
    expected[level] = n;
  EXPECT_EQ(count(removed.tree), expected);
  std::map<int, int> withPiece = count(kept.tree);
  int total = 0, totalExpected = 0;
  for (const auto& [level, n] : withPiece)
    total += n;
  for (const auto& [level, n] : expected)
    totalExpected += n;
  EXPECT_EQ(total, totalExpected + 1);
}

// Loops and parallel branches, as the voxel skeleton can make them, are broken.
TEST(RootArchitecture, DegenerateLoopsAreBroken)
{
  Crown crown = makeCrown();
  RootSkeleton& s = crown.skeleton;
  // A loop from a point of nodal root 2 back to itself (a small ring).
  const int32_t j = crown.nodal[2][120];
  std::vector<int32_t> ring{ j };
  for (int k = 1; k < 8; ++k)
  {
    const double phi = 2 * kPi * k / 8;
    s.points.push_back(add(s.points[j], { 2 * std::sin(phi), 2 * (1 - std::cos(phi)), 0 }));
    s.radius.push_back(0.3);
    ring.push_back(s.pointCount() - 1);
  }
  ring.push_back(j);
  s.polylines.push_back(ring);
  // Two branches over the same pair of points of nodal root 3, each with one interior point.
  const int32_t u = crown.nodal[3][130], v = crown.nodal[3][132];
  for (double side : { -1.0, 1.0 })
  {
    s.points.push_back(add(s.points[crown.nodal[3][131]], { 0, 0, side }));
    s.radius.push_back(0.3);
    s.polylines.push_back({ u, s.pointCount() - 1, v });
  }
  const CycleBreakingResult cb = breakCycles(s, {});
  EXPECT_EQ(cb.cyclesBefore, 3); // the ring, and two extra paths between u and v
  EXPECT_TRUE(isTree(cb.tree));
  const HierarchyResult h = computeHierarchy(cb.tree, {});
  for (int32_t q = 0; q < cb.tree.pointCount(); ++q)
    if (PointGraph(cb.tree).degree(q) > 0)
      ASSERT_GE(h.level[q], 0);
}

TEST(RootArchitecture, LargestComponentIsKeptAndReported)
{
  Crown crown = makeCrown();
  Builder b;
  b.s = crown.skeleton;
  const int32_t island = b.point({ 500, 500, 500 }, 1);
  b.line(island, { 1, 0, 0 }, 25, 1);
  const CycleBreakingResult cb = breakCycles(b.s, {});
  EXPECT_EQ(cb.components, 2);
  EXPECT_EQ(cb.componentsDropped, 1);
  EXPECT_NEAR(cb.lengthDropped, 25, 1e-9);
  EXPECT_TRUE(isTree(cb.tree));
  EXPECT_THROW(computeHierarchy(b.s, {}), std::invalid_argument); // two components: not a tree
}

TEST(RootArchitecture, TaprootMode)
{
  // A primary root (thicker at the top) with laterals every 20.
  Builder b;
  const int32_t top = b.point({ 0, 0, 0 }, 2);
  std::vector<int32_t> primary{ top };
  for (int z = 1; z <= 200; ++z)
    primary.push_back(b.point({ 0, 0, double(z) }, 2 - z / 200.0));
  b.s.polylines.push_back(primary);
  for (int z = 20; z <= 160; z += 20) // the primary root outgrows its last lateral
  {
    const double a = z * 0.7;
    b.line(primary[z], { std::cos(a), std::sin(a), 0.3 }, 30, 0.3);
  }
  HierarchyParameters p;
  p.taproot = true;
  const HierarchyResult h = computeHierarchy(b.s, p);
  EXPECT_EQ(h.stems, 0);
  ASSERT_EQ(h.roots.size(), 9u);
  EXPECT_EQ(h.roots[0].level, 1);
  EXPECT_EQ(h.roots[0].points.size(), 201u);
  EXPECT_EQ(b.s.points[h.roots[0].points.front()][2], 0);
  int laterals = 0;
  for (const HierarchyRoot& r : h.roots)
    laterals += r.level == 2;
  EXPECT_EQ(laterals, 8);
  EXPECT_NEAR(h.growth[2], 1, 1e-12);
}

TEST(RootArchitecture, MultipleTillers)
{
  // Two thick stems, 100 apart, each with nodal roots; a thin root joins them.
  Builder b;
  std::vector<std::vector<int32_t>> stems;
  for (double x : { 0.0, 100.0 })
  {
    std::vector<int32_t> stem{ b.point({ x, 0, 0 }, 8) };
    for (int z = 1; z <= 80; ++z)
      stem.push_back(b.point({ x, 0, double(z) }, 8));
    b.s.polylines.push_back(stem);
    for (int k = 0; k < 3; ++k)
    {
      const double a = 2 * kPi * k / 3 + 0.3;
      b.line(stem[40], { 0.8 * std::cos(a), 0.8 * std::sin(a), 0.6 }, 60, 1);
    }
    stems.push_back(stem);
  }
  b.line(stems[0][80], { 1, 0, 0 }, 100, 0.8);
  b.s.polylines.back().back() = stems[1][80];
  b.s.points.pop_back();
  b.s.radius.pop_back();
  HierarchyParameters p;
  p.stem.multipleTillers = true;
  const CycleBreakingResult cb = breakCycles(b.s, {});
  const HierarchyResult h = computeHierarchy(cb.tree, p);
  EXPECT_EQ(h.stems, 2);
  int nodal = 0;
  for (const HierarchyRoot& r : h.roots)
    nodal += r.level == 1;
  EXPECT_GE(nodal, 6);
  const HierarchyResult single = computeHierarchy(cb.tree, {});
  EXPECT_EQ(single.stems, 1);
}

TEST(RootArchitecture, BadInput)
{
  RootSkeleton empty;
  EXPECT_THROW(breakCycles(empty, {}), std::invalid_argument);
  EXPECT_THROW(computeHierarchy(empty, {}), std::invalid_argument);
  Crown crown = makeCrown();
  RootSkeleton nan = crown.skeleton;
  nan.radius[5] = std::nan("");
  EXPECT_THROW(breakCycles(nan, {}), std::invalid_argument);
  RootSkeleton flat = crown.skeleton;
  for (double& r : flat.radius)
    r = 1; // no thick part
  EXPECT_THROW(computeHierarchy(flat, {}), std::invalid_argument);
  HierarchyParameters bad;
  bad.stem.lowerFraction = 0.95;
  EXPECT_THROW(computeHierarchy(crown.skeleton, bad), std::invalid_argument);
  CycleBreakingParameters negative;
  negative.lambda = -1;
  EXPECT_THROW(breakCycles(crown.skeleton, negative), std::invalid_argument);
}

// Results do not depend on the scale of the scan (world units everywhere):
// the crown at 0.1 mm per unit gives the same hierarchy and scaled traits.
TEST(RootArchitecture, ScaleInvariance)
{
  const Crown crown = makeCrown();
  RootSkeleton scaled = crown.skeleton;
  for (auto& p : scaled.points)
    for (double& c : p)
      c *= 0.1;
  for (double& r : scaled.radius)
    r *= 0.1;
  const HierarchyResult a = computeHierarchy(crown.skeleton, {}), b = computeHierarchy(scaled, {});
  EXPECT_EQ(a.level, b.level);
  const TraitsResult ta = computeRootTraits(crown.skeleton, a), tb = computeRootTraits(scaled, b);
  EXPECT_NEAR(tb.global.totalLength, 0.1 * ta.global.totalLength, 1e-9);
  EXPECT_NEAR(tb.global.convexHullVolume, 1e-3 * ta.global.convexHullVolume, 1e-9 * ta.global.convexHullVolume);
}

TEST(ConvexHull, VolumesOfKnownShapes)
{
  std::vector<Point3> cube;
  for (int x = 0; x <= 4; ++x)
    for (int y = 0; y <= 4; ++y)
      for (int z = 0; z <= 4; ++z)
        cube.push_back({ double(x), double(y), double(z) }); // interior and coplanar points too
  EXPECT_NEAR(convexHullVolume(cube), 64, 1e-9);
  std::mt19937 rng(2);
  std::normal_distribution<double> normal;
  std::vector<Point3> sphere;
  for (int i = 0; i < 5000; ++i)
  {
    Point3 p{ normal(rng), normal(rng), normal(rng) };
    const double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    sphere.push_back({ 5 * p[0] / n, 5 * p[1] / n, 5 * p[2] / n });
  }
  EXPECT_NEAR(convexHullVolume(sphere), 4.0 / 3 * kPi * 125, 0.01 * 4.0 / 3 * kPi * 125);
  EXPECT_EQ(convexHullVolume({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 } }), 0); // flat
  EXPECT_NEAR(diameter2D({ { 0, 0 }, { 3, 4 }, { 1, 1 }, { 2, 0 } }), 5, 1e-12);
}

TEST(RootTraits, SegmentationVolumeAndAreaOfBalls)
{
  for (double radius : { 8.0, 12.0, 20.0 })
  {
    const int n = static_cast<int>(2 * radius) + 5;
    const GridDims d{ n, n, n };
    std::vector<uint8_t> mask(d.voxelCount(), 0);
    const double c = (n - 1) / 2.0;
    for (int64_t z = 0; z < n; ++z)
      for (int64_t y = 0; y < n; ++y)
        for (int64_t x = 0; x < n; ++x)
          mask[d.index(x, y, z)] = (x - c) * (x - c) + (y - c) * (y - c) + (z - c) * (z - c) <= radius * radius;
    const double spacing[3] = { 0.5, 0.5, 0.5 };
    GlobalTraits g;
    measureSegmentation(mask.data(), d, spacing, g);
    const double r = 0.5 * radius;
    EXPECT_NEAR(g.volume, 4.0 / 3 * kPi * r * r * r, 0.03 * 4.0 / 3 * kPi * r * r * r) << radius;
    EXPECT_NEAR(g.surfaceArea, 4 * kPi * r * r, 0.03 * 4 * kPi * r * r) << radius;
    std::printf("ball of radius %g voxels: volume %+.2f %%, area %+.2f %%\n", radius,
      100 * (g.volume / (4.0 / 3 * kPi * r * r * r) - 1), 100 * (g.surfaceArea / (4 * kPi * r * r) - 1));
  }
}

// Nor on the orientation of the scan: the crown with its stem along -x (and
// tilted) gives the same hierarchy and the same angles.
TEST(RootArchitecture, OrientationInvariance)
{
  const Crown crown = makeCrown();
  RootSkeleton turned = crown.skeleton;
  // z -> -x, x -> y, y -> z, then a 20 degree tilt about z.
  const double c = std::cos(0.349), s = std::sin(0.349);
  for (auto& p : turned.points)
  {
    const Point3 q{ -p[2], p[0], p[1] };
    p = { c * q[0] - s * q[1], s * q[0] + c * q[1], q[2] + 1000 };
  }
  const HierarchyResult a = computeHierarchy(crown.skeleton, {}), b = computeHierarchy(turned, {});
  EXPECT_EQ(a.level, b.level);
  EXPECT_NEAR(b.growth[0], -c, 1e-9);
  EXPECT_NEAR(b.growth[1], -s, 1e-9);
  const TraitsResult ta = computeRootTraits(crown.skeleton, a), tb = computeRootTraits(turned, b);
  ASSERT_EQ(ta.roots.size(), tb.roots.size());
  for (size_t k = 0; k < ta.roots.size(); ++k)
  {
    // acos near 0 turns rounding into sqrt(2 x 1e-16) rad, about 1e-6 degrees.
    // A stem has no angles (NaN) in either orientation.
    if (ta.roots[k].level == 0)
      EXPECT_TRUE(std::isnan(ta.roots[k].emergenceAngle) && std::isnan(tb.roots[k].emergenceAngle));
    else
      EXPECT_NEAR(ta.roots[k].emergenceAngle, tb.roots[k].emergenceAngle, 1e-5);
    EXPECT_NEAR(ta.roots[k].length, tb.roots[k].length, 1e-9);
  }
  EXPECT_NEAR(ta.global.width, tb.global.width, 1e-6);
  EXPECT_NEAR(ta.global.depth, tb.global.depth, 1e-9);
}
