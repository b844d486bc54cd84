#include "RootPhantom.h"

#include "RootSkeleton.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace toporoot
{
namespace
{
using Vec = std::array<double, 3>;

// Sets the voxels within `radius` of the segment [p, q].
void paintSegment(RootPhantom& out, const Vec& p, const Vec& q, double radius)
{
  const GridDims& d = out.dims;
  int64_t lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
  {
    lo[a] = std::max<int64_t>(0, static_cast<int64_t>(std::floor(std::min(p[a], q[a]) - radius)));
    hi[a] = std::min<int64_t>((a == 0 ? d.nx : a == 1 ? d.ny : d.nz) - 1,
      static_cast<int64_t>(std::ceil(std::max(p[a], q[a]) + radius)));
  }
  const Vec pq = { q[0] - p[0], q[1] - p[1], q[2] - p[2] };
  const double l2 = pq[0] * pq[0] + pq[1] * pq[1] + pq[2] * pq[2];
  for (int64_t z = lo[2]; z <= hi[2]; ++z)
    for (int64_t y = lo[1]; y <= hi[1]; ++y)
      for (int64_t x = lo[0]; x <= hi[0]; ++x)
      {
        const Vec v = { x - p[0], y - p[1], z - p[2] };
        double t = l2 > 0 ? (v[0] * pq[0] + v[1] * pq[1] + v[2] * pq[2]) / l2 : 0;
        t = std::clamp(t, 0.0, 1.0);
        const Vec c = { v[0] - t * pq[0], v[1] - t * pq[1], v[2] - t * pq[2] };
        if (c[0] * c[0] + c[1] * c[1] + c[2] * c[2] <= radius * radius)
          out.mask[d.index(x, y, z)] = 1;
      }
}

// A root growing from `start` in `direction`, bending towards gravity (-z is
// down in voxel terms: z grows downwards here) with a little wandering.
std::vector<Vec> grow(Vec start, Vec direction, double length, double bend, std::mt19937_64& rng,
  const GridDims& d, double margin)
{
  std::normal_distribution<double> wander(0.0, 0.08);
  std::vector<Vec> line{ start };
  const double step = 1.5;
  Vec p = start, dir = normalised(direction);
  for (double s = 0; s < length; s += step)
  {
    dir = normalised(add(dir, Vec{ wander(rng), wander(rng), bend + wander(rng) }));
    const Vec next = add(p, scaled(dir, step));
    if (next[0] < margin || next[1] < margin || next[2] < margin || next[0] > d.nx - 1 - margin ||
      next[1] > d.ny - 1 - margin || next[2] > d.nz - 1 - margin)
      break;
    p = next;
    line.push_back(p);
  }
  return line;
}
} // namespace

double PhantomRoot::length() const
{
  double l = 0;
  for (size_t i = 1; i < this->centreline.size(); ++i)
  {
    const Vec& a = this->centreline[i - 1];
    const Vec& b = this->centreline[i];
    l += distance(a, b);
  }
  return l;
}

double RootPhantom::totalLength() const
{
  double l = 0;
  for (const PhantomRoot& r : this->roots)
    l += r.length();
  return l;
}

RootPhantom makeRootPhantom(const RootPhantomParameters& p)
{
  RootPhantom out;
  const int64_t n = p.size;
  out.dims = { n, n, n };
  out.mask.assign(static_cast<size_t>(out.dims.voxelCount()), 0);
  std::mt19937_64 rng(p.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double size = static_cast<double>(n);
  const double margin = 3.0;

  // Stem: from the top (z small) straight down a third of the volume.
  PhantomRoot stem;
  stem.level = 0;
  stem.radius = p.stemRadius * size;
  const Vec top = { size / 2, size / 2, margin + stem.radius };
  const double stemLength = size / 3;
  for (double s = 0; s <= stemLength; s += 1.5)
    stem.centreline.push_back({ top[0], top[1], top[2] + s });
  out.roots.push_back(stem);

  for (int k = 0; k < p.nodalRoots; ++k)
  {
    const int whorl = k % std::max(1, p.whorls);
    const double depth = stemLength * (0.3 + 0.6 * whorl / std::max(1, p.whorls - 1 + (p.whorls == 1)));
    const double angle = 2 * M_PI * (k + 0.5 * whorl) / p.nodalRoots + 0.3 * unit(rng);
    const Vec base = { top[0], top[1], top[2] + depth };
    const Vec out_dir = { std::cos(angle), std::sin(angle), 0.25 };
    PhantomRoot nodal;
    nodal.level = 1;
    nodal.parent = 0;
    nodal.radius = p.nodalRadius * size * (0.8 + 0.4 * unit(rng));
    nodal.centreline = grow(base, out_dir, size * (0.45 + 0.3 * unit(rng)), 0.035, rng, out.dims,
      margin + nodal.radius);
    const int nodalIndex = static_cast<int>(out.roots.size());
    out.roots.push_back(nodal);
    const std::vector<Vec> line = out.roots[nodalIndex].centreline; // a copy: roots grows below
    for (int l = 0; l < p.lateralsPerNodal && line.size() > 20; ++l)
    {
      const size_t at = 10 + static_cast<size_t>((line.size() - 15) * (l + 0.5) / p.lateralsPerNodal);
      const Vec& a = line[at];
      const Vec& b = line[std::min(at + 1, line.size() - 1)];
      const Vec tangent = normalised(Vec{ b[0] - a[0], b[1] - a[1], b[2] - a[2] });
      // Perpendicular-ish: cross the tangent with a random vector.
      const Vec r = { unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5 };
      Vec side = { tangent[1] * r[2] - tangent[2] * r[1], tangent[2] * r[0] - tangent[0] * r[2],
        tangent[0] * r[1] - tangent[1] * r[0] };
      if (std::sqrt(dot(side, side)) < 1e-6)
        continue;
      PhantomRoot lateral;
      lateral.level = 2;
      lateral.parent = nodalIndex;
      lateral.radius = p.lateralRadius * size;
      lateral.centreline =
        grow(a, side, size * (0.06 + 0.08 * unit(rng)), 0.01, rng, out.dims, margin + lateral.radius);
      if (lateral.centreline.size() > 2)
        out.roots.push_back(lateral);
    }
  }
  for (const PhantomRoot& r : out.roots)
    for (size_t i = 1; i < r.centreline.size(); ++i)
      paintSegment(out, r.centreline[i - 1], r.centreline[i], r.radius);
  return out;
}

} // namespace toporoot
