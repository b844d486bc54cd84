// Cycles that go around the holes of a small voxel set (the junction
// clusters of a skeleton), for ring-ordered loop geometry.
#pragma once

#include "Grid.h"

#include <array>
#include <cstdint>
#include <vector>

namespace toporoot
{

/// Up to `count` cycles of the voxel graph of `voxels` (adjacency
/// `connectivity`) whose homology classes are independent: none is a sum of
/// the others and of boundaries of 2-cells (triangles of mutually adjacent
/// voxels for 26, whose flag complex has the homotopy type of the union of
/// closed cubes; unit squares of four voxels for 6). Shortest first among the
/// fundamental cycles of a breadth-first spanning forest, which generate all
/// cycles, so `count` <= b1 cycles are always found. Each cycle lists indices
/// into `voxels` in order around it; its last voxel is adjacent to its first.
/// Linear algebra over GF(2) on the edges: for small sets (hundreds of voxels).
std::vector<std::vector<int>> independentVoxelCycles(
  const std::vector<std::array<int64_t, 3>>& voxels, Connectivity connectivity, int count);

} // namespace toporoot
