#include "ConvexHull.h"

extern "C"
{
#include <libqhull_r/qhull_ra.h>
}

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace toporoot
{

double convexHullVolume(const std::vector<Point3>& p)
{
  if (p.size() < 4)
    return 0;
  std::vector<coordT> coordinates;
  coordinates.reserve(3 * p.size());
  for (const Point3& x : p)
    coordinates.insert(coordinates.end(), { x[0], x[1], x[2] });
  // Qhull reports through a FILE*; a flat or degenerate set is an error
  // ("initial simplex is flat"), whose volume is 0, and stays off the terminal.
  static FILE* const quiet = std::fopen("/dev/null", "w");
  qhT state;
  qhT* qh = &state;
  qh_zero(qh, quiet);
  char options[] = "qhull Qt";
  const int failed = qh_new_qhull(qh, 3, static_cast<int>(p.size()), coordinates.data(), False, options, nullptr,
    quiet);
  double volume = 0;
  if (!failed)
  {
    qh_getarea(qh, qh->facet_list);
    volume = qh->totvol;
  }
  qh_freeqhull(qh, !qh_ALL);
  int shortMemory = 0, longMemory = 0;
  qh_memfreeshort(qh, &shortMemory, &longMemory);
  return volume;
}

double diameter2D(std::vector<std::array<double, 2>> points)
{
  if (points.size() < 2)
    return 0;
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 2)
    return 0;
  // Monotone chain hull.
  auto turn = [](const std::array<double, 2>& o, const std::array<double, 2>& a, const std::array<double, 2>& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  std::vector<std::array<double, 2>> hull(2 * points.size());
  size_t k = 0;
  for (size_t i = 0; i < points.size(); ++i)
  {
    while (k >= 2 && turn(hull[k - 2], hull[k - 1], points[i]) <= 0)
      --k;
    hull[k++] = points[i];
  }
  for (size_t i = points.size() - 1, t = k + 1; i-- > 0;)
  {
    while (k >= t && turn(hull[k - 2], hull[k - 1], points[i]) <= 0)
      --k;
    hull[k++] = points[i];
  }
  hull.resize(k > 1 ? k - 1 : k);
  double best = 0;
  for (size_t a = 0; a < hull.size(); ++a)
    for (size_t b = a + 1; b < hull.size(); ++b)
      best = std::max(best, std::hypot(hull[a][0] - hull[b][0], hull[a][1] - hull[b][1]));
  return best;
}

} // namespace toporoot
