// The bit-parallel simple-point test against a direct reading of the definition.
#include "BettiNumbers.h"
#include "SimplePoint.h"
#include "AnalyticShapes.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <random>
#include <vector>

using namespace toporoot;

namespace
{
struct Offset
{
  int dx, dy, dz;
};

bool isSet(uint32_t code, const Offset& o)
{
  return (code >> neighbourhood::bitOf(o.dx, o.dy, o.dz)) & 1u;
}

bool adjacent(const Offset& a, const Offset& b, int adjacency)
{
  const int ax = std::abs(a.dx - b.dx), ay = std::abs(a.dy - b.dy), az = std::abs(a.dz - b.dz);
  if (ax > 1 || ay > 1 || az > 1 || ax + ay + az == 0)
    return false;
  const int n = ax + ay + az;
  return adjacency == 26 || (adjacency == 18 && n <= 2) || (adjacency == 6 && n == 1);
}

// Components of `cells` under `adjacency` that contain a cell 6-adjacent to the
// centre (all of them when `onlyTouchingFaces` is false): breadth-first search.
int countComponents(const std::vector<Offset>& cells, int adjacency, bool onlyTouchingFaces)
{
  std::vector<int> component(cells.size(), -1);
  int count = 0;
  for (size_t s = 0; s < cells.size(); ++s)
  {
    if (component[s] >= 0)
      continue;
    std::vector<size_t> stack{ s };
    component[s] = static_cast<int>(s);
    bool touchesFace = false;
    while (!stack.empty())
    {
      const size_t c = stack.back();
      stack.pop_back();
      const Offset& o = cells[c];
      touchesFace |= std::abs(o.dx) + std::abs(o.dy) + std::abs(o.dz) == 1;
      for (size_t t = 0; t < cells.size(); ++t)
        if (component[t] < 0 && adjacent(o, cells[t], adjacency))
        {
          component[t] = static_cast<int>(s);
          stack.push_back(t);
        }
    }
    if (!onlyTouchingFaces || touchesFace)
      ++count;
  }
  return count;
}

// Bertrand-Malandain topological numbers, straight from the definition.
bool referenceSimple26(uint32_t code)
{
  std::vector<Offset> fore, back18;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
      {
        const Offset o{ dx, dy, dz };
        const int n = std::abs(dx) + std::abs(dy) + std::abs(dz);
        if (n == 0)
          continue;
        if (isSet(code, o))
          fore.push_back(o);
        else if (std::abs(dx) + std::abs(dy) + std::abs(dz) <= 2 &&
          !(std::abs(dx) == 1 && std::abs(dy) == 1 && std::abs(dz) == 1))
          back18.push_back(o);
      }
  const int t26 = countComponents(fore, 26, false);
  const int t6 = countComponents(back18, 6, true);
  return t26 == 1 && t6 == 1;
}

bool referenceSimple6(uint32_t code)
{
  std::vector<Offset> fore18, back;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
      {
        const Offset o{ dx, dy, dz };
        const int n = std::abs(dx) + std::abs(dy) + std::abs(dz);
        if (n == 0)
          continue;
        if (!isSet(code, o))
          back.push_back(o);
        else if (!(std::abs(dx) == 1 && std::abs(dy) == 1 && std::abs(dz) == 1))
          fore18.push_back(o);
      }
  const int t6 = countComponents(fore18, 6, true);
  const int t26 = countComponents(back, 26, false);
  return t6 == 1 && t26 == 1;
}
} // namespace

TEST(SimplePoint, ClassicConfigurations)
{
  using neighbourhood::bitOf;
  const uint32_t centre = neighbourhood::kCentre;
  // Isolated voxel: removing it deletes a component.
  EXPECT_FALSE(isSimple26(centre));
  EXPECT_FALSE(isSimple6(centre));
  // Interior voxel: removing it creates a cavity.
  EXPECT_FALSE(isSimple26(neighbourhood::kAll));
  EXPECT_FALSE(isSimple6(neighbourhood::kAll));
  // End of a line: simple in both.
  const uint32_t end = centre | (1u << bitOf(1, 0, 0));
  EXPECT_TRUE(isSimple26(end));
  EXPECT_TRUE(isSimple6(end));
  // Middle of a straight line: removing it splits the line.
  const uint32_t line = end | (1u << bitOf(-1, 0, 0));
  EXPECT_FALSE(isSimple26(line));
  EXPECT_FALSE(isSimple6(line));
  // Two diagonal neighbours touch under 26 only: for a 6-connected shape the
  // centre is the only link, for a 26-connected one it is redundant.
  const uint32_t corner = centre | (1u << bitOf(1, 0, 0)) | (1u << bitOf(1, 1, 0));
  EXPECT_TRUE(isSimple26(corner));
  EXPECT_TRUE(isSimple6(corner));
  const uint32_t bridge = centre | (1u << bitOf(1, 0, 0)) | (1u << bitOf(0, 1, 0)) |
    (1u << bitOf(1, 1, 0));
  EXPECT_TRUE(isSimple26(bridge)); // a 2x2 square corner
  // Face of a half-space: simple.
  uint32_t halfSpace = 0;
  for (int dz = -1; dz <= 0; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        halfSpace |= 1u << bitOf(dx, dy, dz);
  EXPECT_TRUE(isSimple26(halfSpace));
  EXPECT_TRUE(isSimple6(halfSpace));
  // The centre closes a tunnel through a slab: not simple.
  const uint32_t ringAround = (halfSpace & ~((1u << bitOf(0, 0, -1)) | centre)) | centre;
  EXPECT_EQ(isSimple26(ringAround), referenceSimple26(ringAround));
}

TEST(SimplePoint, MatchesDefinitionOnRandomNeighbourhoods)
{
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> densityDist(0.05, 0.95);
  int simple26 = 0, simple6 = 0;
  const int samples = 300000;
  for (int i = 0; i < samples; ++i)
  {
    // Vary the density so both sparse and dense configurations are common.
    std::bernoulli_distribution bit(densityDist(rng));
    uint32_t code = 0;
    for (int b = 0; b < 27; ++b)
      code |= (bit(rng) ? 1u : 0u) << b;
    const bool fast26 = isSimple26(code), fast6 = isSimple6(code);
    ASSERT_EQ(fast26, referenceSimple26(code)) << "code " << code;
    ASSERT_EQ(fast6, referenceSimple6(code)) << "code " << code;
    simple26 += fast26;
    simple6 += fast6;
  }
  // Both outcomes must be well represented or the comparison says little.
  EXPECT_GT(simple26, samples / 50);
  EXPECT_GT(simple6, samples / 50);
  EXPECT_LT(simple26, samples - samples / 50);
}

TEST(SimplePoint, CentreIsIgnored)
{
  std::mt19937 rng(7);
  for (int i = 0; i < 10000; ++i)
  {
    const uint32_t code = rng() & neighbourhood::kAll;
    EXPECT_EQ(isSimple26(code | neighbourhood::kCentre), isSimple26(code & ~neighbourhood::kCentre));
    EXPECT_EQ(isSimple6(code | neighbourhood::kCentre), isSimple6(code & ~neighbourhood::kCentre));
  }
}

TEST(SimplePoint, NeighbourhoodCodeTreatsOutsideAsBackground)
{
  shapes::BinaryVolume v({ 3, 3, 3 });
  v.box(0, 0, 0, 2, 2, 2);
  EXPECT_EQ(neighbourhoodCode(v.data(), v.dims, 1, 1, 1), neighbourhood::kAll);
  const uint32_t corner = neighbourhoodCode(v.data(), v.dims, 0, 0, 0);
  // Only offsets with all components in {0, +1} are inside the grid.
  EXPECT_EQ(__builtin_popcount(corner), 8);
  EXPECT_TRUE(isSimple26(corner));
}

// Deleting simple points one after another never changes the Betti numbers.
TEST(SimplePoint, DeletingSimplePointsKeepsTopology)
{
  std::mt19937 rng(99);
  for (Connectivity c : { Connectivity::TwentySix, Connectivity::Six })
  {
    for (int trial = 0; trial < 30; ++trial)
    {
      shapes::BinaryVolume v = shapes::randomVolume({ 9, 8, 7 }, 0.55, rng);
      const BettiNumbers before = computeBettiNumbers(v.data(), v.dims, c);
      int deleted = 0;
      for (int step = 0; step < 200; ++step)
      {
        const int64_t x = rng() % v.dims.nx, y = rng() % v.dims.ny, z = rng() % v.dims.nz;
        if (!v.at(x, y, z))
          continue;
        if (isSimplePoint(neighbourhoodCode(v.data(), v.dims, x, y, z), c))
        {
          v.at(x, y, z) = 0;
          ++deleted;
        }
      }
      EXPECT_GT(deleted, 0);
      EXPECT_EQ(computeBettiNumbers(v.data(), v.dims, c), before);
    }
  }
}

// The thinning reads its mask in bits: the code of every voxel, borders and
// corners included, is the byte mask's, on random masks of any density.
TEST(SimplePoint, BitMaskCodeEqualsByteMaskCode)
{
  std::mt19937 rng(7);
  for (double density : { 0.05, 0.5, 0.95 })
  {
    shapes::BinaryVolume v = shapes::randomVolume({ 13, 9, 70 }, density, rng); // rows across word boundaries
    const VoxelBits bits = VoxelBits::of(v.data(), v.dims.voxelCount());
    int64_t checked = 0;
    for (int64_t z = 0; z < v.dims.nz; ++z)
      for (int64_t y = 0; y < v.dims.ny; ++y)
        for (int64_t x = 0; x < v.dims.nx; ++x, ++checked)
          ASSERT_EQ(neighbourhoodCode(bits, v.dims, x, y, z), neighbourhoodCode(v.data(), v.dims, x, y, z))
            << x << " " << y << " " << z << " at density " << density;
    EXPECT_EQ(checked, v.dims.voxelCount());
  }
}

TEST(SimplePoint, BitMaskVisitsItsSetVoxelsInOrder)
{
  std::mt19937 rng(8);
  shapes::BinaryVolume v = shapes::randomVolume({ 17, 11, 5 }, 0.3, rng);
  const VoxelBits bits = VoxelBits::of(v.data(), v.dims.voxelCount());
  std::vector<int64_t> visited, expected;
  bits.forEachSet([&](int64_t i) { visited.push_back(i); });
  for (int64_t i = 0; i < v.dims.voxelCount(); ++i)
    if (v.data()[i])
      expected.push_back(i);
  EXPECT_EQ(visited, expected);
  EXPECT_GT(expected.size(), 100u);
}
