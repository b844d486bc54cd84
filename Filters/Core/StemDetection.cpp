#include "StemDetection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace toporoot
{

void validateStemParameters(const StemParameters& p)
{
  if (!(p.lowerFraction > 0 && p.lowerFraction <= p.upperFraction && p.upperFraction <= 1))
    throw std::invalid_argument(
      "the stem thickness fractions must satisfy 0 < lower <= upper <= 1 of the thickest point");
  if (!(p.regionFactor >= 1))
    throw std::invalid_argument("the stem region factor must be at least 1 (times the stem radius)");
}

namespace
{
// The farthest reached point (ties: smallest id).
int32_t farthest(const std::vector<double>& d)
{
  int32_t best = -1;
  for (int32_t p = 0; p < static_cast<int32_t>(d.size()); ++p)
    if (std::isfinite(d[p]) && (best < 0 || d[p] > d[best]))
      best = p;
  return best;
}
} // namespace

StemResult detectStems(const RootSkeleton& s, const PointGraph& g, const std::vector<uint8_t>& allowed,
  const StemParameters& p)
{
  validateStemParameters(p);
  const int32_t n = s.pointCount();
  auto usable = [&](int32_t q) { return g.degree(q) > 0 && (allowed.empty() || allowed[q]); };
  StemResult r;
  r.stemOf.assign(n, -1);
  int32_t thickest = -1;
  Point3 centroid{ 0, 0, 0 };
  int64_t used = 0;
  for (int32_t q = 0; q < n; ++q)
    if (usable(q))
    {
      if (thickest < 0 || s.radius[q] > s.radius[thickest])
        thickest = q;
      for (int a = 0; a < 3; ++a)
        centroid[a] += s.points[q][a];
      ++used;
    }
  if (thickest < 0 || !(s.radius[thickest] > 0))
    throw std::invalid_argument("the skeleton has no thickness (every radius is 0), so no stem can be found; "
                                "use taproot mode");
  for (double& c : centroid)
    c /= static_cast<double>(used);
  r.maxRadius = s.radius[thickest];
  std::vector<uint8_t> thick(n, 0);
  for (int32_t q = 0; q < n; ++q)
    thick[q] = usable(q) && s.radius[q] >= p.lowerFraction * r.maxRadius;
  // Without contrast in thickness there is no stem to tell from the roots.
  double thickLength = 0, totalLength = 0;
  for (int32_t a = 0; a < n; ++a)
    if (usable(a))
      g.forEachNeighbour(a, [&](int32_t b, double l) {
        if (a < b && usable(b))
        {
          totalLength += l;
          thickLength += thick[a] && thick[b] ? l : 0;
        }
      });
  if (thickLength > 0.9 * totalLength)
    throw std::invalid_argument("no stem: " + std::to_string(static_cast<int>(100 * thickLength / totalLength)) +
      " % of the skeleton is at least " + std::to_string(p.lowerFraction) +
      " of the largest radius, so no thick part stands out; for a taproot system use taproot mode");

  // Seeds of the thick parts, thickest first.
  std::vector<int32_t> seeds;
  for (int32_t q = 0; q < n; ++q)
    if (thick[q] && s.radius[q] >= p.upperFraction * r.maxRadius)
      seeds.push_back(q);
  std::stable_sort(seeds.begin(), seeds.end(), [&](int32_t a, int32_t b) { return s.radius[a] > s.radius[b]; });
  std::vector<uint8_t> claimed(n, 0);
  for (int32_t seed : seeds)
  {
    if (claimed[seed])
      continue;
    const std::vector<double> fromSeed = g.distancesFrom({ seed }, thick);
    for (int32_t q = 0; q < n; ++q)
      claimed[q] = claimed[q] || std::isfinite(fromSeed[q]);
    const int32_t a = farthest(fromSeed);
    std::vector<int32_t> previous;
    const std::vector<double> fromA = g.distancesFrom({ a }, thick, &previous);
    const int32_t b = farthest(fromA);
    std::vector<int32_t> path;
    for (int32_t q = b; q >= 0; q = previous[q])
      path.push_back(q);
    if (!(fromA[b] >= 2 * r.maxRadius))
    {
      if (r.paths.empty())
        throw std::invalid_argument("no stem: the thickest part of the skeleton (radius " +
          std::to_string(r.maxRadius) + ") is not elongated (its longest path is " + std::to_string(fromA[b]) +
          " long, less than twice its radius); for a taproot system use taproot mode");
      continue; // a thick blob beside the stems found already: no tiller
    }
    // Top first: the end farther from the centroid of the skeleton.
    if (distance(s.points[path.back()], centroid) > distance(s.points[path.front()], centroid))
      std::reverse(path.begin(), path.end());
    r.paths.push_back(std::move(path));
    if (!p.multipleTillers)
      break;
  }

  // Stem regions: points inside the tube around a path, connected to it
  // through such points (so a root passing close by is not taken).
  for (size_t k = 0; k < r.paths.size(); ++k)
  {
    const std::vector<int32_t>& path = r.paths[k];
    double reach = 0;
    Point3 lo = s.points[path[0]], hi = lo;
    for (int32_t q : path)
    {
      reach = std::max(reach, p.regionFactor * s.radius[q]);
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = std::min(lo[a], s.points[q][a]);
        hi[a] = std::max(hi[a], s.points[q][a]);
      }
    }
    std::vector<uint8_t> inTube(n, 0);
    for (int32_t q = 0; q < n; ++q)
    {
      if (!usable(q) || r.stemOf[q] >= 0)
        continue;
      const Point3& x = s.points[q];
      if (x[0] < lo[0] - reach || x[1] < lo[1] - reach || x[2] < lo[2] - reach || x[0] > hi[0] + reach ||
        x[1] > hi[1] + reach || x[2] > hi[2] + reach)
        continue;
      for (int32_t c : path)
        if (distance(x, s.points[c]) <= p.regionFactor * s.radius[c])
        {
          inTube[q] = 1;
          break;
        }
    }
    for (int32_t c : path)
      inTube[c] = 1;
    const std::vector<double> reached = g.distancesFrom(path, inTube);
    for (int32_t q = 0; q < n; ++q)
      if (std::isfinite(reached[q]) && r.stemOf[q] < 0)
        r.stemOf[q] = static_cast<int32_t>(k);
  }
  return r;
}

} // namespace toporoot
