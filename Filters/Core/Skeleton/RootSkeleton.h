// A skeleton as the architecture stage sees it: points with a radius, and
// polylines through them (our branches, a hierarchy's roots, or the single
// edges of another tool's skeleton). Polylines that share a point meet there.
#pragma once

#include <array>
#include <cmath>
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

// Vector arithmetic on points, shared by the geometry of the architecture stage.
inline Point3 add(const Point3& a, const Point3& b) { return { a[0] + b[0], a[1] + b[1], a[2] + b[2] }; }
inline Point3 subtract(const Point3& a, const Point3& b) { return { a[0] - b[0], a[1] - b[1], a[2] - b[2] }; }
inline Point3 scaled(const Point3& a, double s) { return { a[0] * s, a[1] * s, a[2] * s }; }
inline double dot(const Point3& a, const Point3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Point3 cross(const Point3& a, const Point3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
/// `v` times the reciprocal of its length (undefined for a zero vector): the
/// phantom generators' normalisation, whose last bits their outputs keep.
inline Point3 normalised(const Point3& v) { return scaled(v, 1.0 / std::sqrt(dot(v, v))); }
/// `v` divided by its length (`v` itself when it has none).
inline Point3 unit(Point3 v)
{
  const double norm = std::sqrt(dot(v, v));
  if (norm > 0)
    for (double& c : v)
      c /= norm;
  return v;
}
/// Length of the polyline through `ids`.
double polylineLength(const RootSkeleton& s, const std::vector<int32_t>& ids);

/// Throws std::invalid_argument with one sentence when the skeleton cannot be
/// analysed: no points or polylines, a polyline of fewer than two points, an
/// id out of range, a NaN or infinite coordinate or radius, a negative radius.
void validateSkeleton(const RootSkeleton& s);

} // namespace toporoot
