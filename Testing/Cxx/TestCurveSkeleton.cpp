// Curve skeleton: topology equal to the shape's, geometry on the axis.
#include "AnalyticShapes.h"
#include "BettiNumbers.h"
#include "ConnectedComponents.h"
#include "CurveSkeleton.h"
#include "RootPhantom.h"
#include "SimplePoint.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace toporoot;
using shapes::BinaryVolume;

namespace
{
const double kUnit[3] = { 1, 1, 1 };
const double kZero[3] = { 0, 0, 0 };

Skeleton skeletonOf(const BinaryVolume& v, SkeletonParameters p = {})
{
  return computeCurveSkeleton(v.data(), v.dims, kUnit, kZero, p, nullptr);
}

// Union of balls of radius r centred on the samples of a curve: a tube with
// rounded ends, whose medial axis is the curve.
template <typename Curve>
void sweep(BinaryVolume& v, Curve&& curve, int samples, double r)
{
  for (int i = 0; i <= samples; ++i)
  {
    const auto c = curve(static_cast<double>(i) / samples);
    const int64_t x0 = static_cast<int64_t>(std::floor(c[0] - r)), x1 = static_cast<int64_t>(std::ceil(c[0] + r));
    const int64_t y0 = static_cast<int64_t>(std::floor(c[1] - r)), y1 = static_cast<int64_t>(std::ceil(c[1] + r));
    const int64_t z0 = static_cast<int64_t>(std::floor(c[2] - r)), z1 = static_cast<int64_t>(std::ceil(c[2] + r));
    for (int64_t z = z0; z <= z1; ++z)
      for (int64_t y = y0; y <= y1; ++y)
        for (int64_t x = x0; x <= x1; ++x)
          if (v.dims.contains(x, y, z) &&
            (x - c[0]) * (x - c[0]) + (y - c[1]) * (y - c[1]) + (z - c[2]) * (z - c[2]) <= r * r)
            v.at(x, y, z) = 1;
  }
}

// Cavities filled: the skeleton theorem below is for cavity-free shapes.
void fillCavities(BinaryVolume& v, Connectivity c)
{
  const ConnectedComponents background(v.data(), v.dims, false, dualConnectivity(c), true);
  const auto labels = background.labels();
  for (size_t i = 0; i < labels.size(); ++i)
    if (labels[i] > 0)
      v.voxels[i] = 1;
}
} // namespace

TEST(CurveSkeleton, StraightCylinderIsOneCentredBranch)
{
  BinaryVolume v({ 50, 21, 21 });
  v.paint([](double x, double y, double z) {
    return x >= 3 && x <= 46 && (y - 10) * (y - 10) + (z - 10) * (z - 10) <= 16.0;
  });
  const Skeleton s = skeletonOf(v);
  ASSERT_EQ(s.branches.size(), 1u);
  EXPECT_EQ(s.ends, 2);
  EXPECT_EQ(s.junctions, 0);
  EXPECT_EQ(s.components, 1);
  EXPECT_EQ(s.cycles, 0);
  // Away from the flat caps (where the medial axis fans out to the rim and the
  // curve follows one fan line), the centreline is on the axis.
  int interior = 0;
  for (size_t i = 0; i < s.points.size(); ++i)
  {
    const auto& p = s.points[i];
    if (p[0] < 3 + 4 || p[0] > 46 - 4)
      continue;
    EXPECT_LE(std::hypot(p[1] - 10, p[2] - 10), 0.5) << "x = " << p[0];
    EXPECT_NEAR(s.radius[i], 4.0, 0.4) << "x = " << p[0];
    ++interior;
  }
  EXPECT_GT(interior, 30);
}

TEST(CurveSkeleton, YOfThreeTubesHasOneJunction)
{
  BinaryVolume v({ 60, 60, 16 });
  const double cx = 30, cy = 30, z = 8;
  for (double angle : { 0.0, 2.0944, 4.18879 })
  {
    sweep(v, [&](double t) {
      return std::array<double, 3>{ cx + t * 24 * std::cos(angle), cy + t * 24 * std::sin(angle), z };
    }, 200, 3.0);
  }
  const Skeleton s = skeletonOf(v);
  EXPECT_EQ(s.junctions, 1);
  EXPECT_EQ(s.ends, 3);
  EXPECT_EQ(s.branches.size(), 3u);
  EXPECT_EQ(s.cycles, 0);
}

TEST(CurveSkeleton, BumpySurfaceGrowsNoLongBranch)
{
  // Tubes of radius 5 whose surface moves by a random -1..+1 voxel, varying
  // smoothly over 2 voxels along the tube and over 8 sectors around it.
  const double r = 5.0;
  const int cell = 2, sectors = 8;
  int extraLongBranches = 0;
  for (int trial = 0; trial < 10; ++trial)
  {
    std::mt19937 rng(500 + trial); // not the seeds the default ratio was chosen on
    std::uniform_real_distribution<double> u(-1, 1);
    const int cells = 70 / cell + 2;
    std::vector<double> grid(cells * sectors);
    for (double& g : grid)
      g = u(rng);
    auto bump = [&](double x, double angle) {
      const double fx = x / cell, fs = angle / (2 * M_PI) * sectors;
      const int ix = static_cast<int>(fx), is = static_cast<int>(fs);
      const double ax = fx - ix, as = fs - is;
      auto g = [&](int i, int s) { return grid[std::min(i, cells - 1) * sectors + s % sectors]; };
      return (1 - ax) * ((1 - as) * g(ix, is) + as * g(ix, is + 1)) +
        ax * ((1 - as) * g(ix + 1, is) + as * g(ix + 1, is + 1));
    };
    BinaryVolume v({ 70, 25, 25 });
    v.paint([&](double x, double y, double z) {
      if (x < 5 || x > 64)
        return false;
      return std::hypot(y - 12, z - 12) <= r + bump(x, std::atan2(z - 12, y - 12) + M_PI);
    });
    ASSERT_EQ(computeBettiNumbers(v.data(), v.dims, Connectivity::TwentySix), (BettiNumbers{ 1, 0, 0, 1 }));
    const Skeleton s = skeletonOf(v);
    EXPECT_EQ(s.components, 1);
    EXPECT_EQ(s.cycles, 0);
    int longOnes = 0;
    for (double length : s.branchLength)
      longOnes += length > r;
    EXPECT_GE(longOnes, 1);
    extraLongBranches += longOnes - 1;
  }
  // No branch besides the main one is longer than the radius.
  EXPECT_EQ(extraLongBranches, 0);
}

TEST(CurveSkeleton, HelixLength)
{
  const double R = 12, pitch = 20, turns = 2, r = 2.5;
  BinaryVolume v({ 36, 36, 52 });
  sweep(v, [&](double t) {
    const double a = 2 * M_PI * turns * t;
    return std::array<double, 3>{ 17.5 + R * std::cos(a), 17.5 + R * std::sin(a), 6 + pitch * turns * t };
  }, 4000, r);
  const Skeleton s = skeletonOf(v);
  ASSERT_EQ(s.branches.size(), 1u);
  const double expected = turns * std::sqrt(std::pow(2 * M_PI * R, 2) + pitch * pitch);
  EXPECT_NEAR(s.totalLength, expected, 0.03 * expected);
}

TEST(CurveSkeleton, TopologyOfTorusAndPiercedSlabs)
{
  for (Connectivity c : { Connectivity::TwentySix, Connectivity::Six })
  {
    BinaryVolume torus({ 40, 40, 16 });
    torus.paint(shapes::torus(19.5, 19.5, 7.5, 12, 4));
    SkeletonParameters p;
    p.connectivity = c;
    Skeleton s = skeletonOf(torus, p);
    EXPECT_EQ(s.components, 1);
    EXPECT_EQ(s.cycles, 1);
    for (int genus = 1; genus <= 3; ++genus)
    {
      s = skeletonOf(shapes::pierced(genus), p);
      EXPECT_EQ(s.components, 1) << genus;
      EXPECT_EQ(s.cycles, genus) << genus;
    }
  }
}

TEST(CurveSkeleton, TopologyOfRandomBlobs)
{
  std::mt19937 rng(8);
  int checked = 0;
  for (Connectivity c : { Connectivity::TwentySix, Connectivity::Six })
  {
    for (int trial = 0; trial < 25; ++trial)
    {
      // Blobs: random balls, unioned.
      BinaryVolume v({ 40, 36, 30 });
      std::uniform_real_distribution<double> u(0, 1);
      for (int k = 0; k < 14; ++k)
        v.paint(shapes::ball(4 + 32 * u(rng), 4 + 28 * u(rng), 4 + 22 * u(rng), 2.5 + 4 * u(rng)));
      for (int k = 0; k < 6; ++k)
        v.paint(shapes::ball(4 + 32 * u(rng), 4 + 28 * u(rng), 4 + 22 * u(rng), 1.5 + 2 * u(rng)), 0);
      fillCavities(v, c);
      const BettiNumbers b = computeBettiNumbers(v.data(), v.dims, c);
      ASSERT_EQ(b.b2, 0);
      SkeletonParameters p;
      p.connectivity = c;
      const Skeleton s = skeletonOf(v, p);
      EXPECT_EQ(s.components, b.b0) << "trial " << trial;
      EXPECT_EQ(s.cycles, b.b1) << "trial " << trial;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 50);
}

TEST(CurveSkeleton, SmallAndDegenerateInputs)
{
  BinaryVolume one({ 5, 5, 5 });
  one.at(2, 2, 2) = 1;
  Skeleton s = skeletonOf(one);
  EXPECT_EQ(s.components, 1);
  EXPECT_EQ(s.branches.size(), 0u);
  EXPECT_EQ(s.isolatedPoints.size(), 1u);
  EXPECT_EQ(s.points.size(), 1u);

  BinaryVolume full({ 12, 10, 8 });
  full.box(0, 0, 0, 11, 9, 7);
  s = skeletonOf(full);
  EXPECT_EQ(s.components, 1);
  EXPECT_EQ(s.cycles, 0);

  BinaryVolume empty({ 6, 6, 6 });
  EXPECT_THROW(skeletonOf(empty), std::invalid_argument);

  SkeletonParameters bad;
  bad.pruneRatio = -1;
  EXPECT_THROW(skeletonOf(one, bad), std::invalid_argument);
}

TEST(CurveSkeleton, ThinningKeepsTopologyAndLeavesCurves)
{
  BinaryVolume v({ 30, 30, 20 });
  v.paint(shapes::torus(14.5, 14.5, 9.5, 8, 3.5));
  v.paint(shapes::ball(14.5, 14.5, 9.5, 3));
  std::vector<uint8_t> mask = v.voxels;
  const std::vector<float> d2 = [&] {
    std::vector<float> out(mask.size(), 1.f);
    return out;
  }();
  thinToCurves(mask, d2, v.dims, Connectivity::TwentySix, ProgressRange(nullptr, 0, 1));
  EXPECT_EQ(computeBettiNumbers(mask.data(), v.dims, Connectivity::TwentySix),
    computeBettiNumbers(v.data(), v.dims, Connectivity::TwentySix));
  // Every remaining voxel is an end point or not simple.
  for (int64_t z = 0; z < v.dims.nz; ++z)
    for (int64_t y = 0; y < v.dims.ny; ++y)
      for (int64_t x = 0; x < v.dims.nx; ++x)
      {
        if (!mask[v.dims.index(x, y, z)])
          continue;
        const NeighbourhoodCode code = neighbourhoodCode(mask.data(), v.dims, x, y, z);
        const int neighbours = __builtin_popcount(code & neighbourhood::kPunctured26);
        EXPECT_TRUE(neighbours <= 1 || !isSimple26(code));
      }
}

TEST(CurveSkeleton, SyntheticRootLengthAndTopology)
{
  RootPhantomParameters p;
  p.size = 160;
  p.seed = 3;
  p.nodalRoots = 8;
  p.lateralsPerNodal = 3;
  const RootPhantom phantom = makeRootPhantom(p);
  ASSERT_GT(phantom.roots.size(), 10u);
  const BettiNumbers b = computeBettiNumbers(phantom.mask.data(), phantom.dims, Connectivity::TwentySix);
  const Skeleton s = computeCurveSkeleton(phantom.mask.data(), phantom.dims, kUnit, kZero, {}, nullptr);
  if (b.b2 == 0)
  {
    EXPECT_EQ(s.components, b.b0);
    EXPECT_EQ(s.cycles, b.b1);
  }
  EXPECT_NEAR(s.totalLength, phantom.totalLength(), 0.05 * phantom.totalLength());
}
