// Convex hulls of point sets: the volume in 3D, the diameter in 2D.
#pragma once

#include "RootSkeleton.h"

#include <array>
#include <vector>

namespace toporoot
{

/// Volume of the convex hull of `points` (Qhull; 0 when they are coplanar or
/// fewer than four).
double convexHullVolume(const std::vector<Point3>& points);

/// The largest distance between two of the 2D points (exact, via their hull).
double diameter2D(std::vector<std::array<double, 2>> points);

} // namespace toporoot
