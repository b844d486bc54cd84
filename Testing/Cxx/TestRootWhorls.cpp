// Whorls and the soil plane on root skeletons built in code, whose whorls
// and soil line follow from their construction.
#include "RootHierarchy.h"
#include "RootTraits.h"
#include "RootWhorls.h"
#include "SoilPlane.h"
#include "StemAxis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace toporoot;

namespace
{
constexpr double kPi = 3.14159265358979323846;

struct Crown
{
  RootSkeleton s;
  std::vector<double> nodes;             // whorl node heights (z), top to bottom
  std::vector<std::vector<double>> exits; // per whorl: where its roots leave the stem (z)
  int32_t point(const Point3& p, double r)
  {
    s.points.push_back(p);
    s.radius.push_back(r);
    return s.pointCount() - 1;
  }
  std::vector<int32_t> line(int32_t from, const Point3& d, int length, double r)
  {
    std::vector<int32_t> ids{ from };
    for (int t = 1; t <= length; ++t)
    {
      const Point3& a = s.points[from];
      ids.push_back(this->point({ a[0] + t * d[0], a[1] + t * d[1], a[2] + t * d[2] }, r));
    }
    s.polylines.push_back(ids);
    return ids;
  }
};

constexpr double kStemRadius = 10, kSoil = 80;

// A stem along +z (the growth direction; radius 10, 160 long, top at z = 0);
// whorls of four nodal roots (radius 1.5) at z = 30, 36, 60 and 100, leaving
// at 40, 50 and 60 degrees to the stem: their exits from the stem's surface
// (10 cot theta below the node: 5.8 to 11.9) overlap between the first two
// whorls, 0.6 stem radii apart. Roots bear horizontal first-order laterals
// every 4 along them, only below the soil (z >= 80) and beyond the stem
// region.
Crown makeCrown()
{
  Crown c;
  std::vector<int32_t> stem;
  for (int z = 0; z <= 160; ++z)
    stem.push_back(c.point({ 0, 0, double(z) }, kStemRadius));
  c.s.polylines.push_back(stem);
  const double angles[4] = { 40, 50, 60, 45 };
  int whorlIndex = 0;
  for (int z0 : { 30, 36, 60, 100 })
  {
    c.nodes.push_back(z0);
    c.exits.emplace_back();
    for (int k = 0; k < 4; ++k)
    {
      const double theta = angles[(k + whorlIndex) % 4] * kPi / 180, a = k * kPi / 2 + whorlIndex * 0.4;
      const Point3 d{ std::sin(theta) * std::cos(a), std::sin(theta) * std::sin(a), std::cos(theta) };
      const std::vector<int32_t> nodal = c.line(stem[static_cast<size_t>(z0)], d, 130, 1.5);
      c.exits.back().push_back(z0 + kStemRadius / std::tan(theta));
      const Point3 h{ -std::sin(a), std::cos(a), 0 };
      for (size_t t = 36; t + 10 < nodal.size(); t += 4)
        if (c.s.points[nodal[t]][2] >= kSoil)
          c.line(nodal[t], h, 12, 0.4);
    }
    ++whorlIndex;
  }
  return c;
}

double mean(const std::vector<double>& v)
{
  double m = 0;
  for (double x : v)
    m += x / static_cast<double>(v.size());
  return m;
}
} // namespace

TEST(StemAxis, HeightsAndPointsAlongABentPath)
{
  RootSkeleton s;
  for (const Point3& p : { Point3{ 0, 0, 0 }, Point3{ 0, 0, 10 }, Point3{ 10, 0, 10 } })
  {
    s.points.push_back(p);
    s.radius.push_back(p[0] + 1);
  }
  const StemAxis axis(s, { 0, 1, 2 });
  double d = 0;
  EXPECT_DOUBLE_EQ(axis.heightOf({ 3, 0, 4 }, &d), 4);
  EXPECT_DOUBLE_EQ(d, 3);
  EXPECT_DOUBLE_EQ(axis.heightOf({ 4, 0, 12 }), 14);
  EXPECT_DOUBLE_EQ(axis.length(), 20);
  EXPECT_DOUBLE_EQ(axis.pointAt(15)[0], 5);
  EXPECT_DOUBLE_EQ(axis.pointAt(99)[0], 10);
  EXPECT_DOUBLE_EQ(axis.radius(), 1);
}

TEST(RootWhorls, NodesSeparateWhorlsWhoseExitsOverlap)
{
  const Crown c = makeCrown();
  const HierarchyResult h = computeHierarchy(c.s, {});
  ASSERT_EQ(h.stems, 1);
  const TraitsResult t = computeRootTraits(c.s, h);
  // The construction's claim: the exits of the first two whorls overlap.
  ASSERT_GT(*std::max_element(c.exits[0].begin(), c.exits[0].end()),
    *std::min_element(c.exits[1].begin(), c.exits[1].end()));
  const WhorlResult w = computeWhorls(c.s, h, t.roots);
  ASSERT_EQ(w.whorls.size(), 4u);
  for (size_t i = 0; i < 4; ++i)
  {
    const Whorl& whorl = w.whorls[i];
    EXPECT_EQ(whorl.number, static_cast<int32_t>(i) + 1);
    EXPECT_EQ(whorl.nodalRoots, 4);
    EXPECT_NEAR(whorl.nodeHeight, c.nodes[i], 1.0) << "whorl " << i + 1;
    EXPECT_NEAR(whorl.height, mean(c.exits[i]), 1.0) << "whorl " << i + 1;
    EXPECT_NEAR(whorl.centroid[2], mean(c.exits[i]), 1.0);
    if (i + 1 < 4)
      EXPECT_NEAR(whorl.distanceToNext, mean(c.exits[i + 1]) - mean(c.exits[i]), 1.5);
    else
      EXPECT_TRUE(std::isnan(whorl.distanceToNext));
    // The emergence angles: 40, 50, 60 and 45 degrees, one each.
    EXPECT_NEAR(whorl.meanEmergenceAngle, 48.75, 3.0);
  }
  int nodal = 0;
  for (size_t k = 0; k < h.roots.size(); ++k)
  {
    if (h.roots[k].level == 1)
    {
      ++nodal;
      EXPECT_GE(w.whorlOf[k], 1);
      EXPECT_NEAR(w.nodeHeight[k], c.nodes[static_cast<size_t>(w.whorlOf[k] - 1)], 1.5);
    }
    else
      EXPECT_EQ(w.whorlOf[k], -1);
  }
  EXPECT_EQ(nodal, 16);
  // A kernel wider than the first two whorls' spacing (0.6 stem radii) merges them.
  WhorlParameters wide;
  wide.bandwidthFactor = 0.7;
  EXPECT_EQ(computeWhorls(c.s, h, t.roots, wide).whorls.size(), 3u);
}

TEST(RootWhorls, AMixtureFindsTheWhorlsWithoutAWidth)
{
  // The same four whorls of four, from the nodes alone.
  const Crown c = makeCrown();
  const HierarchyResult h = computeHierarchy(c.s, {});
  const TraitsResult t = computeRootTraits(c.s, h);
  WhorlParameters mixture;
  mixture.clustering = WhorlClustering::Mixture;
  const WhorlResult w = computeWhorls(c.s, h, t.roots, mixture);
  ASSERT_EQ(w.whorls.size(), 4u);
  for (size_t i = 0; i < 4; ++i)
  {
    EXPECT_EQ(w.whorls[i].nodalRoots, 4) << "whorl " << i + 1;
    EXPECT_NEAR(w.whorls[i].nodeHeight, c.nodes[i], 1.0) << "whorl " << i + 1;
  }
  // Unlike the modes, it needs no width: at any bandwidth the answer is the same.
  WhorlParameters wide = mixture;
  wide.bandwidthFactor = 0.7;
  EXPECT_EQ(computeWhorls(c.s, h, t.roots, wide).whorls.size(), 4u);
}

TEST(RootWhorls, AGivenAssignmentIsDescribedTopToBottom)
{
  const Crown c = makeCrown();
  const HierarchyResult h = computeHierarchy(c.s, {});
  const TraitsResult t = computeRootTraits(c.s, h);
  const WhorlResult found = computeWhorls(c.s, h, t.roots);
  // The same whorls numbered bottom to top, and one root left out.
  std::vector<int32_t> given(found.whorlOf.size(), -1);
  for (size_t k = 0; k < given.size(); ++k)
    if (found.whorlOf[k] > 0)
      given[k] = 10 - found.whorlOf[k];
  size_t dropped = 0;
  while (given[dropped] < 0)
    ++dropped;
  given[dropped] = -1;
  const WhorlResult described = describeWhorls(c.s, h, t.roots, given);
  ASSERT_EQ(described.whorls.size(), 4u);
  EXPECT_EQ(described.whorls[0].nodalRoots + described.whorls[1].nodalRoots + described.whorls[2].nodalRoots +
      described.whorls[3].nodalRoots,
    15);
  for (size_t i = 0; i < 4; ++i)
    EXPECT_NEAR(described.whorls[i].nodeHeight, c.nodes[i], 1.0);
  EXPECT_EQ(described.whorlOf[dropped], -1);
  EXPECT_THROW(describeWhorls(c.s, h, t.roots, std::vector<int32_t>(3, 1)), std::invalid_argument);
  EXPECT_THROW(computeWhorls(c.s, h, std::vector<RootTraitRow>(2)), std::invalid_argument);
}

TEST(SoilPlane, FoundWhereLateralsStart)
{
  const Crown c = makeCrown();
  const HierarchyResult h = computeHierarchy(c.s, {});
  const TraitsResult t = computeRootTraits(c.s, h);
  const SoilPlane plane = findSoilPlane(c.s, h, t.roots);
  ASSERT_TRUE(plane.found);
  EXPECT_FALSE(plane.given);
  EXPECT_GT(plane.laterals, 50);
  // Laterals leave their parents' surface 1.5 beyond the nodal axis, at
  // z >= 80: the plane within a fifth of a stem radius of 80, level.
  EXPECT_NEAR(plane.point[2], kSoil, 0.2 * kStemRadius);
  EXPECT_NEAR(std::hypot(plane.point[0], plane.point[1]), 0, 1e-9); // on the stem
  EXPECT_GT(plane.normal[2], std::cos(10 * kPi / 180));
  const WhorlResult w = computeWhorls(c.s, h, t.roots);
  EXPECT_EQ(aboveSoil(plane, w.whorls[0].centroid), 1);
  EXPECT_EQ(aboveSoil(plane, w.whorls[2].centroid), 1);
  EXPECT_EQ(aboveSoil(plane, w.whorls[3].centroid), 0);
}

TEST(SoilPlane, GivenByHandAndNotFoundWithoutLaterals)
{
  const SoilPlane given = givenSoilPlane({ 1, 2, 3 }, { 0, 0, -2 }, { 0, 0, 1 });
  EXPECT_TRUE(given.found && given.given);
  EXPECT_DOUBLE_EQ(given.normal[2], 1); // turned along the growth
  EXPECT_EQ(aboveSoil(given, { 0, 0, 2 }), 1);
  EXPECT_EQ(aboveSoil(given, { 0, 0, 4 }), 0);
  EXPECT_THROW(givenSoilPlane({ 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 1 }), std::invalid_argument);
  EXPECT_THROW(givenSoilPlane({ 0, NAN, 0 }, { 0, 0, 1 }, { 0, 0, 1 }), std::invalid_argument);
  EXPECT_EQ(aboveSoil(SoilPlane{}, { 0, 0, 0 }), -1);

  // Nodal roots only: no laterals, no plane.
  Crown c;
  std::vector<int32_t> stem;
  for (int z = 0; z <= 100; ++z)
    stem.push_back(c.point({ 0, 0, double(z) }, kStemRadius));
  c.s.polylines.push_back(stem);
  for (int k = 0; k < 4; ++k)
    c.line(stem[40], { std::cos(k * kPi / 2) * 0.8, std::sin(k * kPi / 2) * 0.8, 0.6 }, 80, 1.5);
  const HierarchyResult h = computeHierarchy(c.s, {});
  const TraitsResult t = computeRootTraits(c.s, h);
  const SoilPlane none = findSoilPlane(c.s, h, t.roots);
  EXPECT_FALSE(none.found);
  EXPECT_EQ(none.laterals, 0);
  EXPECT_EQ(computeWhorls(c.s, h, t.roots).whorls.size(), 1u);
}
