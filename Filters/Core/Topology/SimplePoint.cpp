#include "SimplePoint.h"

namespace toporoot
{

NeighbourhoodCode neighbourhoodCode(
  const uint8_t* mask, const GridDims& dims, int64_t x, int64_t y, int64_t z)
{
  if (x > 0 && y > 0 && z > 0 && x < dims.nx - 1 && y < dims.ny - 1 && z < dims.nz - 1)
  {
    return interiorNeighbourhoodCode(mask, dims, dims.index(x, y, z));
  }
  NeighbourhoodCode code = 0;
  for (int dz = -1; dz <= 1; ++dz)
  {
    for (int dy = -1; dy <= 1; ++dy)
    {
      for (int dx = -1; dx <= 1; ++dx)
      {
        const int64_t xx = x + dx, yy = y + dy, zz = z + dz;
        if (dims.contains(xx, yy, zz) && mask[dims.index(xx, yy, zz)] != 0)
        {
          code |= 1u << neighbourhood::bitOf(dx, dy, dz);
        }
      }
    }
  }
  return code;
}

} // namespace toporoot
