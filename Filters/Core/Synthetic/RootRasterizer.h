// Renders a root hierarchy (centrelines with a radius per point) as a signed
// distance image, the thesis' synthetic images (3.5.1): positive inside the
// roots, negative outside, world units, with optional per-voxel noise.
#pragma once

#include "Progress.h"
#include "RootSkeleton.h"

#include <cstdint>
#include <vector>

#include "Grid.h"

namespace toporoot
{

struct RasterGrid
{
  Point3 origin{ 0, 0, 0 }; // world position of voxel (0, 0, 0)
  double spacing = 1;       // cubic voxels
  GridDims dims;
};

/// A grid of cubic voxels of `spacing` covering every root tube of `s` (the
/// points' bounding box grown by their largest radius) plus `margin` world
/// units on every side. Throws std::invalid_argument when it would exceed
/// `maxVoxels` (a sentence with the size asked for).
RasterGrid gridAround(const RootSkeleton& s, double spacing, double margin, int64_t maxVoxels);

struct RasterParameters
{
  /// Distances are computed exactly within `band` world units of a root's
  /// surface; farther voxels get -band (they are background for any
  /// threshold above -band + noise).
  double band = 0.25;
  /// Uniform per-voxel noise in [-noise, noise] added to every voxel (the
  /// thesis' perturbation e, 0 to 0.08 cm).
  double noise = 0;
  uint64_t seed = 1;
  /// Polylines whose first point is a straight cut across the tube (an
  /// excavated crown's stem, a taproot's top) instead of a rounded end: the
  /// tube ends at the plane through that point across the polyline's first
  /// direction (for a straight root; the plane clips the whole polyline).
  std::vector<int> flatStarts;
};

/// Signed distance to the union of the tubes along `s.polylines` (each
/// segment a tapered capsule from radius[a] at a to radius[b] at b: the value
/// at x is r(t) - |x - c(t)| for the nearest axis point c(t), the usual
/// approximation of a cone's distance, exact for constant radius), maximum
/// over segments, then the noise. Reports progress over the segments.
std::vector<float> rasterizeSignedDistance(
  const RootSkeleton& s, const RasterGrid& grid, const RasterParameters& p, const ProgressRange& progress);

} // namespace toporoot
