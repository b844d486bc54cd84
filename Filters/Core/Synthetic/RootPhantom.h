// Synthetic root systems with known architecture, rasterised into a mask.
#pragma once

#include "Grid.h"

#include <array>
#include <cstdint>
#include <vector>

namespace toporoot
{

struct RootPhantomParameters
{
  int64_t size = 256;          // voxels along each axis (a cube)
  uint64_t seed = 1;
  int nodalRoots = 12;         // emerging from the stem in whorls
  int whorls = 3;
  int lateralsPerNodal = 6;
  double stemRadius = 0.025;   // fractions of the size
  double nodalRadius = 0.009;
  double lateralRadius = 0.004;
};

struct PhantomRoot
{
  std::vector<std::array<double, 3>> centreline; // voxel coordinates, from base to tip
  double radius = 0;                             // voxels
  int level = 0;                                 // 0 stem, 1 nodal, 2 lateral
  int parent = -1;
  double length() const;
};

struct RootPhantom
{
  GridDims dims;
  std::vector<uint8_t> mask; // 1 = root
  std::vector<PhantomRoot> roots;
  /// Sum of centreline lengths, each root from where it leaves its parent's
  /// axis to its tip: what a skeleton of the mask should measure.
  double totalLength() const;
};

/// A stem down the middle, nodal roots leaving it in whorls and bending down,
/// and lateral roots along the nodal roots; tubes with rounded tips.
RootPhantom makeRootPhantom(const RootPhantomParameters& parameters);

} // namespace toporoot
