#include "ConvexHull.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace toporoot
{
namespace
{

struct Face
{
  int a, b, c;
  Point3 normal; // outward, not normalised
  bool alive = true;
};
} // namespace

double convexHullVolume(const std::vector<Point3>& p)
{
  const int n = static_cast<int>(p.size());
  if (n < 4)
    return 0;
  // Scale for tolerances.
  Point3 lo = p[0], hi = p[0];
  for (const Point3& q : p)
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], q[k]);
      hi[k] = std::max(hi[k], q[k]);
    }
  const double extent = std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2] });
  if (!(extent > 0))
    return 0;
  const double eps = 1e-10 * extent;
  // Initial tetrahedron from extreme points.
  int i0 = 0;
  for (int i = 1; i < n; ++i)
    if (p[i][0] < p[i0][0])
      i0 = i;
  int i1 = i0;
  for (int i = 0; i < n; ++i)
    if (distance(p[i], p[i0]) > distance(p[i1], p[i0]))
      i1 = i;
  int i2 = -1;
  double best = eps * extent;
  for (int i = 0; i < n; ++i)
  {
    const double a = std::sqrt(dot(cross(subtract(p[i1], p[i0]), subtract(p[i], p[i0])), cross(subtract(p[i1], p[i0]), subtract(p[i], p[i0]))));
    if (a > best)
    {
      best = a;
      i2 = i;
    }
  }
  if (i2 < 0)
    return 0;
  const Point3 n012 = cross(subtract(p[i1], p[i0]), subtract(p[i2], p[i0]));
  int i3 = -1;
  best = eps * std::sqrt(dot(n012, n012));
  for (int i = 0; i < n; ++i)
  {
    const double v = std::abs(dot(n012, subtract(p[i], p[i0])));
    if (v > best)
    {
      best = v;
      i3 = i;
    }
  }
  if (i3 < 0)
    return 0;
  const Point3 inside{ (p[i0][0] + p[i1][0] + p[i2][0] + p[i3][0]) / 4,
    (p[i0][1] + p[i1][1] + p[i2][1] + p[i3][1]) / 4, (p[i0][2] + p[i1][2] + p[i2][2] + p[i3][2]) / 4 };
  std::vector<Face> faces;
  auto addFace = [&](int a, int b, int c) {
    Face f{ a, b, c, cross(subtract(p[b], p[a]), subtract(p[c], p[a])) };
    if (dot(f.normal, subtract(inside, p[a])) > 0)
    {
      std::swap(f.b, f.c);
      f.normal = { -f.normal[0], -f.normal[1], -f.normal[2] };
    }
    faces.push_back(f);
  };
  addFace(i0, i1, i2);
  addFace(i0, i1, i3);
  addFace(i0, i2, i3);
  addFace(i1, i2, i3);
  std::vector<int> visible;
  std::map<std::pair<int, int>, int> edges; // directed edge -> count of visible faces holding it
  for (int i = 0; i < n; ++i)
  {
    if (i == i0 || i == i1 || i == i2 || i == i3)
      continue;
    visible.clear();
    for (int f = 0; f < static_cast<int>(faces.size()); ++f)
      if (faces[f].alive)
      {
        const Face& face = faces[f];
        const double norm = std::sqrt(dot(face.normal, face.normal));
        if (dot(face.normal, subtract(p[i], p[face.a])) > eps * norm)
          visible.push_back(f);
      }
    if (visible.empty())
      continue;
    // Horizon: directed edges of visible faces whose reverse is not in a visible face.
    edges.clear();
    for (int f : visible)
    {
      const Face& face = faces[f];
      for (auto e : { std::make_pair(face.a, face.b), std::make_pair(face.b, face.c), std::make_pair(face.c, face.a) })
        ++edges[e];
      faces[f].alive = false;
    }
    for (const auto& [e, count] : edges)
      if (!edges.count({ e.second, e.first }))
        addFace(e.first, e.second, i);
  }
  double volume = 0;
  for (const Face& f : faces)
    if (f.alive)
      volume += dot(subtract(p[f.a], inside), cross(subtract(p[f.b], inside), subtract(p[f.c], inside)));
  return std::abs(volume) / 6.0;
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
