#include "SoilPlane.h"

#include "KernelDensity.h"

#include "StemAxis.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace toporoot
{

SoilPlane findSoilPlane(const RootSkeleton& s, const HierarchyResult& h, const std::vector<RootTraitRow>& traits,
  const SoilParameters& p)
{
  if (traits.size() != h.roots.size())
    throw std::invalid_argument("the traits do not belong to the hierarchy");
  if (!(p.bandwidthFactor > 0) || !(p.slabFactor > 0) || !(p.maximumTilt >= 0 && p.maximumTilt <= 90))
    throw std::invalid_argument("the soil plane's bandwidth and slab must be positive and its tilt 0 to 90 degrees");
  SoilPlane plane;
  const auto stem = std::find_if(
    h.roots.begin(), h.roots.end(), [](const HierarchyRoot& r) { return r.level == 0 && !r.points.empty(); });
  if (stem == h.roots.end())
    return plane;
  // The first stem (the main one: tillers' planes are the same soil).
  const StemAxis axis(s, stem->points);
  const Point3 g = unit(h.growth);
  const Point3& top = axis.top();
  std::vector<Point3> bases;
  std::vector<double> depth; // along the growth direction, from the stem's top
  for (size_t k = 0; k < traits.size(); ++k)
    if (h.roots[k].level == 2)
    {
      bases.push_back(traits[k].base);
      depth.push_back(dot(subtract(traits[k].base, top), g));
    }
  plane.laterals = static_cast<int64_t>(bases.size());
  if (static_cast<int>(bases.size()) < std::max(1, p.minimumLaterals) || !(axis.radius() > 0))
    return plane;

  const GridDensity grid = gaussianDensity(depth, p.bandwidthFactor * axis.radius());
  const std::vector<double>& density = grid.values;
  const double low = grid.low, step = grid.step;
  const size_t peak = static_cast<size_t>(std::max_element(density.begin(), density.end()) - density.begin());
  size_t i = peak;
  while (i > 0 && density[i] > 0.5 * density[peak])
    --i;
  // Linear between the cell below half the peak and the one above it.
  double soil = low + static_cast<double>(i) * step;
  if (i < peak && density[i + 1] != density[i])
    soil += step * (0.5 * density[peak] - density[i]) / (density[i + 1] - density[i]);

  // The plane through the slab below the soil line.
  std::vector<Point3> slab;
  for (size_t k = 0; k < bases.size(); ++k)
    if (depth[k] >= soil && depth[k] <= soil + p.slabFactor * axis.radius())
      slab.push_back(bases[k]);
  Point3 normal = g;
  if (slab.size() >= 3)
  {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Point3& x : slab)
      mean += Eigen::Vector3d(x[0], x[1], x[2]) / static_cast<double>(slab.size());
    Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
    for (const Point3& x : slab)
    {
      const Eigen::Vector3d d = Eigen::Vector3d(x[0], x[1], x[2]) - mean;
      c += d * d.transpose();
    }
    // Eigenvalues in increasing order: the first vector is the least spread.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(c);
    if (solver.info() == Eigen::Success && solver.eigenvalues()[1] > 0)
    {
      const Eigen::Vector3d e = solver.eigenvectors().col(0);
      Point3 n{ e[0], e[1], e[2] };
      if (dot(n, g) < 0)
        n = scaled(n, -1);
      if (dot(n, g) >= std::cos(p.maximumTilt * M_PI / 180))
        normal = unit(n);
    }
  }
  // Where the soil line's height meets the stem (or the stem's line beyond it).
  const double stemDepth = dot(subtract(axis.pointAt(axis.length()), top), g);
  Point3 onStem;
  if (soil <= stemDepth || !(stemDepth > 0))
  {
    // The first point of the path at that depth.
    double lo = 0, hi = axis.length();
    for (int it = 0; it < 60; ++it)
    {
      const double mid = 0.5 * (lo + hi);
      (dot(subtract(axis.pointAt(mid), top), g) < soil ? lo : hi) = mid;
    }
    onStem = axis.pointAt(hi);
  }
  else
    onStem = add(axis.pointAt(axis.length()), scaled(g, soil - stemDepth));
  plane.found = true;
  plane.point = onStem;
  plane.normal = normal;
  return plane;
}

SoilPlane givenSoilPlane(const Point3& point, const Point3& normal, const Point3& growth)
{
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(point[k]) || !std::isfinite(normal[k]))
      throw std::invalid_argument("a soil plane needs a finite point and normal");
  if (!(dot(normal, normal) > 0))
    throw std::invalid_argument("a soil plane's normal must not be zero");
  SoilPlane plane;
  plane.found = plane.given = true;
  plane.point = point;
  plane.normal = unit(normal);
  if (dot(plane.normal, growth) < 0)
    plane.normal = scaled(plane.normal, -1);
  return plane;
}

int aboveSoil(const SoilPlane& plane, const Point3& x)
{
  if (!plane.found)
    return -1;
  return dot(subtract(x, plane.point), plane.normal) < 0 ? 1 : 0;
}

} // namespace toporoot
