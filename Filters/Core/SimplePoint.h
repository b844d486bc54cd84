// Simple-point test on the 3x3x3 neighbourhood of a voxel.
//
// A voxel is simple when adding it to, or removing it from, the shape changes
// no topology (components, handles, cavities). Following Bertrand & Malandain,
// for a 26-connected shape with 6-connected background, x is simple iff
//   T26(x, X) = 1: X in the 26-neighbourhood minus x has one 26-component, and
//   T6(x, ~X) = 1: the background in the 18-neighbourhood has exactly one
//                  6-component that is 6-adjacent to x.
// For a 6-connected shape the roles of shape and background swap, so the test
// is the 26 test on the complemented neighbourhood.
//
// The neighbourhood is a 27-bit code; both tests are geodesic flood fills done
// with shifts and masks on that word, so a test costs a few dozen instructions
// and needs no table (a 2^26-entry table would be 8 MiB and miss the cache on
// every random access).
#pragma once

#include "Grid.h"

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
constexpr bool in18Punctured(int dx, int dy, int dz)
{
  const int n = (dx != 0) + (dy != 0) + (dz != 0);
  return n == 1 || n == 2;
}

constexpr uint32_t kNotLowX = maskWhere(notLowX);
constexpr uint32_t kNotHighX = maskWhere(notHighX);
constexpr uint32_t kNotLowY = maskWhere(notLowY);
constexpr uint32_t kNotHighY = maskWhere(notHighY);
constexpr uint32_t kFaces = maskWhere(isFaceNeighbour);
constexpr uint32_t kPunctured18 = maskWhere(in18Punctured);
constexpr uint32_t kPunctured26 = kAll & ~kCentre;

/// Bits reachable from s in one 26-step (s included), inside the cube.
inline uint32_t dilate26(uint32_t s)
{
  s |= ((s << 1) & kNotLowX) | ((s >> 1) & kNotHighX);
  s |= ((s << 3) & kNotLowY) | ((s >> 3) & kNotHighY);
  s |= (s << 9) | (s >> 9);
  return s & kAll;
}

/// Bits reachable from s in one 6-step (s included), inside the cube.
inline uint32_t dilate6(uint32_t s)
{
  return (s | ((s << 1) & kNotLowX) | ((s >> 1) & kNotHighX) | ((s << 3) & kNotLowY) |
           ((s >> 3) & kNotHighY) | (s << 9) | (s >> 9)) &
    kAll;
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

/// True when exactly one 6-component of `set` contains bits of `anchors`
/// (anchors must be a subset of set and non-empty).
inline bool oneComponentHolds6(uint32_t set, uint32_t anchors)
{
  uint32_t reached = anchors & (~anchors + 1);
  for (;;)
  {
    const uint32_t next = dilate6(reached) & set;
    if (next == reached)
      return (anchors & ~reached) == 0;
    reached = next;
  }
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
  const uint32_t back = ~code & kPunctured18;
  const uint32_t backFaces = back & kFaces;
  if (backFaces == 0)
    return false; // interior point: removing it creates a cavity
  return singleComponent26(fore) && oneComponentHolds6(back, backFaces);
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
