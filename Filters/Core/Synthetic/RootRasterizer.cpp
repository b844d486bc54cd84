#include "RootRasterizer.h"

#include "Parallel.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace toporoot
{

RasterGrid gridAround(const RootSkeleton& s, double spacing, double margin, int64_t maxVoxels)
{
  if (!(spacing > 0 && std::isfinite(spacing)))
    throw std::invalid_argument("The voxel size must be a positive number.");
  if (!(margin >= 0 && std::isfinite(margin)))
    throw std::invalid_argument("The margin must not be negative.");
  if (s.points.empty())
    throw std::invalid_argument("There are no roots to render.");
  Point3 lo = s.points[0], hi = s.points[0];
  double radius = 0;
  for (size_t i = 0; i < s.points.size(); ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], s.points[i][a]);
      hi[a] = std::max(hi[a], s.points[i][a]);
    }
    radius = std::max(radius, s.radius[i]);
  }
  RasterGrid g;
  g.spacing = spacing;
  int64_t n[3];
  for (int a = 0; a < 3; ++a)
  {
    const double extent = hi[a] - lo[a] + 2 * (radius + margin);
    n[a] = static_cast<int64_t>(std::ceil(extent / spacing)) + 1;
    // Centred on the roots' box.
    g.origin[a] = (lo[a] + hi[a]) / 2 - spacing * (n[a] - 1) / 2.0;
  }
  g.dims = { n[0], n[1], n[2] };
  const double voxels = static_cast<double>(n[0]) * n[1] * n[2];
  if (voxels > static_cast<double>(maxVoxels))
    throw std::invalid_argument("A voxel size of " + std::to_string(spacing) + " gives " + std::to_string(n[0]) +
      " x " + std::to_string(n[1]) + " x " + std::to_string(n[2]) + " voxels, more than the limit of " +
      std::to_string(maxVoxels) + "; choose a larger voxel size.");
  return g;
}

std::vector<float> rasterizeSignedDistance(
  const RootSkeleton& s, const RasterGrid& g, const RasterParameters& p, const ProgressRange& progress)
{
  if (!(p.band > 0 && std::isfinite(p.band)))
    throw std::invalid_argument("The distance band must be positive.");
  if (!(p.noise >= 0 && std::isfinite(p.noise)))
    throw std::invalid_argument("The noise amplitude must not be negative.");
  const GridDims& d = g.dims;
  std::vector<float> image(static_cast<size_t>(d.voxelCount()), static_cast<float>(-p.band));

  // Segments, split among threads by z slab so that no two threads write the
  // same voxel: each thread paints only the slices it owns.
  struct Segment
  {
    Point3 a, b;
    double ra, rb;
    // A cut: the tube ends at the plane through `cut` across `normal` (unit,
    // pointing into the tube), so the value is at most (x - cut) . normal.
    bool clipped = false;
    Point3 cut, normal;
  };
  std::vector<Segment> segments;
  for (size_t l = 0; l < s.polylines.size(); ++l)
  {
    const auto& line = s.polylines[l];
    const bool flat =
      line.size() >= 2 && std::find(p.flatStarts.begin(), p.flatStarts.end(), static_cast<int>(l)) != p.flatStarts.end();
    const Point3 normal = flat ? unit(subtract(s.points[line[1]], s.points[line[0]])) : Point3{ 0, 0, 0 };
    for (size_t k = 1; k < line.size(); ++k)
      segments.push_back({ s.points[line[k - 1]], s.points[line[k]], s.radius[line[k - 1]], s.radius[line[k]], flat,
        s.points[line[0]], normal });
  }

  const double h = g.spacing;
  auto voxelRange = [&](double lo, double hi, int axis, int64_t& first, int64_t& last) {
    const int64_t n = axis == 0 ? d.nx : axis == 1 ? d.ny : d.nz;
    first = std::max<int64_t>(0, static_cast<int64_t>(std::floor((lo - g.origin[axis]) / h)));
    last = std::min<int64_t>(n - 1, static_cast<int64_t>(std::ceil((hi - g.origin[axis]) / h)));
  };
  // Segments go in batches; within a batch each thread paints only the z
  // slab it owns, so no two threads write one voxel, and progress and abort
  // are handled on the calling thread between batches.
  const int threads = std::max(1, std::min<int>(workerCount(), static_cast<int>(d.nz)));
  const int64_t slab = (d.nz + threads - 1) / threads;
  const size_t batch = 2048;
  for (size_t first = 0; first < segments.size(); first += batch)
  {
    progress.update(0.9 * static_cast<double>(first) / segments.size());
    const size_t last = std::min(segments.size(), first + batch);
    parallelFor(threads, [&](int64_t tb, int64_t te) {
      for (int64_t t = tb; t < te; ++t)
      {
        const int64_t zBegin = t * slab, zEnd = std::min(d.nz, zBegin + slab);
        for (size_t k = first; k < last; ++k)
        {
          const Segment& sg = segments[k];
          const double reach = std::max(sg.ra, sg.rb) + p.band;
          int64_t lo[3], hi[3];
          for (int a = 0; a < 3; ++a)
            voxelRange(std::min(sg.a[a], sg.b[a]) - reach, std::max(sg.a[a], sg.b[a]) + reach, a, lo[a], hi[a]);
          lo[2] = std::max(lo[2], zBegin);
          hi[2] = std::min(hi[2], zEnd - 1);
          const Point3 ab = { sg.b[0] - sg.a[0], sg.b[1] - sg.a[1], sg.b[2] - sg.a[2] };
          const double l2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
          for (int64_t z = lo[2]; z <= hi[2]; ++z)
            for (int64_t y = lo[1]; y <= hi[1]; ++y)
              for (int64_t x = lo[0]; x <= hi[0]; ++x)
              {
                const Point3 v = { g.origin[0] + x * h - sg.a[0], g.origin[1] + y * h - sg.a[1],
                  g.origin[2] + z * h - sg.a[2] };
                double u = l2 > 0 ? (v[0] * ab[0] + v[1] * ab[1] + v[2] * ab[2]) / l2 : 0;
                u = std::clamp(u, 0.0, 1.0);
                const double cx = v[0] - u * ab[0], cy = v[1] - u * ab[1], cz = v[2] - u * ab[2];
                double value = sg.ra + u * (sg.rb - sg.ra) - std::sqrt(cx * cx + cy * cy + cz * cz);
                if (sg.clipped)
                  value = std::min(value, (g.origin[0] + x * h - sg.cut[0]) * sg.normal[0] +
                      (g.origin[1] + y * h - sg.cut[1]) * sg.normal[1] + (g.origin[2] + z * h - sg.cut[2]) * sg.normal[2]);
                float& out = image[static_cast<size_t>(d.index(x, y, z))];
                if (value > out)
                  out = static_cast<float>(value);
              }
        }
      }
    });
  }
  progress.update(0.9);
  if (p.noise > 0)
  {
    // One generator per slice, seeded from (seed, slice): the same image for
    // any number of threads.
    parallelFor(d.nz, [&](int64_t zb, int64_t ze) {
      for (int64_t z = zb; z < ze; ++z)
      {
        std::mt19937_64 rng(p.seed * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(z));
        std::uniform_real_distribution<float> e(static_cast<float>(-p.noise), static_cast<float>(p.noise));
        float* slice = image.data() + z * d.nx * d.ny;
        for (int64_t i = 0; i < d.nx * d.ny; ++i)
          slice[i] += e(rng);
      }
    });
  }
  progress.update(1.0);
  return image;
}

} // namespace toporoot
