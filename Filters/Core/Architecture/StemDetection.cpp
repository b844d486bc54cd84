#include "StemDetection.h"

#include "SkeletonStretch.h"

#include <algorithm>
#include <functional>
#include <queue>
#include <utility>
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
// Predecessors of the cheapest paths from `source` over the points `allowed`,
// an edge costing its length over the square of its mean radius.
std::vector<int32_t> thickestWay(
  const RootSkeleton& s, const PointGraph& g, const std::vector<uint8_t>& allowed, int32_t source)
{
  const int32_t n = s.pointCount();
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  std::vector<int32_t> previous(n, -1);
  using Entry = std::pair<double, int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  cost[source] = 0;
  open.push({ 0, source });
  while (!open.empty())
  {
    const auto c = open.top().first; // plain names: the lambda below captures them
    const auto a = open.top().second;
    open.pop();
    if (c > cost[a])
      continue;
    g.forEachNeighbour(a, [&](int32_t b, double l) {
      if (!allowed[b])
        return;
      const double r = 0.5 * (s.radius[a] + s.radius[b]);
      const double next = c + l / std::max(r * r, 1e-24);
      if (next < cost[b])
      {
        cost[b] = next;
        previous[b] = a;
        open.push({ next, b });
      }
    });
  }
  return previous;
}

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

RadiusChangePoint radiusChangePoint(const RootSkeleton& s, const std::vector<int32_t>& path)
{
  RadiusChangePoint cp;
  const size_t m = path.size();
  cp.end = m == 0 ? 0 : m - 1;
  if (m < 3)
    return cp;
  // Weighted prefix sums of log radius, each point weighing half its edges.
  std::vector<double> w(m, 0), W(m + 1, 0), WY(m + 1, 0), WYY(m + 1, 0);
  for (size_t k = 1; k < m; ++k)
  {
    const double l = distance(s.points[path[k - 1]], s.points[path[k]]);
    w[k - 1] += l / 2;
    w[k] += l / 2;
  }
  for (size_t k = 0; k < m; ++k)
  {
    const double y = std::log(std::max(s.radius[path[k]], 1e-12));
    W[k + 1] = W[k] + w[k];
    WY[k + 1] = WY[k] + w[k] * y;
    WYY[k + 1] = WYY[k] + w[k] * y * y;
  }
  auto sse = [](double w, double wy, double wyy) { return w > 0 ? wyy - wy * wy / w : 0.0; };
  double best = sse(W[m], WY[m], WYY[m]);
  size_t bi = 0, bj = m - 1;
  for (size_t i = 0; i < m; ++i)
    for (size_t j = i; j < m; ++j)
    {
      const double wm = W[j + 1] - W[i], ym = WY[j + 1] - WY[i], yym = WYY[j + 1] - WYY[i];
      const double wo = W[m] - wm, yo = WY[m] - ym, yyo = WYY[m] - yym;
      if (!(wm > 0) || !(wo > 0) || ym / wm <= yo / wo)
        continue;
      const double e = sse(wm, ym, yym) + sse(wo, yo, yyo);
      if (e < best)
        best = e, bi = i, bj = j;
    }
  // Both ends tell whether the path ran on into roots (then the threshold
  // rises); only the end towards the roots (the back) is cut: the free end
  // may narrow (the shoot above a crown is thinner than the crown).
  std::vector<double> inner;
  for (size_t k = bi; k <= bj; ++k)
    inner.push_back(s.radius[path[k]]);
  std::sort(inner.begin(), inner.end());
  const double middle = inner[inner.size() / 2];
  cp.innerLow = inner[inner.size() / 4];
  auto judge = [&](size_t from, size_t to, double length) { // [from, to)
    if (from >= to)
      return false;
    std::vector<double> outer;
    for (size_t k = from; k < to; ++k)
      outer.push_back(s.radius[path[k]]);
    std::sort(outer.begin(), outer.end());
    // A piece shorter than two stem radii is the stem's own taper, not roots.
    if (!(length >= 2 * middle && middle >= 2.5 * outer[outer.size() / 2]))
      return false;
    cp.outerHigh = std::max(cp.outerHigh, outer[std::min(outer.size() - 1, outer.size() * 9 / 10)]);
    return true;
  };
  const bool front = judge(0, bi, W[bi]);
  cp.drop = judge(bj + 1, m, W[m] - W[bj + 1]);
  cp.runsOn = front || cp.drop;
  // The stem's centreline ends where its radius starts to drop: at a rounded
  // lower end (the seed's), a radius before the cap's apex; where the path
  // ran on into roots, before the transition the split falls in. Taken back
  // from the split (or the end) while below 0.8 of the middle's radius,
  // over at most 1.5 of it.
  cp.end = cp.drop ? bj : m - 1;
  double along = 0;
  while (cp.end > bi && s.radius[path[cp.end]] < 0.8 * middle)
  {
    along += distance(s.points[path[cp.end]], s.points[path[cp.end - 1]]);
    if (!cp.drop && along > 1.5 * middle)
    {
      cp.end = m - 1; // a long narrowing is the stem's own, not its cap
      break;
    }
    --cp.end;
  }
  return cp;
}

StemResult detectStems(const RootSkeleton& s, const PointGraph& g, const std::vector<uint8_t>& allowed,
  const StemParameters& p)
{
  validateStemParameters(p);
  const int32_t n = s.pointCount();
  auto usable = [&](int32_t q) { return g.degree(q) > 0 && (allowed.empty() || allowed[q]); };
  StemResult r;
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
  auto thickAt = [&](double t) {
    std::vector<uint8_t> thick(n, 0);
    for (int32_t q = 0; q < n; ++q)
      thick[q] = usable(q) && s.radius[q] >= t;
    return thick;
  };
  // The longest geodesic through the thick part of `seed`, and the part.
  auto longestPath = [&](int32_t seed, const std::vector<uint8_t>& thick, std::vector<uint8_t>* reached) {
    std::vector<int32_t> fromSeedPrevious;
    const std::vector<double> fromSeed = g.distancesFrom({ seed }, thick, &fromSeedPrevious);
    if (reached)
      for (int32_t q = 0; q < n; ++q)
        (*reached)[q] = (*reached)[q] || std::isfinite(fromSeed[q]);
    const int32_t a = farthest(fromSeed);
    std::vector<int32_t> path;
    if (!p.profileEnd)
    {
      // The thesis: the longest geodesic of the thick part (a double sweep).
      std::vector<int32_t> previous;
      const std::vector<double> fromA = g.distancesFrom({ a }, thick, &previous);
      for (int32_t q = farthest(fromA); q >= 0; q = previous[q])
        path.push_back(q);
      return path;
    }
    // Ours goes through the thickest point, where the stem is: the longest
    // geodesic of the thick part may run between two nodal roots past the
    // stem's base without following the stem at all (seen on a maize
    // phantom whose nodal roots were as thick as a fifth of the stem). From
    // the farthest point a, through the seed, to the farthest point that
    // leaves the seed another way; each half along the thickest way (an
    // edge costs its length over its squared radius), which keeps to the
    // stem's axis through the loops a hollow crown leaves inside it.
    std::vector<int32_t> firstStep(n, -1); // the seed's neighbour each point is reached through
    std::vector<int32_t> order;
    for (int32_t q = 0; q < n; ++q)
      if (std::isfinite(fromSeed[q]))
        order.push_back(q);
    std::sort(order.begin(), order.end(), [&](int32_t x, int32_t y) { return fromSeed[x] < fromSeed[y]; });
    for (int32_t q : order)
      if (q != seed)
        firstStep[q] = fromSeedPrevious[q] == seed ? q : firstStep[fromSeedPrevious[q]];
    int32_t b = seed;
    for (int32_t q : order)
      if (q != seed && firstStep[q] != firstStep[a] && fromSeed[q] >= fromSeed[b])
        b = q;
    const std::vector<int32_t> way = thickestWay(s, g, thick, seed);
    for (int32_t q = a; q >= 0; q = way[q])
      path.push_back(q);
    std::vector<int32_t> other;
    for (int32_t q = b; q >= 0 && q != seed; q = way[q])
      other.push_back(q);
    path.insert(path.end(), other.rbegin(), other.rend());
    return path;
  };

  // A longest geodesic through a thick part with cycles inside it (a hollow
  // crown's skeleton) can end in a spur running back alongside it: ends
  // whose points lie inside the balls of the path's points farther on (more
  // than two radii along) are no stem, and go.
  auto unfold = [&](std::vector<int32_t> path) {
    for (int pass = 0; pass < 2; ++pass)
    {
      size_t drop = 0;
      for (; drop + 2 < path.size(); ++drop)
      {
        const Point3& x = s.points[path[drop]];
        double along = 0;
        bool inside = false;
        for (size_t j = drop + 1; j < path.size() && !inside; ++j)
        {
          along += distance(s.points[path[j - 1]], s.points[path[j]]);
          inside = along > 2 * s.radius[path[j]] && distance(x, s.points[path[j]]) < s.radius[path[j]];
        }
        if (!inside)
          break;
      }
      path.erase(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(drop));
      std::reverse(path.begin(), path.end());
    }
    return path;
  };
  // Top first: the end farther from the centroid of the skeleton.
  auto topFirst = [&](std::vector<int32_t> path) {
    path = unfold(std::move(path));
    if (!path.empty() && distance(s.points[path.back()], centroid) > distance(s.points[path.front()], centroid))
      std::reverse(path.begin(), path.end());
    return path;
  };

  // Seeds of the thick parts, thickest first.
  std::vector<int32_t> seeds;
  for (int32_t q = 0; q < n; ++q)
    if (usable(q) && s.radius[q] >= p.upperFraction * r.maxRadius)
      seeds.push_back(q);
  std::stable_sort(seeds.begin(), seeds.end(), [&](int32_t a, int32_t b) { return s.radius[a] > s.radius[b]; });
  std::vector<uint8_t> claimed(n, 0);
  std::vector<std::vector<int32_t>> paths;
  for (int32_t seed : seeds)
  {
    if (claimed[seed])
      continue;
    // Raise the threshold above the roots the path runs on into.
    double t = p.lowerFraction * r.maxRadius;
    int raised = 0;
    std::vector<uint8_t> thick = thickAt(t);
    std::vector<int32_t> path = topFirst(longestPath(seed, thick, nullptr));
    for (; raised < 8 && p.profileEnd; ++raised)
    {
      const RadiusChangePoint cp = radiusChangePoint(s, path);
      const double next = 1.05 * cp.outerHigh;
      if (!cp.runsOn || !(next > t) || next >= cp.innerLow || !(s.radius[seed] >= next))
        break;
      t = next;
      thick = thickAt(t);
      path = topFirst(longestPath(seed, thick, nullptr));
    }
    longestPath(seed, thick, &claimed);
    if (paths.empty())
    {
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
          " % of the skeleton is at least " + std::to_string(t / r.maxRadius) +
          " of the largest radius, so no thick part stands out; for a taproot system use taproot mode");
      r.threshold = t;
      r.raised = raised;
    }
    const RadiusChangePoint cp = radiusChangePoint(s, path);
    if (p.profileEnd && !path.empty())
    {
      path.resize(cp.end + 1);
      // The path may have left the stem for a nodal root at its lowest
      // whorl, short of the stem's lower end: the stem goes on from near its
      // end through points as thick as the cut kept (0.8 of its median
      // radius), as far as they reach.
      std::vector<double> radii;
      for (int32_t q : path)
        radii.push_back(s.radius[q]);
      const double keep = 0.8 * medianOf(radii);
      std::vector<uint8_t> stemThick(n, 0);
      for (int32_t q = 0; q < n; ++q)
        stemThick[q] = usable(q) && s.radius[q] >= keep;
      for (int32_t q : path)
        stemThick[q] = 0;
      // From the path's last two stem radii (the stub may leave a junction
      // just before the end).
      std::vector<int32_t> sources;
      std::vector<size_t> at(n, 0);
      double along = 0;
      for (size_t i = path.size(); i-- > 0 && along <= 2.5 * keep;)
      {
        sources.push_back(path[i]);
        stemThick[path[i]] = 1;
        at[path[i]] = i;
        if (i > 0)
          along += distance(s.points[path[i]], s.points[path[i - 1]]);
      }
      std::vector<int32_t> previous;
      const std::vector<double> d = g.distancesFrom(sources, stemThick, &previous);
      const int32_t end = farthest(d);
      if (end >= 0 && d[end] > 0)
      {
        std::vector<int32_t> more;
        int32_t q = end;
        for (; previous[q] >= 0; q = previous[q])
          more.push_back(q);
        // q: the source the stem would go on from; only if it goes farther
        // than the path already does beyond q.
        const std::vector<int32_t> beyond(path.begin() + static_cast<std::ptrdiff_t>(at[q]), path.end());
        if (d[end] > polylineLength(s, beyond))
        {
          path.resize(at[q] + 1);
          path.insert(path.end(), more.rbegin(), more.rend());
        }
      }
    }
    // A raised threshold loses a free end thinner than the stem's thick part
    // (the shoot above a crown): the stem goes on from its top through the
    // first threshold's thick part, outside its own tube (where the roots
    // leave it), as far as that reaches.
    if (raised > 0 && !path.empty())
    {
      std::vector<uint8_t> beyond = thickAt(p.lowerFraction * r.maxRadius);
      for (int32_t q = 0; q < n; ++q)
        if (beyond[q])
          for (int32_t c : path)
            if (distance(s.points[q], s.points[c]) <= p.regionFactor * s.radius[c])
            {
              beyond[q] = 0;
              break;
            }
      beyond[path.front()] = 1;
      std::vector<int32_t> previous;
      const std::vector<double> d = g.distancesFrom({ path.front() }, beyond, &previous);
      const int32_t end = farthest(d);
      if (end >= 0 && d[end] >= s.radius[path.front()])
      {
        std::vector<int32_t> extension;
        for (int32_t q = end; q >= 0 && q != path.front(); q = previous[q])
          extension.push_back(q);
        path.insert(path.begin(), extension.begin(), extension.end());
      }
    }
    if (!(polylineLength(s, path) >= 2 * r.maxRadius))
    {
      if (paths.empty())
        throw std::invalid_argument("no stem: the thickest part of the skeleton (radius " +
          std::to_string(r.maxRadius) + ") is not elongated (its longest path is " +
          std::to_string(polylineLength(s, path)) + " long, less than twice its radius); for a taproot system use "
          "taproot mode");
      continue; // a thick blob beside the stems found already: no tiller
    }
    paths.push_back(std::move(path));
    if (!p.multipleTillers)
      break;
  }
  StemResult regions = stemsFromPaths(s, g, allowed, std::move(paths), p);
  regions.maxRadius = r.maxRadius;
  regions.threshold = r.threshold;
  regions.raised = r.raised;
  return regions;
}

StemResult stemsFromPaths(const RootSkeleton& s, const PointGraph& g, const std::vector<uint8_t>& allowed,
  std::vector<std::vector<int32_t>> paths, const StemParameters& p)
{
  validateStemParameters(p);
  const int32_t n = s.pointCount();
  auto usable = [&](int32_t q) { return g.degree(q) > 0 && (allowed.empty() || allowed[q]); };
  StemResult r;
  r.stemOf.assign(n, -1);
  r.paths = std::move(paths);
  for (const auto& path : r.paths)
    for (int32_t q : path)
      r.maxRadius = std::max(r.maxRadius, s.radius[q]);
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
