// Voxel grid geometry shared by every core algorithm.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace toporoot
{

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
  /// (x, y, z) of the voxel at `index`.
  std::array<int64_t, 3> coordinates(int64_t index) const
  {
    return { index % nx, (index / nx) % ny, index / (nx * ny) };
  }

  /// Calls visit(index) for each neighbour of (x, y, z) in the grid under
  /// `adjacency` (the 6 face neighbours, or all 26).
  template <typename Visit>
  void forEachNeighbour(int64_t x, int64_t y, int64_t z, Connectivity adjacency, Visit&& visit) const
  {
    const bool faces = adjacency == Connectivity::Six;
    for (int64_t dz = -1; dz <= 1; ++dz)
      for (int64_t dy = -1; dy <= 1; ++dy)
        for (int64_t dx = -1; dx <= 1; ++dx)
        {
          const int n = (dx != 0) + (dy != 0) + (dz != 0);
          if (n == 0 || (faces && n > 1) || !this->contains(x + dx, y + dy, z + dz))
            continue;
          visit(this->index(x + dx, y + dy, z + dz));
        }
  }

  /// The same for the voxel at `index`.
  template <typename Visit>
  void forEachNeighbourOf(int64_t index, Connectivity adjacency, Visit&& visit) const
  {
    const std::array<int64_t, 3> c = this->coordinates(index);
    this->forEachNeighbour(c[0], c[1], c[2], adjacency, visit);
  }

  template <typename Visit>
  void forEachNeighbour26(int64_t x, int64_t y, int64_t z, Visit&& visit) const
  {
    this->forEachNeighbour(x, y, z, Connectivity::TwentySix, visit);
  }
  std::string toString() const;
};

/// Accepts 6 or 26; throws std::invalid_argument otherwise.
Connectivity connectivityFromInt(int value);

} // namespace toporoot
