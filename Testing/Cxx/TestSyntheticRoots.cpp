// The synthetic root systems of the accuracy protocol, their rendering as a
// signed distance image, and Otsu's automatic shape threshold.
#include "BettiNumbers.h"
#include "DistanceTransform.h"
#include "Histogram.h"
#include "Parallel.h"
#include "PointGraph.h"
#include "RootRasterizer.h"
#include "RootTraits.h"
#include "SyntheticRootSystem.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <tuple>

using namespace toporoot;

TEST(SyntheticRootSystem, FollowsTheProtocol)
{
  for (uint64_t seed : { 1, 2, 3, 4, 5 })
  {
    SyntheticRootParameters p;
    p.seed = seed;
    const SyntheticRootSystem sys = makeSyntheticRootSystem(p);
    const HierarchyResult& h = sys.hierarchy;
    std::map<int, int> perLevel;
    for (const HierarchyRoot& r : h.roots)
      ++perLevel[r.level];
    EXPECT_EQ(perLevel[0], 1);
    EXPECT_GE(perLevel[1], 31) << seed;
    EXPECT_LE(perLevel[1], 69) << seed;
    EXPECT_GT(perLevel[2], perLevel[1]) << "laterals on the nodal roots";
    EXPECT_GT(perLevel[3], 0) << "fine laterals";
    EXPECT_EQ(h.levels, 3);
    // Diameters as the protocol says: stem 2, nodal 0.3 tapering to 0.1,
    // laterals 0.04, fine laterals 0.02 (cm).
    for (const HierarchyRoot& r : h.roots)
    {
      const double first = sys.skeleton.radius[r.points[1]], last = sys.skeleton.radius[r.points.back()];
      if (r.level == 0)
        EXPECT_DOUBLE_EQ(first, 1.0);
      if (r.level == 1)
      {
        EXPECT_LE(first, 0.15 + 1e-12);
        EXPECT_GT(first, 0.12);
        EXPECT_GE(last, 0.05 - 1e-12);
        EXPECT_LT(last, first);
      }
      if (r.level == 2)
        EXPECT_DOUBLE_EQ(last, 0.02);
      if (r.level == 3)
        EXPECT_DOUBLE_EQ(last, 0.01);
    }
    // Parents are one level up; roots grow downwards on the whole.
    for (const HierarchyRoot& r : h.roots)
      if (r.level > 0)
      {
        ASSERT_GE(r.parent, 0);
        EXPECT_EQ(h.roots[r.parent].level, r.level - 1);
      }
    EXPECT_EQ(h.growth[2], -1);
  }
}

TEST(SyntheticRootSystem, BranchSpacingAndRootsStartAtTheParentSurface)
{
  SyntheticRootParameters p;
  p.seed = 7;
  const SyntheticRootSystem sys = makeSyntheticRootSystem(p);
  const HierarchyResult& h = sys.hierarchy;
  // The rendered tubes form one tree: each root's tube starts on its parent's axis.
  const PointGraph::Topology t = PointGraph(sys.skeleton).topology();
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.cycles, 0);
  // A root of the truth starts where its centreline leaves the parent's tube.
  for (const HierarchyRoot& r : h.roots)
  {
    if (r.level == 0)
      continue;
    const Point3& base = sys.skeleton.points[r.points.front()];
    double nearest = 1e300, radius = 0;
    for (int32_t q : h.roots[r.parent].points)
    {
      const double d = distance(base, sys.skeleton.points[q]);
      if (d < nearest)
        nearest = d, radius = sys.skeleton.radius[q];
    }
    EXPECT_GE(nearest, radius - p.step) << "root " << r.id;
    EXPECT_LE(nearest, radius + 2 * p.step) << "root " << r.id;
  }
  // Consecutive laterals of a nodal root are 0.3-0.7 cm apart along it (the
  // parent's arc length between their bases, measured on the samples).
  std::map<int, std::vector<double>> basesAlong;
  for (const HierarchyRoot& r : h.roots)
    if (r.level == 2)
      basesAlong[r.parent].push_back(sys.skeleton.points[r.points.front()][2]);
  int checked = 0;
  for (const HierarchyRoot& nodal : h.roots)
  {
    if (nodal.level != 1)
      continue;
    // Arc length of every sample of the nodal root.
    std::map<int32_t, double> along;
    double s = 0;
    for (size_t i = 0; i < nodal.points.size(); ++i)
    {
      if (i > 0)
        s += distance(sys.skeleton.points[nodal.points[i - 1]], sys.skeleton.points[nodal.points[i]]);
      along[nodal.points[i]] = s;
    }
    std::vector<double> positions;
    for (const HierarchyRoot& r : h.roots)
      if (r.parent == nodal.id)
      {
        // The rendered tube starts at a nodal sample: find it.
        for (const auto& line : sys.skeleton.polylines)
          if (line.back() == r.points.back())
            positions.push_back(along.at(line.front()));
      }
    std::sort(positions.begin(), positions.end());
    for (size_t i = 1; i < positions.size(); ++i)
    {
      EXPECT_GE(positions[i] - positions[i - 1], 0.3 - 2 * p.step);
      EXPECT_LE(positions[i] - positions[i - 1], 0.7 + 2 * p.step);
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(SyntheticRootSystem, DeterministicPerSeedAndChecked)
{
  SyntheticRootParameters p;
  p.seed = 11;
  const SyntheticRootSystem a = makeSyntheticRootSystem(p), b = makeSyntheticRootSystem(p);
  ASSERT_EQ(a.skeleton.points.size(), b.skeleton.points.size());
  for (size_t i = 0; i < a.skeleton.points.size(); ++i)
    ASSERT_EQ(a.skeleton.points[i], b.skeleton.points[i]);
  p.seed = 12;
  EXPECT_NE(makeSyntheticRootSystem(p).skeleton.points.size(), a.skeleton.points.size());
  SyntheticRootParameters bad;
  bad.lateralLengthMin = 3;
  bad.lateralLengthMax = 1;
  EXPECT_THROW(makeSyntheticRootSystem(bad), std::invalid_argument);
  bad = {};
  bad.maxLevel = 4;
  EXPECT_THROW(makeSyntheticRootSystem(bad), std::invalid_argument);
  bad = {};
  bad.whorls = 6;
  bad.nodalRoots = 3;
  EXPECT_THROW(makeSyntheticRootSystem(bad), std::invalid_argument);
}

// A straight tube of radius 2 along x, tapered cone, and a ball: values are
// the analytic signed distances (inside positive) within the band.
TEST(RootRasterizer, SignedDistanceOfTubesIsAnalytic)
{
  RootSkeleton s;
  s.points = { { 0, 0, 0 }, { 10, 0, 0 } };
  s.radius = { 2, 2 };
  s.polylines = { { 0, 1 } };
  const RasterGrid g = gridAround(s, 0.5, 1.0, 1 << 24);
  EXPECT_NEAR(g.spacing, 0.5, 0);
  RasterParameters rp;
  rp.band = 1.5;
  const std::vector<float> image = rasterizeSignedDistance(s, g, rp, ProgressRange(nullptr, 0, 1));
  int64_t inside = 0;
  for (int64_t z = 0; z < g.dims.nz; ++z)
    for (int64_t y = 0; y < g.dims.ny; ++y)
      for (int64_t x = 0; x < g.dims.nx; ++x)
      {
        const double px = g.origin[0] + x * g.spacing, py = g.origin[1] + y * g.spacing,
                     pz = g.origin[2] + z * g.spacing;
        const double cx = std::clamp(px, 0.0, 10.0);
        const double d = 2 - std::sqrt((px - cx) * (px - cx) + py * py + pz * pz);
        const double expected = std::max(d, -1.5);
        ASSERT_NEAR(image[g.dims.index(x, y, z)], expected, 1e-5) << x << " " << y << " " << z;
        inside += d >= 0;
      }
  // The capsule's volume, pi r^2 l + 4/3 pi r^3, in voxels of 0.125.
  const double volume = M_PI * 4 * 10 + 4.0 / 3 * M_PI * 8;
  EXPECT_NEAR(inside * 0.125, volume, 0.03 * volume);
}

TEST(RootRasterizer, NoiseIsBoundedSeededAndZeroMean)
{
  RootSkeleton s;
  s.points = { { 0, 0, 0 }, { 20, 0, 0 } };
  s.radius = { 1, 3 };
  s.polylines = { { 0, 1 } };
  const RasterGrid g = gridAround(s, 0.5, 1.0, 1 << 24);
  RasterParameters clean;
  const std::vector<float> a = rasterizeSignedDistance(s, g, clean, ProgressRange(nullptr, 0, 1));
  RasterParameters noisy;
  noisy.noise = 0.3;
  noisy.seed = 5;
  const std::vector<float> b = rasterizeSignedDistance(s, g, noisy, ProgressRange(nullptr, 0, 1));
  const std::vector<float> c = rasterizeSignedDistance(s, g, noisy, ProgressRange(nullptr, 0, 1));
  noisy.seed = 6;
  const std::vector<float> d = rasterizeSignedDistance(s, g, noisy, ProgressRange(nullptr, 0, 1));
  double sum = 0, maximum = 0;
  size_t differ = 0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    const double e = b[i] - a[i];
    maximum = std::max(maximum, std::abs(e));
    sum += e;
    ASSERT_EQ(b[i], c[i]);
    differ += b[i] != d[i];
  }
  EXPECT_LE(maximum, 0.3 + 1e-6);
  EXPECT_GT(maximum, 0.29);
  EXPECT_NEAR(sum / a.size(), 0, 0.01);
  EXPECT_GT(differ, a.size() / 2);
  // Tapered: the cone's radius grows from 1 to 3 along x.
  const int64_t y0 = static_cast<int64_t>(std::lround(-g.origin[1] / g.spacing));
  const int64_t z0 = static_cast<int64_t>(std::lround(-g.origin[2] / g.spacing));
  const int64_t xMid = static_cast<int64_t>(std::lround((10 - g.origin[0]) / g.spacing));
  EXPECT_NEAR(a[g.dims.index(xMid, y0, z0)], 2.0, 1e-5);
}

TEST(RootRasterizer, RefusesGridsTooLarge)
{
  RootSkeleton s;
  s.points = { { 0, 0, 0 }, { 100, 0, 0 } };
  s.radius = { 1, 1 };
  s.polylines = { { 0, 1 } };
  EXPECT_THROW(gridAround(s, 0.001, 0, 1 << 24), std::invalid_argument);
  EXPECT_THROW(gridAround(s, 0, 0, 1 << 24), std::invalid_argument);
  EXPECT_THROW(gridAround(s, 1, -1, 1 << 24), std::invalid_argument);
}

TEST(Histogram, OtsuSplitsTwoClasses)
{
  // Two overlapping classes (no empty gap between them, so the split is a
  // real optimum): background 40 +- 12, roots 95 +- 15, 70 % / 30 %.
  std::mt19937 rng(3);
  std::normal_distribution<float> dark(40, 12), bright(95, 15);
  std::vector<float> values;
  for (int i = 0; i < 70000; ++i)
    values.push_back(std::clamp(std::round(dark(rng)), 0.0f, 255.0f));
  for (int i = 0; i < 30000; ++i)
    values.push_back(std::clamp(std::round(bright(rng)), 0.0f, 255.0f));
  const double s = autoShapeThreshold(Histogram(values.data(), static_cast<int64_t>(values.size())));
  // Brute force over every integer split {v < t} / {v >= t}: Otsu's is the best.
  auto between = [&](double t) {
    double n0 = 0, n1 = 0, m0 = 0, m1 = 0;
    for (float v : values)
      (v < t ? (n0 += 1, m0 += v) : (n1 += 1, m1 += v));
    if (n0 == 0 || n1 == 0)
      return 0.0;
    m0 /= n0;
    m1 /= n1;
    return n0 * n1 * (m0 - m1) * (m0 - m1);
  };
  double best = -1, bestT = -1;
  for (double t = 1; t <= 255; t += 1)
    if (between(t) > best)
      best = between(t), bestT = t;
  EXPECT_EQ(s, bestT);
  EXPECT_GT(s, 50);
  EXPECT_LT(s, 90);
  // The same segmentation after dividing by 255 (256 bins over the range).
  std::vector<float> scaled(values);
  for (float& v : scaled)
    v /= 255;
  const double sf = autoShapeThreshold(Histogram(scaled.data(), static_cast<int64_t>(scaled.size())));
  size_t differ = 0;
  for (size_t i = 0; i < values.size(); ++i)
    differ += (values[i] >= s) != (scaled[i] >= sf);
  EXPECT_LT(differ, values.size() / 200) << "nearly the same segmentation at either scale";
  const std::vector<float> constant(100, 7.0f);
  EXPECT_THROW(autoShapeThreshold(Histogram(constant.data(), 100)), std::invalid_argument);
}

// Parallel parts give the same result, bit for bit, on 1 and 2 threads:
// the distance transform, the rasteriser (with its noise) and the Betti
// numbers (whose background labelling runs on its own thread).
TEST(Parallel, ResultsDoNotDependOnTheThreadCount)
{
  SyntheticRootParameters p;
  p.seed = 4;
  p.whorls = 1;
  p.nodalRoots = 6;
  p.maxLevel = 2;
  p.nodalLengthMin = 3;
  p.nodalLengthMax = 4;
  const SyntheticRootSystem sys = makeSyntheticRootSystem(p);
  const RasterGrid g = gridAround(sys.skeleton, 0.05, 0.3, 1 << 26);
  RasterParameters rp;
  rp.noise = 0.04;
  rp.seed = 9;
  auto run = [&](int threads) {
    setWorkerCount(threads);
    std::vector<float> image = rasterizeSignedDistance(sys.skeleton, g, rp, ProgressRange(nullptr, 0, 1));
    std::vector<uint8_t> mask(image.size());
    for (size_t i = 0; i < image.size(); ++i)
      mask[i] = image[i] >= 0;
    const double spacing[3] = { 0.05, 0.05, 0.05 };
    std::vector<float> distance = squaredDistanceTransform(mask.data(), g.dims, spacing, false, true);
    const BettiNumbers b = computeBettiNumbers(mask.data(), g.dims, Connectivity::TwentySix, nullptr);
    setWorkerCount(0);
    return std::make_tuple(image, distance, std::array<int64_t, 3>{ b.b0, b.b1, b.b2 });
  };
  const auto one = run(1), two = run(2);
  EXPECT_GT(g.dims.voxelCount(), 1000000);
  EXPECT_TRUE(std::get<0>(one) == std::get<0>(two)) << "rasterised image";
  EXPECT_TRUE(std::get<1>(one) == std::get<1>(two)) << "distance transform";
  EXPECT_EQ(std::get<2>(one), std::get<2>(two));
  EXPECT_EQ(workerCount() >= 1, true);
}

// An RSML file nests seminal roots under the primary root; by the method's
// meaning a root whose base is in the stem region is nodal whatever the file
// says, and a lateral of it is level 2.
TEST(SyntheticRoots, LevelsFollowTheStemRegion)
{
  RootSkeleton s;
  auto point = [&](double x, double y, double z, double r) {
    s.points.push_back({ x, y, z });
    s.radius.push_back(r);
    return s.pointCount() - 1;
  };
  HierarchyResult h;
  auto root = [&](int id, int parent, int level, std::vector<int32_t> pts) {
    HierarchyRoot r;
    r.id = id;
    r.parent = parent;
    r.level = level;
    r.points = std::move(pts);
    h.roots.push_back(r);
  };
  // Stem along z from 10 down to 0, radius 1.
  std::vector<int32_t> stem;
  for (int z = 10; z >= 0; --z)
    stem.push_back(point(0, 0, z, 1));
  root(0, -1, 0, stem);
  // Primary root from the stem's end, straight down.
  std::vector<int32_t> primary{ stem.back() };
  for (int z = 1; z <= 10; ++z)
    primary.push_back(point(0, 0, -z, 0.3));
  root(1, 0, 1, primary);
  // A seminal root the file nests under the primary root: its base is 1.2
  // from the axis at z = -1 (within 1.6 stem radii of the stem's end).
  std::vector<int32_t> seminal;
  for (int t = 0; t <= 8; ++t)
    seminal.push_back(point(1.2 + t, 0, -1 - 0.5 * t, 0.2));
  root(2, 1, 2, seminal);
  // A lateral of the seminal root, far from the stem, and one of the
  // primary root, 6 below the stem.
  root(3, 2, 3, { seminal[6], point(7.2, 2, -4, 0.1), point(7.2, 4, -4, 0.1) });
  root(4, 1, 2, { primary[6], point(2, 0, -6, 0.1), point(4, 0, -6, 0.1) });
  h.level.assign(s.points.size(), -1);
  h.rootId.assign(s.points.size(), -1);
  levelsFromStemRegion(s, h);
  EXPECT_EQ(h.roots[0].level, 0);
  EXPECT_EQ(h.roots[1].level, 1);
  EXPECT_EQ(h.roots[2].level, 1); // nodal, now a child of the stem
  EXPECT_EQ(h.roots[2].parent, 0);
  EXPECT_EQ(h.roots[3].level, 2);
  EXPECT_EQ(h.roots[4].level, 2);
  EXPECT_EQ(h.roots[4].parent, 1);
  EXPECT_EQ(h.level[seminal.back()], 1);
  EXPECT_EQ(h.levels, 2);
}
