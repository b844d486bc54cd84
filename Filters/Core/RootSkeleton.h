// A skeleton as the architecture stage sees it: points with a radius, and
// polylines through them (our branches, a hierarchy's roots, or the single
// edges of another tool's skeleton). Polylines that share a point meet there.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace toporoot
{

using Point3 = std::array<double, 3>;

struct RootSkeleton
{
  std::vector<Point3> points;            // world coordinates
  std::vector<double> radius;            // per point, world units
  std::vector<std::vector<int32_t>> polylines; // point ids, at least two each

  int32_t pointCount() const { return static_cast<int32_t>(this->points.size()); }
};

double distance(const Point3& a, const Point3& b);
/// Length of the polyline through `ids`.
double polylineLength(const RootSkeleton& s, const std::vector<int32_t>& ids);

/// Throws std::invalid_argument with one sentence when the skeleton cannot be
/// analysed: no points or polylines, a polyline of fewer than two points, an
/// id out of range, a NaN or infinite coordinate or radius, a negative radius.
void validateSkeleton(const RootSkeleton& s);

} // namespace toporoot
