#include "RootSkeleton.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace toporoot
{

double distance(const Point3& a, const Point3& b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
    (a[2] - b[2]) * (a[2] - b[2]));
}

double polylineLength(const RootSkeleton& s, const std::vector<int32_t>& ids)
{
  double length = 0;
  for (size_t i = 1; i < ids.size(); ++i)
    length += distance(s.points[ids[i - 1]], s.points[ids[i]]);
  return length;
}

void validateSkeleton(const RootSkeleton& s)
{
  if (s.points.empty() || s.polylines.empty())
    throw std::invalid_argument("the skeleton is empty: it has no branches");
  if (s.radius.size() != s.points.size())
    throw std::invalid_argument("the skeleton needs one radius per point");
  for (size_t i = 0; i < s.points.size(); ++i)
  {
    for (double c : s.points[i])
      if (!std::isfinite(c))
        throw std::invalid_argument("point " + std::to_string(i) + " of the skeleton has a NaN or infinite coordinate");
    if (!std::isfinite(s.radius[i]) || s.radius[i] < 0)
      throw std::invalid_argument("point " + std::to_string(i) +
        " of the skeleton has a NaN, infinite or negative radius");
  }
  for (size_t k = 0; k < s.polylines.size(); ++k)
  {
    if (s.polylines[k].size() < 2)
      throw std::invalid_argument("polyline " + std::to_string(k) + " of the skeleton has fewer than two points");
    for (int32_t id : s.polylines[k])
      if (id < 0 || id >= s.pointCount())
        throw std::invalid_argument("polyline " + std::to_string(k) + " refers to a point that does not exist");
  }
  // Repeated ids (self loops) and points on top of each other are no
  // branch: a skeleton made only of them has nothing to analyse.
  double length = 0;
  for (const auto& line : s.polylines)
    length += polylineLength(s, line);
  if (!(length > 0))
    throw std::invalid_argument("the skeleton has no extent: its polylines only repeat points (self loops) "
                                "or join points at the same place");
}

} // namespace toporoot
