// How voxel values are stored and read: the distance transform on the
// shape's voxels only (MaskedValues), intensities read in their own type
// (ScalarField), result buffers handed over (VoxelArray), the sparse node
// map (SparseVoxelMap).
#include "DistanceTransform.h"
#include "Histogram.h"
#include "MaskedValues.h"
#include "RootPhantom.h"
#include "ScalarField.h"
#include "SparseVoxelMap.h"
#include "TopologicalSimplification.h"
#include "VoxelArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>

using namespace toporoot;

namespace
{
std::vector<uint8_t> randomMask(const GridDims& d, double density, unsigned seed)
{
  std::mt19937 rng(seed);
  std::bernoulli_distribution in(density);
  std::vector<uint8_t> mask(static_cast<size_t>(d.voxelCount()));
  for (uint8_t& v : mask)
    v = in(rng) ? 1 : 0;
  return mask;
}
} // namespace

TEST(MaskedValues, RankAndContainsAgreeWithAPlainScan)
{
  // Sizes that are not multiples of 64, so words straddle rows and the end.
  const GridDims d{ 37, 11, 5 };
  for (double density : { 0.0, 0.03, 0.5, 1.0 })
  {
    const std::vector<uint8_t> mask = randomMask(d, density, 11);
    const MaskedValues m(mask.data(), d);
    int64_t count = 0;
    for (int64_t i = 0; i < d.voxelCount(); ++i)
    {
      ASSERT_EQ(m.contains(i), mask[i] != 0) << i;
      if (mask[i])
        ASSERT_EQ(m.rank(i), count++) << i;
    }
    EXPECT_EQ(m.size(), count);
  }
}

TEST(DistanceTransform, OnTheMaskEqualsTheFullGridAndBruteForce)
{
  // Brute force: the squared world distance to the nearest background voxel
  // centre (or to the virtual background one step beyond the grid).
  const GridDims d{ 13, 9, 7 };
  const double spacing[3] = { 0.7, 1.0, 1.3 };
  for (bool outside : { true, false })
    for (unsigned seed = 1; seed <= 6; ++seed)
    {
      const std::vector<uint8_t> mask = randomMask(d, 0.85, seed);
      const std::vector<float> dense = squaredDistanceTransform(mask.data(), d, spacing, false, outside);
      const MaskedValues masked = squaredDistanceInside(mask.data(), d, spacing, outside);
      for (int64_t i = 0; i < d.voxelCount(); ++i)
      {
        const auto c = d.coordinates(i);
        double best = std::numeric_limits<double>::infinity();
        for (int64_t z = -1; z <= d.nz; ++z)
          for (int64_t y = -1; y <= d.ny; ++y)
            for (int64_t x = -1; x <= d.nx; ++x)
            {
              const bool beyond = !d.contains(x, y, z);
              if (beyond ? !outside : mask[d.index(x, y, z)] != 0)
                continue;
              const double dx = (x - c[0]) * spacing[0], dy = (y - c[1]) * spacing[1],
                           dz = (z - c[2]) * spacing[2];
              best = std::min(best, dx * dx + dy * dy + dz * dz);
            }
        if (std::isinf(best))
          ASSERT_TRUE(std::isinf(dense[i]));
        else
          ASSERT_NEAR(dense[i], best, 1e-4 * (1 + best)) << "voxel " << i;
        // Bit for bit the same number on the mask, 0 off it.
        ASSERT_EQ(masked[i], mask[i] ? dense[i] : 0.0f) << "voxel " << i;
      }
    }
}

TEST(ScalarField, EightBitScanGivesTheSameSimplificationAsItsFloatCopy)
{
  // A noisy synthetic root quantised to 8 bits: read as uint8 (the scan's
  // own type) and as a float copy, every output must be the same.
  RootPhantomParameters rp;
  rp.size = 64;
  rp.seed = 5;
  const RootPhantom phantom = makeRootPhantom(rp);
  std::mt19937 rng(2);
  std::uniform_int_distribution<int> noise(-60, 60);
  std::vector<uint8_t> bytes(phantom.mask.size());
  std::vector<float> floats(phantom.mask.size());
  for (size_t i = 0; i < bytes.size(); ++i)
  {
    bytes[i] = static_cast<uint8_t>(std::clamp(60 + 130 * phantom.mask[i] + noise(rng), 0, 255));
    floats[i] = bytes[i];
  }
  const double spacing[3] = { 1, 1, 1 };
  SimplificationParameters p;
  p.shapeThreshold = 125;
  p.neighbourhoodThreshold = 95;
  p.kernelThreshold = 160;
  const SimplificationResult a = simplifyTopology(bytes.data(), phantom.dims, spacing, p, nullptr, nullptr, nullptr);
  const SimplificationResult b = simplifyTopology(floats.data(), phantom.dims, spacing, p, nullptr, nullptr, nullptr);
  EXPECT_GT(a.voxelsCut + a.voxelsFilled, 0) << "the phantom must need some editing";
  EXPECT_TRUE(a.label == b.label.toVector());
  EXPECT_TRUE(a.edit == b.edit.toVector());
  EXPECT_TRUE(a.candidateMap == b.candidateMap.toVector());
  EXPECT_EQ(a.after, b.after);
  EXPECT_EQ(a.geometricCost, b.geometricCost);
  const Histogram hb(bytes.data(), static_cast<int64_t>(bytes.size()));
  const Histogram hf(floats.data(), static_cast<int64_t>(floats.size()));
  EXPECT_EQ(autoShapeThreshold(hb), autoShapeThreshold(hf));
  EXPECT_EQ(autoNeighbourhoodThreshold(hb, 125), autoNeighbourhoodThreshold(hf, 125));
  // Every supported type reads the same value.
  const int16_t s16[2] = { -300, 7 };
  const uint16_t u16[2] = { 60000, 7 };
  const double f64[2] = { 0.25, 7 };
  EXPECT_EQ(ScalarField(s16)[0], -300.0f);
  EXPECT_EQ(ScalarField(u16)[0], 60000.0f);
  EXPECT_EQ(ScalarField(f64)[0], 0.25f);
  EXPECT_TRUE(ScalarField().empty());
  EXPECT_THROW(ScalarField()[0], std::logic_error);
}

TEST(VoxelArray, HandsItsBufferOverAndCopiesOnRequest)
{
  VoxelArray<int32_t> a(5, 3);
  EXPECT_EQ(a.size(), 5u);
  a[4] = 9;
  VoxelArray<int32_t> copy = a;
  EXPECT_TRUE(copy == (std::vector<int32_t>{ 3, 3, 3, 3, 9 }));
  int32_t* raw = a.release();
  EXPECT_TRUE(a.empty());
  EXPECT_EQ(raw[4], 9);
  std::free(raw); // what VTK_DATA_ARRAY_FREE does with an adopted buffer
  VoxelArray<int32_t> moved = VoxelArray<int32_t>::uninitialised(3);
  moved = std::move(copy);
  EXPECT_EQ(moved.size(), 5u);
}

// Against a plain array: random writes (runs, single voxels, the background
// into fresh blocks), a background change, reads by coordinates and index,
// the in-order walk and the dense copy; sizes not multiples of the block.
TEST(SparseVoxelMap, ReadsWhatAPlainArrayHolds)
{
  const GridDims d{ 23, 9, 14 };
  const int64_t n = d.voxelCount();
  std::mt19937 rng(7);
  std::uniform_int_distribution<int64_t> voxel(0, n - 1);
  std::uniform_int_distribution<int32_t> value(0, 4);
  SparseVoxelMap<int32_t> map(d, -1);
  std::vector<int32_t> plain(static_cast<size_t>(n), -1);
  // A block is stored once anything but the background is written into it.
  std::vector<uint8_t> blockStored(6 * 3 * 4, 0);
  auto blockOf = [&](int64_t x, int64_t y, int64_t z) { return static_cast<size_t>(x / 4 + 6 * (y / 4 + 3 * (z / 4))); };
  auto write = [&](int64_t x, int64_t y, int64_t z, int32_t v) {
    plain[static_cast<size_t>(d.index(x, y, z))] = v;
    if (v != -1)
      blockStored[blockOf(x, y, z)] = 1;
  };
  for (int k = 0; k < 300; ++k)
  {
    const int64_t i = voxel(rng);
    const auto c = d.coordinates(i);
    const int32_t v = value(rng) - 1; // -1 is the background
    if (k % 3 == 0)
    {
      const int64_t x1 = std::min<int64_t>(d.nx - 1, c[0] + 6);
      map.setRun(c[0], x1, c[1], c[2], v);
      for (int64_t x = c[0]; x <= x1; ++x)
        write(x, c[1], c[2], v);
    }
    else
    {
      map.set(i, v);
      write(c[0], c[1], c[2], v);
    }
  }
  // Voxels of blocks never written take the new background; the others keep
  // what they hold.
  map.setBackground(7);
  for (int64_t i = 0; i < n; ++i)
  {
    const auto c = d.coordinates(i);
    if (!blockStored[blockOf(c[0], c[1], c[2])])
      plain[static_cast<size_t>(i)] = 7;
  }
  const int64_t blocks = std::count(blockStored.begin(), blockStored.end(), 1);
  EXPECT_EQ(map.storedBlocks(), blocks);
  EXPECT_GT(blocks, 0);
  EXPECT_LT(blocks, 6 * 3 * 4);
  for (int64_t i = 0; i < n; ++i)
  {
    const auto c = d.coordinates(i);
    ASSERT_EQ(map[i], plain[static_cast<size_t>(i)]) << i;
    ASSERT_EQ(map.at(c[0], c[1], c[2]), plain[static_cast<size_t>(i)]) << i;
  }
  int64_t expected = 0;
  map.forEachVoxel([&](int64_t i, int32_t v) {
    EXPECT_EQ(i, expected++);
    EXPECT_EQ(v, plain[static_cast<size_t>(i)]);
  });
  EXPECT_EQ(expected, n);
  EXPECT_TRUE(map.dense() == plain);
}

// The graph's node map is that sparse map: on a thin tube in a large grid it
// stores a small part of the blocks, and every voxel reads the node the
// dense labelling of its class gives.
TEST(SparseVoxelMap, GraphNodesOfAThinShapeStoreFewBlocks)
{
  const GridDims d{ 64, 64, 64 };
  std::vector<float> image(static_cast<size_t>(d.voxelCount()), 0.0f);
  for (int64_t z = 2; z < 62; ++z)
    for (int64_t y = 30; y < 33; ++y)
      for (int64_t x = 30; x < 33; ++x)
        image[static_cast<size_t>(d.index(x, y, z))] = (x == 31 && y == 31) ? 3.0f : 2.0f;
  SimplificationParameters p;
  p.shapeThreshold = 2;
  p.neighbourhoodThreshold = 1;
  p.kernelThreshold = 3;
  const double spacing[3] = { 1, 1, 1 };
  const SimplificationResult r =
    simplifyTopology(ScalarField(image.data()), d, spacing, p, nullptr, nullptr, nullptr);
  EXPECT_LT(r.nodeOfVoxel.storedBlocks(), 16 * 16 * 16 / 20);
  const int32_t outside = r.nodeOfVoxel.background();
  for (int64_t i = 0; i < d.voxelCount(); ++i)
  {
    const bool inTube = image[static_cast<size_t>(i)] > 0;
    ASSERT_EQ(r.nodeOfVoxel[i] == outside, !inTube) << i;
  }
}
