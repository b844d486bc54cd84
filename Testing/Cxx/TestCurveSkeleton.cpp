// Curve skeleton: topology equal to the shape's, geometry on the axis.
#include "AnalyticShapes.h"
#include "BettiNumbers.h"
#include "ConnectedComponents.h"
#include "CurveSkeleton.h"
#include "RootPhantom.h"
#include "SimplePoint.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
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

// Random blobs: 14 balls unioned, 6 smaller ones carved out.
BinaryVolume randomBlobs(std::mt19937& rng)
{
  BinaryVolume v({ 40, 36, 30 });
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < 14; ++k)
    v.paint(shapes::ball(4 + 32 * u(rng), 4 + 28 * u(rng), 4 + 22 * u(rng), 2.5 + 4 * u(rng)));
  for (int k = 0; k < 6; ++k)
    v.paint(shapes::ball(4 + 32 * u(rng), 4 + 28 * u(rng), 4 + 22 * u(rng), 1.5 + 2 * u(rng)), 0);
  return v;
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
      BinaryVolume v = randomBlobs(rng);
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
  // A solid ring and, inside its hole, a ball; deletions in plain index order
  // (constant distance), so nothing but simple-point deletion shapes the result.
  BinaryVolume v({ 30, 30, 20 });
  v.paint(shapes::torus(14.5, 14.5, 9.5, 8, 3.5));
  v.paint(shapes::ball(14.5, 14.5, 9.5, 3));
  ASSERT_EQ(computeBettiNumbers(v.data(), v.dims, Connectivity::TwentySix), (BettiNumbers{ 2, 1, 0, 1 }));
  std::vector<uint8_t> mask = v.voxels;
  const std::vector<float> d2(mask.size(), 1.f);
  thinToCurves(mask, d2.data(), v.dims, Connectivity::TwentySix, ProgressRange(nullptr, 0, 1));
  EXPECT_EQ(computeBettiNumbers(mask.data(), v.dims, Connectivity::TwentySix),
    computeBettiNumbers(v.data(), v.dims, Connectivity::TwentySix));
  // Every remaining voxel is an end point or not simple, and the result is
  // one voxel thin: no 2 x 2 square of voxels in any axis plane (each of its
  // voxels would be simple), and about as many voxels as the ring is long
  // (circumference 50; a two-voxel-thick ring would need twice as many).
  int64_t voxels = 0;
  for (int64_t z = 0; z < v.dims.nz; ++z)
    for (int64_t y = 0; y < v.dims.ny; ++y)
      for (int64_t x = 0; x < v.dims.nx; ++x)
      {
        if (!mask[v.dims.index(x, y, z)])
          continue;
        ++voxels;
        const NeighbourhoodCode code = neighbourhoodCode(mask.data(), v.dims, x, y, z);
        const int neighbours = __builtin_popcount(code & neighbourhood::kPunctured26);
        EXPECT_TRUE(neighbours <= 1 || !isSimple26(code));
        auto in = [&](int64_t a, int64_t b, int64_t c) {
          return v.dims.contains(a, b, c) && mask[v.dims.index(a, b, c)];
        };
        EXPECT_FALSE(in(x + 1, y, z) && in(x, y + 1, z) && in(x + 1, y + 1, z)) << x << " " << y << " " << z;
        EXPECT_FALSE(in(x + 1, y, z) && in(x, y, z + 1) && in(x + 1, y, z + 1)) << x << " " << y << " " << z;
        EXPECT_FALSE(in(x, y + 1, z) && in(x, y, z + 1) && in(x, y + 1, z + 1)) << x << " " << y << " " << z;
      }
  EXPECT_GE(voxels, 30);
  EXPECT_LE(voxels, 60);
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
  // The skeleton has the shape's topology when the shape has no cavities
  // (a cavity leaves a closed surface); fill them, so the check always runs.
  BinaryVolume solid(phantom.dims);
  solid.voxels = phantom.mask;
  fillCavities(solid, Connectivity::TwentySix);
  const BettiNumbers b = computeBettiNumbers(solid.data(), solid.dims, Connectivity::TwentySix);
  ASSERT_EQ(b.b2, 0);
  ASSERT_GE(b.b1, 1); // roots that cross make handles: the check is not about a tree
  const Skeleton s = computeCurveSkeleton(solid.data(), solid.dims, kUnit, kZero, {}, nullptr);
  EXPECT_EQ(s.components, b.b0);
  EXPECT_EQ(s.cycles, b.b1);
  EXPECT_NEAR(s.totalLength, phantom.totalLength(), 0.05 * phantom.totalLength());
}

namespace
{
double stepLength(const Skeleton& s, int32_t a, int32_t b)
{
  const auto& p = s.points[a];
  const auto& q = s.points[b];
  return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
}

std::vector<size_t> loopsOf(const Skeleton& s)
{
  std::vector<size_t> loops;
  for (size_t k = 0; k < s.branches.size(); ++k)
    if (s.branches[k].front() == s.branches[k].back())
      loops.push_back(k);
  return loops;
}

// Whether some point of the branch is at (x, y, z).
bool passesThrough(const Skeleton& s, const std::vector<int32_t>& branch, double x, double y, double z)
{
  for (int32_t id : branch)
    if (std::abs(s.points[id][0] - x) + std::abs(s.points[id][1] - y) + std::abs(s.points[id][2] - z) < 1e-9)
      return true;
  return false;
}
} // namespace

// A ring of four voxels around a hole, each with a spoke: all four are
// junction voxels, collapsed into one junction node, and the hole survives as
// a loop of that node. The loop runs around the ring in order (before: in
// voxel-index order, jumping across the hole).
TEST(CurveSkeleton, RingOfJunctionVoxelsIsALoopAroundItsHole)
{
  BinaryVolume v({ 31, 31, 5 });
  const int64_t c = 15, z = 2;
  const int64_t ring[4][2] = { { c, c - 1 }, { c - 1, c }, { c, c + 1 }, { c + 1, c } };
  for (const auto& r : ring)
  {
    v.at(r[0], r[1], z) = 1;
    for (int64_t k = 1; k <= 10; ++k) // the spoke points away from the hole
      v.at(r[0] + (r[0] - c) * k, r[1] + (r[1] - c) * k, z) = 1;
  }
  ASSERT_EQ(computeBettiNumbers(v.data(), v.dims, Connectivity::TwentySix).b1, 1);
  SkeletonParameters p;
  p.smoothingIterations = 0;
  const Skeleton s = skeletonOf(v, p);
  EXPECT_EQ(s.components, 1);
  EXPECT_EQ(s.cycles, 1);
  EXPECT_EQ(s.junctions, 1);
  ASSERT_EQ(s.branches.size(), 5u);
  const std::vector<size_t> loops = loopsOf(s);
  ASSERT_EQ(loops.size(), 1u);
  const std::vector<int32_t>& loop = s.branches[loops[0]];
  ASSERT_EQ(loop.size(), 6u); // junction, the four ring voxels, junction
  for (size_t i = 1; i + 2 < loop.size(); ++i)
    EXPECT_NEAR(stepLength(s, loop[i], loop[i + 1]), std::sqrt(2.0), 1e-9) << "step " << i;
  for (const auto& r : ring)
    EXPECT_TRUE(passesThrough(s, loop, r[0], r[1], z));
  const double circumference = 4 * std::sqrt(2.0);
  EXPECT_NEAR(s.branchLength[loops[0]], circumference - std::sqrt(2.0) + 2.0, 1e-9);
}

// A loop that leaves a junction cluster at one voxel and comes back at
// another (6-connectivity: cluster J1 - M - J2 on a line, M with a spoke, a
// rectangle above from J1 to J2). Its polyline is closed along the cluster,
// so it carries the whole ring of ten voxels (before: seven, and 8.8 long).
TEST(CurveSkeleton, LoopBackIntoItsClusterIsClosedAlongIt)
{
  BinaryVolume v({ 24, 16, 12 });
  const int64_t y = 10, z = 5;
  for (int64_t x = 2; x <= 20; ++x)
    v.at(x, y, z) = 1; // the line, through J1 = 10, M = 11, J2 = 12
  for (int64_t k = 2; k <= 9; ++k)
    v.at(11, y - k + 1, z) = 1; // M's spoke
  for (int64_t h = 1; h <= 3; ++h)
  {
    v.at(10, y, z + h) = 1;
    v.at(12, y, z + h) = 1;
  }
  v.at(11, y, z + 3) = 1;
  SkeletonParameters p;
  p.connectivity = Connectivity::Six;
  p.smoothingIterations = 0;
  ASSERT_EQ(computeBettiNumbers(v.data(), v.dims, Connectivity::Six).b1, 1);
  const Skeleton s = skeletonOf(v, p);
  EXPECT_EQ(s.components, 1);
  EXPECT_EQ(s.cycles, 1);
  const std::vector<size_t> loops = loopsOf(s);
  ASSERT_EQ(loops.size(), 1u);
  const std::vector<int32_t>& loop = s.branches[loops[0]];
  for (int64_t x : { 10, 11, 12 })
    EXPECT_TRUE(passesThrough(s, loop, x, y, z)) << "cluster voxel " << x;
  for (int64_t h = 1; h <= 3; ++h)
    EXPECT_TRUE(passesThrough(s, loop, 10, y, z + h) && passesThrough(s, loop, 12, y, z + h));
  for (size_t i = 1; i + 2 < loop.size(); ++i)
    EXPECT_LE(stepLength(s, loop[i], loop[i + 1]), 1.0 + 1e-9) << "step " << i;
  // The ring has 10 unit steps. The polyline starts at the cluster's centroid
  // (M), goes diagonally to the ring (sqrt 2, instead of the step from J1),
  // around it to J1 (9) and back to M (1): 10 + sqrt 2.
  EXPECT_NEAR(s.branchLength[loops[0]], 10.0 + std::sqrt(2.0), 1e-9);
}

// Small tori: one loop, in ring order, as long as the ring.
TEST(CurveSkeleton, SmallTorusLoopLength)
{
  for (double major : { 3.0, 4.0, 6.0 })
    for (double minor : { 0.9, 1.3 })
    {
      BinaryVolume v({ 24, 24, 12 });
      v.paint(shapes::torus(11.5, 11.5, 5.5, major, minor));
      const Skeleton s = skeletonOf(v);
      ASSERT_EQ(s.branches.size(), 1u) << major << " " << minor;
      const std::vector<int32_t>& loop = s.branches[0];
      ASSERT_EQ(loop.front(), loop.back());
      ASSERT_GE(loop.size(), 8u);
      for (size_t i = 0; i + 1 < loop.size(); ++i)
        EXPECT_LE(stepLength(s, loop[i], loop[i + 1]), std::sqrt(3.0));
      // The voxel ring runs inside the torus' centre circle and smoothing
      // shortens it a little more: measured -11 % at R = 3, -0.5 % at R = 6.
      const double circle = 2 * M_PI * major;
      EXPECT_NEAR(s.branchLength[0], circle, 0.15 * circle) << major << " " << minor;
    }
}

// On random unions of balls, loops have interior points and no two branches
// between the same pair of nodes are both bare segments (zero-area cycles).
TEST(CurveSkeleton, NoDegenerateLoopsOnRandomBlobs)
{
  std::mt19937 rng(21);
  int loopsSeen = 0, parallelSeen = 0;
  for (Connectivity c : { Connectivity::TwentySix, Connectivity::Six })
    for (int trial = 0; trial < 40; ++trial)
    {
      const BinaryVolume v = randomBlobs(rng);
      SkeletonParameters p;
      p.connectivity = c;
      const Skeleton s = skeletonOf(v, p);
      std::map<std::pair<int32_t, int32_t>, int> bare, all;
      for (const auto& b : s.branches)
      {
        const auto key = std::make_pair(std::min(b.front(), b.back()), std::max(b.front(), b.back()));
        if (b.front() == b.back())
        {
          ++loopsSeen;
          EXPECT_GE(b.size(), 3u) << "a loop without interior points";
        }
        bare[key] += b.size() == 2;
        parallelSeen += ++all[key] == 2;
      }
      for (const auto& [key, count] : bare)
        EXPECT_LE(count, 1) << "two bare segments between " << key.first << " and " << key.second;
    }
  EXPECT_GE(loopsSeen, 20); // the shapes do make loops
  EXPECT_GE(parallelSeen, 20); // and cycles of two branches
}

// A thin side root on a thick one: kept as the voxels measure it, pruned when
// the scan is said to resolve nothing below 2.5 voxels (its radius then counts
// as 2.5, and 5 x 2.5 exceeds its protrusion of about 10); a resolution of one
// voxel changes nothing, since radii are at least a voxel.
TEST(CurveSkeleton, ResolutionSetsTheScaleOfTheNoiseAndAspectRules)
{
  BinaryVolume v({ 70, 40, 40 });
  sweep(v, [](double t) { return std::array<double, 3>{ 5 + 60 * t, 20, 20 }; }, 300, 5.0);
  sweep(v, [](double t) { return std::array<double, 3>{ 35, 20 + 14 * t, 20 }; }, 100, 1.0);
  const Skeleton measured = skeletonOf(v);
  EXPECT_EQ(measured.junctions, 1);
  EXPECT_EQ(measured.branches.size(), 3u);
  SkeletonParameters voxel;
  voxel.resolution = 1.0;
  const Skeleton same = skeletonOf(v, voxel);
  EXPECT_EQ(same.points, measured.points);
  EXPECT_EQ(same.branches, measured.branches);
  SkeletonParameters coarse;
  coarse.resolution = 2.5;
  const Skeleton pruned = skeletonOf(v, coarse);
  EXPECT_EQ(pruned.junctions, 0);
  EXPECT_EQ(pruned.branches.size(), 1u);
  EXPECT_EQ(pruned.prunedBranches, measured.prunedBranches + 1);
  SkeletonParameters bad;
  bad.resolution = -1;
  EXPECT_THROW(skeletonOf(v, bad), std::invalid_argument);
}
