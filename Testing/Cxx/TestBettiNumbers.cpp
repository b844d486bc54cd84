// Betti numbers of shapes whose topology is known analytically.
#include "BettiNumbers.h"
#include "ConnectedComponents.h"
#include "AnalyticShapes.h"

#include <gtest/gtest.h>

using namespace toporoot;
using Volume = shapes::BinaryVolume;

namespace
{
BettiNumbers betti(const Volume& v, Connectivity c)
{
  return computeBettiNumbers(v.data(), v.dims, c);
}

void expectBetti(const Volume& v, Connectivity c, int64_t b0, int64_t b1, int64_t b2)
{
  const BettiNumbers b = betti(v, c);
  EXPECT_EQ(b.b0, b0) << b.toString() << " connectivity " << static_cast<int>(c);
  EXPECT_EQ(b.b1, b1) << b.toString() << " connectivity " << static_cast<int>(c);
  EXPECT_EQ(b.b2, b2) << b.toString() << " connectivity " << static_cast<int>(c);
  EXPECT_EQ(b.euler, b0 - b1 + b2);
}

void expectBettiBoth(const Volume& v, int64_t b0, int64_t b1, int64_t b2)
{
  expectBetti(v, Connectivity::TwentySix, b0, b1, b2);
  expectBetti(v, Connectivity::Six, b0, b1, b2);
}

const Connectivity kBoth[] = { Connectivity::TwentySix, Connectivity::Six };
} // namespace

TEST(BettiNumbers, EmptyImage)
{
  expectBettiBoth(Volume({ 6, 5, 4 }), 0, 0, 0);
}

TEST(BettiNumbers, FullImageIsOneBlock)
{
  Volume v({ 6, 5, 4 });
  v.box(0, 0, 0, 5, 4, 3);
  expectBettiBoth(v, 1, 0, 0);
}

TEST(BettiNumbers, OneVoxel)
{
  Volume v({ 3, 3, 3 });
  v.at(1, 1, 1) = 1;
  expectBettiBoth(v, 1, 0, 0);
  Volume corner({ 1, 1, 1 });
  corner.at(0, 0, 0) = 1;
  expectBettiBoth(corner, 1, 0, 0);
}

TEST(BettiNumbers, Islands)
{
  Volume v({ 20, 12, 9 });
  v.box(1, 1, 1, 3, 3, 3);
  v.box(6, 1, 1, 6, 1, 1);
  v.box(9, 5, 2, 14, 9, 7);
  v.box(17, 0, 0, 19, 11, 8); // touches the border
  expectBettiBoth(v, 4, 0, 0);
}

TEST(BettiNumbers, TorusGenusOne)
{
  Volume v({ 32, 32, 14 });
  v.paint(shapes::torus(15.5, 15.5, 6.5, 9.0, 3.5));
  expectBettiBoth(v, 1, 1, 0);
}

TEST(BettiNumbers, PiercedSlabsGenusOneToThree)
{
  for (int genus = 1; genus <= 3; ++genus)
  {
    SCOPED_TRACE(genus);
    expectBettiBoth(shapes::pierced(genus), 1, genus, 0);
  }
}

TEST(BettiNumbers, HollowSphere)
{
  Volume v({ 25, 25, 25 });
  v.paint(shapes::shell(12, 12, 12, 6.5, 10.5));
  expectBettiBoth(v, 1, 0, 1);
}

TEST(BettiNumbers, NestedShellsWithCore)
{
  Volume v({ 41, 41, 41 });
  v.paint(shapes::shell(20, 20, 20, 16.5, 19.5));
  v.paint(shapes::shell(20, 20, 20, 8.5, 12.5));
  v.paint(shapes::ball(20, 20, 20, 4.5));
  // Three components; the gap inside each shell is a cavity.
  expectBettiBoth(v, 3, 0, 2);
}

TEST(BettiNumbers, ShellOnTheGridBorderEnclosesACavity)
{
  // The border is background, so a shape filling the outer layer of the grid
  // still encloses the inside.
  Volume v({ 7, 6, 5 });
  v.box(0, 0, 0, 6, 5, 4);
  v.box(1, 1, 1, 5, 4, 3, 0);
  expectBettiBoth(v, 1, 0, 1);
}

TEST(BettiNumbers, RingThroughTheBorder)
{
  // A square ring in the z = 0 plane whose outer edge lies on the border.
  Volume v({ 8, 8, 3 });
  v.box(0, 0, 0, 7, 7, 0);
  v.box(2, 2, 0, 5, 5, 0, 0);
  expectBettiBoth(v, 1, 1, 0);
}

TEST(BettiNumbers, DiagonalContactsDependOnConnectivity)
{
  // Two voxels sharing only an edge: one component under 26, two under 6.
  Volume pair({ 4, 4, 4 });
  pair.at(1, 1, 1) = 1;
  pair.at(2, 2, 1) = 1;
  expectBetti(pair, Connectivity::TwentySix, 1, 0, 0);
  expectBetti(pair, Connectivity::Six, 2, 0, 0);

  // Four voxels in a diamond touching at edges: a loop under 26 only.
  Volume diamond({ 5, 5, 3 });
  diamond.at(2, 1, 1) = 1;
  diamond.at(3, 2, 1) = 1;
  diamond.at(2, 3, 1) = 1;
  diamond.at(1, 2, 1) = 1;
  expectBetti(diamond, Connectivity::TwentySix, 1, 1, 0);
  expectBetti(diamond, Connectivity::Six, 4, 0, 0);

  // A 3x3x3 shell with one corner removed: the hollow centre touches the hole
  // only at a vertex. A 6-connected background (shape 26) cannot pass, so the
  // cavity stays; a 26-connected background (shape 6) leaks in.
  Volume leaky({ 5, 5, 5 });
  leaky.box(1, 1, 1, 3, 3, 3);
  leaky.at(2, 2, 2) = 0;
  leaky.at(1, 1, 1) = 0;
  expectBetti(leaky, Connectivity::TwentySix, 1, 0, 1);
  expectBetti(leaky, Connectivity::Six, 1, 0, 0);
}

TEST(BettiNumbers, EulerMatchesCellCountsOfOneCube)
{
  Volume v({ 1, 1, 1 });
  v.at(0, 0, 0) = 1;
  for (Connectivity c : kBoth)
    EXPECT_EQ(eulerCharacteristic(v.data(), v.dims, c), 1);
  Volume two({ 2, 1, 1 });
  two.box(0, 0, 0, 1, 0, 0);
  for (Connectivity c : kBoth)
    EXPECT_EQ(eulerCharacteristic(two.data(), two.dims, c), 1);
}

TEST(BettiNumbers, ComplementDuality)
{
  // For a shape strictly inside the grid, the 26-shape and its 6-complement
  // (with the border) are Alexander dual: b0 of the shape = cavities of the
  // padded complement, and so on. Checks both code paths against each other on
  // random shapes, independently of any reference implementation.
  std::mt19937 rng(2024);
  for (int trial = 0; trial < 100; ++trial)
  {
    Volume inner = shapes::randomVolume({ 6, 5, 7 }, 0.5, rng);
    Volume padded({ 8, 7, 9 });
    Volume complement({ 8, 7, 9 });
    for (int64_t z = 0; z < 9; ++z)
      for (int64_t y = 0; y < 7; ++y)
        for (int64_t x = 0; x < 8; ++x)
        {
          const bool in = x >= 1 && y >= 1 && z >= 1 && x <= 6 && y <= 5 && z <= 7 &&
            inner.at(x - 1, y - 1, z - 1);
          padded.at(x, y, z) = in;
          complement.at(x, y, z) = !in;
        }
    for (Connectivity c : kBoth)
    {
      const BettiNumbers s = betti(padded, c);
      // The complement fills the border layer, whose outside is background: its
      // components are the outer one (touching the border) plus islands.
      const BettiNumbers k = betti(complement, dualConnectivity(c));
      EXPECT_EQ(s.b0, k.b2) << s.toString() << " / " << k.toString();
      EXPECT_EQ(s.b1, k.b1) << s.toString() << " / " << k.toString();
      EXPECT_EQ(s.b2, k.b0 - 1) << s.toString() << " / " << k.toString();
    }
  }
}

TEST(ConnectedComponents, LabelsAndSizes)
{
  Volume v({ 10, 4, 4 });
  v.box(0, 0, 0, 2, 0, 0);
  v.box(5, 1, 1, 5, 2, 2);
  v.at(6, 3, 3) = 1; // corner contact with the previous block
  const ConnectedComponents six(v.data(), v.dims, true, Connectivity::Six);
  EXPECT_EQ(six.count(), 3);
  const ConnectedComponents full(v.data(), v.dims, true, Connectivity::TwentySix);
  EXPECT_EQ(full.count(), 2);
  const auto labels = full.labels();
  EXPECT_EQ(labels[v.dims.index(0, 0, 0)], 0);
  EXPECT_EQ(labels[v.dims.index(6, 3, 3)], labels[v.dims.index(5, 1, 1)]);
  EXPECT_EQ(labels[v.dims.index(9, 0, 0)], -1);
  const auto sizes = full.sizes();
  ASSERT_EQ(sizes.size(), 2u);
  EXPECT_EQ(sizes[0], 3);
  EXPECT_EQ(sizes[1], 5);
}

TEST(ConnectedComponents, BackgroundWithOutside)
{
  Volume v({ 5, 5, 5 });
  v.box(1, 1, 1, 3, 3, 3);
  v.at(2, 2, 2) = 0;
  const ConnectedComponents bg(v.data(), v.dims, false, Connectivity::Six, true);
  EXPECT_EQ(bg.count(), 2); // outside + cavity
  const auto labels = bg.labels();
  EXPECT_EQ(labels[v.dims.index(0, 0, 0)], 0);
  EXPECT_EQ(labels[v.dims.index(2, 2, 2)], 1);
  // A grid with no background still has the outside component.
  Volume full({ 2, 2, 2 });
  full.box(0, 0, 0, 1, 1, 1);
  EXPECT_EQ(ConnectedComponents(full.data(), full.dims, false, Connectivity::Six, true).count(), 1);
}
