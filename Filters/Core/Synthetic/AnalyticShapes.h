// Analytic voxel shapes with known topology: for the demo, tests and benchmarks.
#pragma once

#include "Grid.h"

#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

namespace toporoot
{
namespace shapes
{

/// A binary volume (1 = shape) with its dimensions.
struct BinaryVolume
{
  GridDims dims;
  std::vector<uint8_t> voxels;

  explicit BinaryVolume(GridDims d)
    : dims(d)
    , voxels(static_cast<size_t>(d.voxelCount()), 0)
  {
  }
  uint8_t& at(int64_t x, int64_t y, int64_t z) { return voxels[dims.index(x, y, z)]; }
  uint8_t at(int64_t x, int64_t y, int64_t z) const { return voxels[dims.index(x, y, z)]; }
  const uint8_t* data() const { return voxels.data(); }

  /// Sets every voxel whose centre satisfies `inside` to `value`.
  void paint(const std::function<bool(double, double, double)>& inside, uint8_t value = 1)
  {
    for (int64_t z = 0; z < dims.nz; ++z)
      for (int64_t y = 0; y < dims.ny; ++y)
        for (int64_t x = 0; x < dims.nx; ++x)
          if (inside(double(x), double(y), double(z)))
            at(x, y, z) = value;
  }
  void box(int64_t x0, int64_t y0, int64_t z0, int64_t x1, int64_t y1, int64_t z1,
    uint8_t value = 1)
  {
    for (int64_t z = z0; z <= z1; ++z)
      for (int64_t y = y0; y <= y1; ++y)
        for (int64_t x = x0; x <= x1; ++x)
          at(x, y, z) = value;
  }
};

/// Solid ring around the z axis through (cx, cy, cz): one component, one handle.
inline std::function<bool(double, double, double)> torus(
  double cx, double cy, double cz, double major, double minor)
{
  return [=](double x, double y, double z) {
    const double rho = std::hypot(x - cx, y - cy) - major;
    return rho * rho + (z - cz) * (z - cz) <= minor * minor;
  };
}

inline std::function<bool(double, double, double)> ball(
  double cx, double cy, double cz, double radius)
{
  return [=](double x, double y, double z) {
    const double dx = x - cx, dy = y - cy, dz = z - cz;
    return dx * dx + dy * dy + dz * dz <= radius * radius;
  };
}

/// Spherical shell inner < |p - c| <= outer: one component enclosing one cavity.
inline std::function<bool(double, double, double)> shell(
  double cx, double cy, double cz, double inner, double outer)
{
  return [=](double x, double y, double z) {
    const double dx = x - cx, dy = y - cy, dz = z - cz;
    const double r2 = dx * dx + dy * dy + dz * dz;
    return r2 > inner * inner && r2 <= outer * outer;
  };
}

/// A slab pierced by `genus` square holes: one component with `genus` handles.
/// The holes are 3x3 and the walls between them 2 voxels thick, so the shape has
/// the same topology for both connectivities.
inline BinaryVolume pierced(int genus)
{
  BinaryVolume v({ 5 * genus + 6, 11, 8 });
  v.box(1, 1, 1, v.dims.nx - 2, v.dims.ny - 2, v.dims.nz - 2);
  for (int h = 0; h < genus; ++h)
  {
    const int64_t x0 = 3 + 5 * h;
    v.box(x0, 4, 0, x0 + 2, 6, v.dims.nz - 1, 0);
  }
  return v;
}

/// Random volume where each voxel is in the shape with probability `density`.
inline BinaryVolume randomVolume(GridDims dims, double density, std::mt19937& rng)
{
  BinaryVolume v(dims);
  std::bernoulli_distribution in(density);
  for (auto& voxel : v.voxels)
    voxel = in(rng) ? 1 : 0;
  return v;
}

} // namespace shapes
} // namespace toporoot
