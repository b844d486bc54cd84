// Root identity on skeletons built in code: which child continues a root at
// a junction, and crossing roots passing over each other, where the answer
// follows from the construction; and what tells a user which result to
// believe (the plateau of a threshold sweep, the warnings).
#include "AnalysisWarnings.h"
#include "CycleBreaking.h"
#include "PointGraph.h"
#include "RootHierarchy.h"
#include "ThresholdPlateau.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace toporoot;

namespace
{
constexpr double kPi = 3.14159265358979323846;

struct Builder
{
  RootSkeleton s;
  int32_t point(const Point3& p, double r)
  {
    s.points.push_back(p);
    s.radius.push_back(r);
    return s.pointCount() - 1;
  }
  /// A polyline from existing point `from` through `steps` unit steps along
  /// unit `d`, turning by `bend` (a vector added to the direction per step).
  std::vector<int32_t> line(int32_t from, Point3 d, int steps, double r, const Point3& bend = { 0, 0, 0 })
  {
    std::vector<int32_t> ids{ from };
    Point3 x = this->s.points[from];
    for (int t = 1; t <= steps; ++t)
    {
      x = add(x, d);
      ids.push_back(this->point(x, r));
      d = unit(add(d, bend));
    }
    this->s.polylines.push_back(ids);
    return ids;
  }
  /// From existing point `from` in unit steps towards `to`, stopping a step
  /// short of it (not on the polyline yet: the caller adds the last point).
  std::vector<int32_t> towards(int32_t from, const Point3& to, double r)
  {
    std::vector<int32_t> ids{ from };
    const Point3 start = this->s.points[from];
    const int steps = static_cast<int>(distance(start, to));
    for (int t = 1; t < steps; ++t)
      ids.push_back(this->point(add(start, scaled(subtract(to, start), double(t) / steps)), r));
    return ids;
  }
  std::vector<int32_t> stem(int length, double r)
  {
    const int32_t top = this->point({ 0, 0, 0 }, r);
    return this->line(top, { 0, 0, 1 }, length, r);
  }
};

Point3 direction(double polarDegrees, double azimuthDegrees)
{
  const double t = polarDegrees * kPi / 180, a = azimuthDegrees * kPi / 180;
  return { std::sin(t) * std::cos(a), std::sin(t) * std::sin(a), std::cos(t) };
}

// Whether, after cycle breaking with or without passing crossings over,
// the two roots reaching the tips of `aOut` and `cOut` are whole nodal
// roots from their bases (`a`, `c`) to those tips.
bool bothWhole(const RootSkeleton& s, bool passOver, const std::vector<int32_t>& a, const std::vector<int32_t>& aOut,
  const std::vector<int32_t>& c, const std::vector<int32_t>& cOut, int64_t& crossings)
{
  CycleBreakingParameters cp;
  cp.passOverCrossings = passOver;
  const CycleBreakingResult cb = breakCycles(s, cp);
  crossings = cb.crossingsPassedOver;
  const HierarchyResult h = computeHierarchy(cb.tree, {});
  return h.level[aOut.back()] == 1 && h.level[cOut.back()] == 1 && h.rootId[aOut.back()] == h.rootId[a[20]] &&
    h.rootId[cOut.back()] == h.rootId[c[20]];
}

HierarchyResult hierarchyOf(const RootSkeleton& s, ContinuationRule rule)
{
  HierarchyParameters p;
  p.continuation.rule = rule;
  return computeHierarchy(s, p);
}
} // namespace

// A nodal root with a long lateral near its tip that bends down and carries
// laterals of its own, so it is deeper than what is left of the nodal root
// and reaches farther: the thesis' rule continues the nodal root into it,
// the geometric rule keeps the nodal root straight on to its own tip.
TEST(RootContinuation, ALateralReachingBeyondItsParentStaysALateral)
{
  Builder b;
  const std::vector<int32_t> stem = b.stem(60, 8);
  const std::vector<int32_t> nodal = b.line(stem[30], direction(60, 0), 100, 1.5);
  const std::vector<int32_t> lateral = b.line(nodal[80], direction(90, 90), 120, 0.5, { 0, 0, 0.02 });
  for (int t : { 30, 60, 90 })
    b.line(lateral[t], direction(90, 0), 12, 0.3);
  ASSERT_EQ(PointGraph(b.s).topology().cycles, 0);

  const HierarchyResult geometry = hierarchyOf(b.s, ContinuationRule::Geometry);
  EXPECT_EQ(geometry.level[nodal.back()], 1);
  EXPECT_EQ(geometry.rootId[nodal.back()], geometry.rootId[nodal[50]]);
  EXPECT_EQ(geometry.level[lateral.back()], 2);
  EXPECT_EQ(geometry.levels, 3);

  const HierarchyResult reach = hierarchyOf(b.s, ContinuationRule::Reach);
  EXPECT_EQ(reach.level[lateral.back()], 1);
  EXPECT_EQ(reach.rootId[lateral.back()], reach.rootId[nodal[50]]);
  EXPECT_EQ(reach.level[nodal.back()], 2);
}

// The voxel graph often splits a branching into two junctions a voxel or
// two apart: the root arrives at J1, a short piece leads to J2, where the
// root goes on beside a thin spur that points the way the short piece does;
// a thin lateral leaves J1. The root must go through the short piece and on
// along itself, not into the spur nor the lateral.
TEST(RootContinuation, JunctionsSplitByTheVoxelGraphAreOneDecision)
{
  Builder b;
  const std::vector<int32_t> stem = b.stem(60, 8);
  const Point3 d = direction(60, 0);
  const std::vector<int32_t> in = b.line(stem[30], d, 50, 1.5);
  const int32_t j1 = in.back();
  // The short piece: 1.2 long, 50 degrees off the root's axis.
  const Point3 off = unit(add(d, scaled(direction(90, 90), 1.2)));
  const int32_t j2 = b.point(add(b.s.points[j1], scaled(off, 1.2)), 1.5);
  b.s.polylines.push_back({ j1, j2 });
  const std::vector<int32_t> spur = b.line(j2, off, 8, 0.5);
  const std::vector<int32_t> on = b.line(j2, d, 60, 1.5);
  const std::vector<int32_t> lateral = b.line(j1, direction(90, -90), 30, 0.4);
  ASSERT_EQ(PointGraph(b.s).topology().cycles, 0);

  const HierarchyResult h = hierarchyOf(b.s, ContinuationRule::Geometry);
  EXPECT_EQ(h.rootId[on.back()], h.rootId[in[30]]);
  EXPECT_EQ(h.level[on.back()], 1);
  EXPECT_EQ(h.level[spur.back()], 2);
  EXPECT_EQ(h.level[lateral.back()], 2);
}

// Many nodal roots, each with laterals at random places whose lengths are
// drawn up to twice what is left of the parent (so many reach beyond its
// tip) and which carry laterals of their own, and a random wander of every
// direction: the geometric rule keeps every nodal root whole from the stem
// to its tip; the thesis' rule loses most of them to a lateral.
TEST(RootContinuation, NodalRootsStayWholeOnRandomCrowns)
{
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  Builder b;
  const std::vector<int32_t> stem = b.stem(120, 8);
  std::vector<std::vector<int32_t>> nodal;
  for (int k = 0; k < 60; ++k)
  {
    const Point3 bend{ 0.01 * (u(rng) - 0.5), 0.01 * (u(rng) - 0.5), 0.004 };
    nodal.push_back(b.line(stem[20 + k % 90], direction(55 + 20 * u(rng), 6 * k), 120, 1.5, bend));
    for (int t = 15 + static_cast<int>(10 * u(rng)); t < 110; t += 8 + static_cast<int>(10 * u(rng)))
    {
      const int left = 120 - t;
      const int length = 4 + static_cast<int>(2 * left * u(rng));
      const Point3 sideways = direction(70 + 40 * u(rng), 360 * u(rng));
      const std::vector<int32_t> lateral = b.line(nodal.back()[t], sideways, length, 0.5, { 0, 0, 0.01 });
      for (int s = 6; s + 4 < length; s += 10)
        b.line(lateral[s], direction(90, 360 * u(rng)), 5, 0.3);
    }
  }
  ASSERT_EQ(PointGraph(b.s).topology().cycles, 0);
  auto wholeNodalRoots = [&](ContinuationRule rule) {
    const HierarchyResult h = hierarchyOf(b.s, rule);
    int whole = 0;
    for (const auto& n : nodal)
      whole += h.level[n.back()] == 1 && h.rootId[n.back()] == h.rootId[n[20]];
    return whole;
  };
  EXPECT_EQ(wholeNodalRoots(ContinuationRule::Geometry), 60);
  EXPECT_LT(wholeNodalRoots(ContinuationRule::Reach), 30);
}

// Two nodal roots whose paths cross far from the stem, fused at the
// crossing as an image fuses them: the skeleton has a junction with four
// arms in two straight pairs there, once as one junction and once as two
// junctions a unit apart (as the voxel graph often makes them). One root
// passes over the other, so both stay whole nodal roots; without it the
// spanning tree breaks the cycle at a root's base and that root hangs from
// the other.
TEST(RootCrossings, CrossingRootsBothStayWhole)
{
  for (bool split : { false, true })
  {
    Builder b;
    const std::vector<int32_t> stem = b.stem(60, 8);
    // Root A leaves at azimuth 0 going out along +x and bends towards +y;
    // root B leaves at azimuth 90 going along +y, bending towards +x: both
    // pass through the point X, where they cross at about 90 degrees.
    const Point3 x{ 40, 40, 45 };
    std::vector<int32_t> a = b.towards(stem[20], x, 1.5);
    std::vector<int32_t> c = b.towards(stem[40], x, 1.5);
    int32_t xa = b.point(x, 1.5), xc = xa;
    if (split)
      xc = b.point(add(x, { 0.7, 0.7, 0 }), 1.5);
    a.push_back(xa);
    c.push_back(xc);
    b.s.polylines.push_back(a);
    b.s.polylines.push_back(c);
    if (split)
      b.s.polylines.push_back({ xa, xc });
    const Point3 da = unit(subtract(x, b.s.points[a.front()])), dc = unit(subtract(x, b.s.points[c.front()]));
    const std::vector<int32_t> aOut = b.line(split ? xc : xa, da, 60, 1.5);
    const std::vector<int32_t> cOut = b.line(xa, dc, 60, 1.5);
    for (int t : { 15, 35 })
    {
      b.line(a[t], direction(90, 90), 12, 0.4);
      b.line(cOut[t], direction(0, 0), 12, 0.4);
    }
    ASSERT_EQ(PointGraph(b.s).topology().cycles, 1);

    for (bool passOver : { true, false })
    {
      int64_t crossings = 0;
      EXPECT_EQ(bothWhole(b.s, passOver, a, aOut, c, cOut, crossings), passOver)
        << (split ? "two junctions" : "one junction");
      EXPECT_EQ(crossings, passOver ? 1 : 0);
    }
  }
}

// Two laterals leaving a nodal root at one point on opposite sides make a
// junction of four arms in two straight pairs too, but no cycle: passing
// either pair over would cut the laterals off, so nothing changes.
TEST(RootCrossings, OppositeLateralsAreNoCrossing)
{
  Builder b;
  const std::vector<int32_t> stem = b.stem(60, 8);
  const std::vector<int32_t> nodal = b.line(stem[30], direction(60, 0), 100, 1.5);
  const std::vector<int32_t> left = b.line(nodal[50], direction(90, 90), 30, 1.2);
  const std::vector<int32_t> right = b.line(nodal[50], direction(90, -90), 30, 1.2);
  const CycleBreakingResult cb = breakCycles(b.s, {});
  EXPECT_EQ(cb.crossingsPassedOver, 0);
  const HierarchyResult h = computeHierarchy(cb.tree, {});
  EXPECT_EQ(h.level[nodal.back()], 1);
  EXPECT_EQ(h.level[left.back()], 2);
  EXPECT_EQ(h.level[right.back()], 2);
}

// Two nodal roots that converge, run fused side by side for a stretch (one
// skeleton branch between a merge and a split junction) and part again:
// the stretch belongs to both, so the thinner passes over on a copy of it
// and both stay whole, each continuing on its own side.
TEST(RootCrossings, FusedStretchBelongsToBothRoots)
{
  Builder b;
  const std::vector<int32_t> stem = b.stem(60, 8);
  const Point3 y1{ 40, 0, 45 };
  const Point3 along = unit(Point3{ 1, 0, -0.4 });
  const Point3 y2 = add(y1, scaled(along, 8));
  // Both roots reach y1 from stem points 10 apart, 20 degrees apart.
  std::vector<int32_t> a = b.towards(stem[25], y1, 1.5), c = b.towards(stem[35], y1, 1.2);
  const int32_t j1 = b.point(y1, 1.8), j2 = b.point(y2, 1.8);
  a.push_back(j1);
  c.push_back(j1);
  b.s.polylines.push_back(a);
  b.s.polylines.push_back(c);
  std::vector<int32_t> fused{ j1 };
  for (int t = 1; t < 8; ++t)
    fused.push_back(b.point(add(y1, scaled(along, t)), 1.8));
  fused.push_back(j2);
  b.s.polylines.push_back(fused);
  // They part on either side of the stretch's direction, each going on the
  // way it came.
  const Point3 da = unit(subtract(y1, b.s.points[a.front()])), dc = unit(subtract(y1, b.s.points[c.front()]));
  const std::vector<int32_t> aOut = b.line(j2, da, 50, 1.5), cOut = b.line(j2, dc, 50, 1.2);
  ASSERT_EQ(PointGraph(b.s).topology().cycles, 1);

  for (bool passOver : { true, false })
  {
    int64_t crossings = 0;
    EXPECT_EQ(bothWhole(b.s, passOver, a, aOut, c, cOut, crossings), passOver);
    EXPECT_EQ(crossings, passOver ? 1 : 0);
  }
}

// The plateau of a threshold sweep: the longest run where nodal roots and
// length hold within 10 % of their medians (a count may be one off).
TEST(ThresholdPlateau, LongestStableRunAndItsMiddle)
{
  auto sweep = [](const std::vector<std::pair<double, double>>& values) {
    std::vector<SweepPoint> s;
    for (size_t i = 0; i < values.size(); ++i)
    {
      SweepPoint p;
      p.threshold = static_cast<double>(i);
      p.nodalRoots = values[i].first;
      p.totalLength = values[i].second;
      s.push_back(p);
    }
    return s;
  };
  // 21 / 32 / then a run of 43-47 with lengths within 10 %, then a jump.
  const Plateau a = findPlateau(sweep({ { 21, 800 }, { 32, 900 }, { 43, 1000 }, { 45, 1040 }, { 47, 980 },
    { 44, 1010 }, { 71, 1300 }, { 64, 1250 } }));
  ASSERT_TRUE(a.found);
  EXPECT_EQ(a.first, 2u);
  EXPECT_EQ(a.last, 5u);
  EXPECT_EQ(a.chosen, 3u);
  EXPECT_LE(a.nodalSpread, 0.1);
  // Eight nodal roots, then nine: one off is no change.
  const Plateau b = findPlateau(sweep({ { 9, 195 }, { 8, 207 }, { 8, 216 }, { 8, 52 }, { 8, 19 } }));
  ASSERT_TRUE(b.found);
  EXPECT_EQ(b.first, 0u);
  EXPECT_EQ(b.last, 2u);
  // Nothing holds for three thresholds in a row.
  EXPECT_FALSE(findPlateau(sweep({ { 10, 100 }, { 20, 200 }, { 40, 400 }, { 80, 800 } })).found);
  // A failed analysis breaks a run.
  std::vector<SweepPoint> c = sweep({ { 40, 100 }, { 40, 100 }, { 40, 100 }, { 40, 100 }, { 40, 100 } });
  c[2].failed = true;
  EXPECT_FALSE(findPlateau(c).found);
}

// Each doubt about an analysis is one sentence that says what to try, and
// a clean analysis has none.
TEST(AnalysisWarnings, EachDoubtIsASentence)
{
  AnalysisFigures clean;
  clean.shapeThreshold = 15;
  clean.neighbourhoodThreshold = 11;
  clean.kernelThreshold = 19;
  clean.integerScan = true;
  clean.lengthKept = 100;
  clean.roots = 40;
  EXPECT_TRUE(analysisWarnings(clean).empty());
  auto with = [&](auto change, const char* fragment) {
    AnalysisFigures f = clean;
    change(f);
    const std::vector<std::string> w = analysisWarnings(f);
    ASSERT_EQ(w.size(), 1u) << fragment;
    EXPECT_NE(w[0].find(fragment), std::string::npos) << w[0];
    EXPECT_EQ(w[0].back(), '.');
  };
  with([](AnalysisFigures& f) { f.bettiAfter = { 1, 77, 0 }; }, "77 handles");
  with([](AnalysisFigures& f) { f.timeLimitReached = true; }, "time limit");
  with([](AnalysisFigures& f) { f.kernelThreshold = 16; }, "one grey level above S");
  with([](AnalysisFigures& f) { f.neighbourhoodThreshold = 14; }, "one grey level below S");
  with([](AnalysisFigures& f) { f.lengthDropped = 20; f.componentsDropped = 12; }, "12 pieces");
  with([](AnalysisFigures& f) { f.stemTopAtBorder = true; }, "border");
  with([](AnalysisFigures& f) { f.growth = { 1, 0, 0 }; }, "sideways");
  with([](AnalysisFigures& f) { f.roots = 0; }, "no roots");
  // A floating-point image has no grey levels: margins are not judged so.
  AnalysisFigures floats = clean;
  floats.integerScan = false;
  floats.kernelThreshold = 15.5;
  EXPECT_TRUE(analysisWarnings(floats).empty());
}
