#include "SimplePoint.h"

namespace toporoot
{

namespace
{
// The 27 voxels around (x, y, z) in the code's bit order, whatever holds the
// mask: `in(index)` says whether a voxel is shape.
template <typename In>
NeighbourhoodCode codeAround(const In& in, const GridDims& dims, int64_t x, int64_t y, int64_t z)
{
  NeighbourhoodCode code = 0;
  const bool interior = x > 0 && y > 0 && z > 0 && x < dims.nx - 1 && y < dims.ny - 1 && z < dims.nz - 1;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
      {
        const int64_t xx = x + dx, yy = y + dy, zz = z + dz;
        if ((interior || dims.contains(xx, yy, zz)) && in(dims.index(xx, yy, zz)))
          code |= 1u << neighbourhood::bitOf(dx, dy, dz);
      }
  return code;
}
} // namespace

NeighbourhoodCode neighbourhoodCode(
  const uint8_t* mask, const GridDims& dims, int64_t x, int64_t y, int64_t z)
{
  if (x > 0 && y > 0 && z > 0 && x < dims.nx - 1 && y < dims.ny - 1 && z < dims.nz - 1)
    return interiorNeighbourhoodCode(mask, dims, dims.index(x, y, z));
  return codeAround([mask](int64_t i) { return mask[i] != 0; }, dims, x, y, z);
}

NeighbourhoodCode neighbourhoodCode(
  const VoxelBits& mask, const GridDims& dims, int64_t x, int64_t y, int64_t z)
{
  if (x > 0 && y > 0 && z > 0 && x < dims.nx - 1 && y < dims.ny - 1 && z < dims.nz - 1)
  {
    // Nine rows of three, in the code's bit order (as interiorNeighbourhoodCode).
    const int64_t sy = dims.nx, sz = dims.nx * dims.ny, first = dims.index(x, y, z) - 1;
    NeighbourhoodCode code = 0;
    int bit = 0;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy, bit += 3)
        code |= mask.threeFrom(first + dz * sz + dy * sy) << bit;
    return code;
  }
  return codeAround([&mask](int64_t i) { return mask.test(i); }, dims, x, y, z);
}

} // namespace toporoot
