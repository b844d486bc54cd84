// Voxel grid geometry shared by every core algorithm.
#pragma once

#include <cstdint>
#include <string>

namespace toporoot
{

/// Number of voxels along each axis. Voxel (x, y, z) is stored at index
/// x + nx * (y + ny * z), the order of vtkImageData point data.
struct GridDims
{
  int64_t nx = 0;
  int64_t ny = 0;
  int64_t nz = 0;

  int64_t voxelCount() const { return nx * ny * nz; }
  int64_t index(int64_t x, int64_t y, int64_t z) const { return x + nx * (y + ny * z); }
  bool contains(int64_t x, int64_t y, int64_t z) const
  {
    return x >= 0 && y >= 0 && z >= 0 && x < nx && y < ny && z < nz;
  }
  bool onBorder(int64_t x, int64_t y, int64_t z) const
  {
    return x == 0 || y == 0 || z == 0 || x == nx - 1 || y == ny - 1 || z == nz - 1;
  }
  bool operator==(const GridDims& o) const { return nx == o.nx && ny == o.ny && nz == o.nz; }
  std::string toString() const;
};

/// Digital connectivity of the shape. The background always takes the dual one
/// (26 for the shape means 6 for the background and vice versa) so that the
/// Jordan-Brouwer separation holds and Betti numbers are well defined.
///  - TwentySix: the shape is the union of closed voxel cubes.
///  - Six: the shape is the cubical complex on voxel centres (cells spanned by
///    voxels that are all in the shape).
enum class Connectivity : int
{
  Six = 6,
  TwentySix = 26
};

inline Connectivity dualConnectivity(Connectivity c)
{
  return c == Connectivity::Six ? Connectivity::TwentySix : Connectivity::Six;
}

/// Accepts 6 or 26; throws std::invalid_argument otherwise.
Connectivity connectivityFromInt(int value);

} // namespace toporoot
