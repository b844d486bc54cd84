// Simple-point test on the 3x3x3 neighbourhood of a voxel.
//
// A voxel is simple when adding it to, or removing it from, the shape changes
// no topology (components, handles, cavities). For a 26-connected shape the
// shape is the union of closed voxel cubes; the cube of x meets the cubes of
// its shape neighbours in A, a subcomplex of the cube's boundary sphere, and x
// is simple iff A is contractible. For a subcomplex of the sphere that means
//   - A is connected: the shape neighbours form one 26-component (T26 = 1;
//     two neighbours' pieces of A meet iff the neighbours are 26-adjacent), and
//   - chi(A) = 1 (then b1(A) = b2(A) = 0; chi(A) = 2 is the interior point).
// This is the Euler-invariance plus connectivity criterion of Lee, Kashyap and
// Chu (1994); it implies the background condition T6 = 1 of Bertrand and
// Malandain. chi(A) is counted with shifts and popcounts (vertices, edges and
// faces of the cube covered by some neighbour), T26 with a flood fill on the
// 27-bit word, so a test costs a few dozen instructions and no table.
// For a 6-connected shape the roles of shape and background swap, so the test
// is the 26 test on the complemented neighbourhood.
#pragma once

#include "Grid.h"
#include "VoxelBits.h"

#include <cstdint>

namespace toporoot
{

/// Bit (dx+1) + 3(dy+1) + 9(dz+1) is the voxel at offset (dx, dy, dz); bit 13
/// is the centre. Bits 27..31 are zero.
using NeighbourhoodCode = uint32_t;

namespace neighbourhood
{
constexpr int kCentreBit = 13;
constexpr uint32_t kCentre = 1u << kCentreBit;
constexpr uint32_t kAll = (1u << 27) - 1;

constexpr int bitOf(int dx, int dy, int dz)
{
  return (dx + 1) + 3 * (dy + 1) + 9 * (dz + 1);
}

constexpr uint32_t maskWhere(bool (*keep)(int dx, int dy, int dz))
{
  uint32_t m = 0;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (keep(dx, dy, dz))
          m |= 1u << bitOf(dx, dy, dz);
  return m;
}

constexpr bool notLowX(int dx, int, int) { return dx != -1; }
constexpr bool notHighX(int dx, int, int) { return dx != 1; }
constexpr bool notLowY(int, int dy, int) { return dy != -1; }
constexpr bool notHighY(int, int dy, int) { return dy != 1; }
constexpr bool isFaceNeighbour(int dx, int dy, int dz)
{
  return (dx != 0) + (dy != 0) + (dz != 0) == 1;
}
// Block starts: (dx, dy, dz) in {-1, 0}^3 etc. pick the 2x2x2 (or 2x2x1)
// blocks of the neighbourhood that contain the centre.
constexpr bool isOctantStart(int dx, int dy, int dz)
{
  return dx <= 0 && dy <= 0 && dz <= 0;
}
constexpr bool isEdgeStartZ(int dx, int dy, int dz) { return dx <= 0 && dy <= 0 && dz == 0; }
constexpr bool isEdgeStartX(int dx, int dy, int dz) { return dx == 0 && dy <= 0 && dz <= 0; }
constexpr bool isEdgeStartY(int dx, int dy, int dz) { return dx <= 0 && dy == 0 && dz <= 0; }

constexpr uint32_t kNotLowX = maskWhere(notLowX);
constexpr uint32_t kNotHighX = maskWhere(notHighX);
constexpr uint32_t kNotLowY = maskWhere(notLowY);
constexpr uint32_t kNotHighY = maskWhere(notHighY);
constexpr uint32_t kFaces = maskWhere(isFaceNeighbour);
constexpr uint32_t kOctantStarts = maskWhere(isOctantStart);
constexpr uint32_t kEdgeStartsZ = maskWhere(isEdgeStartZ);
constexpr uint32_t kEdgeStartsX = maskWhere(isEdgeStartX);
constexpr uint32_t kEdgeStartsY = maskWhere(isEdgeStartY);
constexpr uint32_t kPunctured26 = kAll & ~kCentre;

/// Bits reachable from s in one 26-step (s included), inside the cube.
inline uint32_t dilate26(uint32_t s)
{
  s |= ((s << 1) & kNotLowX) | ((s >> 1) & kNotHighX);
  s |= ((s << 3) & kNotLowY) | ((s >> 3) & kNotHighY);
  s |= (s << 9) | (s >> 9);
  return s & kAll;
}

/// True when the set bits of `set` form one component under 26-adjacency.
inline bool singleComponent26(uint32_t set)
{
  uint32_t reached = set & (~set + 1);
  for (;;)
  {
    const uint32_t next = dilate26(reached) & set;
    if (next == reached)
      return reached == set;
    reached = next;
  }
}

/// Euler characteristic of the part of the centre cube's boundary covered by
/// the closed cubes of the set bits (centre excluded): vertices - edges + faces.
inline int boundaryEuler(uint32_t set)
{
  // OR over blocks: bit (dx, dy, dz) of orX is set if (dx, dy, dz) or (dx+1, dy, dz) is.
  // Only block starts inside the cube are read, so shifts need no masking.
  const uint32_t orX = set | (set >> 1);
  const uint32_t orXY = orX | (orX >> 3);
  const uint32_t orXYZ = orXY | (orXY >> 9);
  const uint32_t orY = set | (set >> 3);
  const uint32_t orYZ = orY | (orY >> 9);
  const uint32_t orXZ = orX | (orX >> 9);
  const int vertices = __builtin_popcount(orXYZ & kOctantStarts);
  const int edges = __builtin_popcount(orXY & kEdgeStartsZ) + __builtin_popcount(orYZ & kEdgeStartsX) +
    __builtin_popcount(orXZ & kEdgeStartsY);
  const int faces = __builtin_popcount(set & kFaces);
  return vertices - edges + faces;
}
} // namespace neighbourhood

/// Simple-point test for a 26-connected shape (6-connected background).
/// The centre bit is ignored.
inline bool isSimple26(NeighbourhoodCode code)
{
  using namespace neighbourhood;
  const uint32_t fore = code & kPunctured26;
  if (fore == 0)
    return false; // isolated point: removing it deletes a component
  return boundaryEuler(fore) == 1 && singleComponent26(fore);
}

/// Simple-point test for a 6-connected shape (26-connected background).
inline bool isSimple6(NeighbourhoodCode code)
{
  return isSimple26(~code & neighbourhood::kAll);
}

inline bool isSimplePoint(NeighbourhoodCode code, Connectivity c)
{
  return c == Connectivity::TwentySix ? isSimple26(code) : isSimple6(code);
}

/// Neighbourhood code of voxel (x, y, z) in a mask (nonzero = shape).
/// Voxels outside the grid count as background.
NeighbourhoodCode neighbourhoodCode(
  const uint8_t* mask, const GridDims& dims, int64_t x, int64_t y, int64_t z);

/// Same on a bit mask.
NeighbourhoodCode neighbourhoodCode(
  const VoxelBits& mask, const GridDims& dims, int64_t x, int64_t y, int64_t z);

/// Same, without bounds checks: (x, y, z) must not lie on the grid border.
inline NeighbourhoodCode interiorNeighbourhoodCode(
  const uint8_t* mask, const GridDims& dims, int64_t index)
{
  const int64_t sy = dims.nx;
  const int64_t sz = dims.nx * dims.ny;
  NeighbourhoodCode code = 0;
  int bit = 0;
  for (int dz = -1; dz <= 1; ++dz)
  {
    for (int dy = -1; dy <= 1; ++dy)
    {
      const uint8_t* row = mask + index + dz * sz + dy * sy;
      code |= static_cast<uint32_t>(row[-1] != 0) << bit;
      code |= static_cast<uint32_t>(row[0] != 0) << (bit + 1);
      code |= static_cast<uint32_t>(row[1] != 0) << (bit + 2);
      bit += 3;
    }
  }
  return code;
}

} // namespace toporoot
