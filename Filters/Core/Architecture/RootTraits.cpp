#include "RootTraits.h"

#include "SkeletonStretch.h"

#include "ConvexHull.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

namespace toporoot
{
namespace
{
constexpr double kDegrees = 180.0 / 3.14159265358979323846;

double angleTo(const Point3& growth, const Point3& from, const Point3& to)
{
  const Point3 v = subtract(to, from);
  const double norm = std::sqrt(dot(v, v));
  if (!(norm > 0))
    return 0;
  const double c = dot(v, growth) / norm;
  return std::acos(std::clamp(c, -1.0, 1.0)) * kDegrees;
}

// The point at arc length `at` along the polyline.
Point3 pointAlong(const RootSkeleton& s, const std::vector<int32_t>& ids, double at)
{
  double walked = 0;
  for (size_t i = 1; i < ids.size(); ++i)
  {
    const Point3& a = s.points[ids[i - 1]];
    const Point3& b = s.points[ids[i]];
    const double l = distance(a, b);
    if (walked + l >= at && l > 0)
    {
      const double t = (at - walked) / l;
      return add(a, scaled(subtract(b, a), t));
    }
    walked += l;
  }
  return s.points[ids.back()];
}

// Mean radius by length over the polyline's points from `first` on.
double meanRadius(const RootSkeleton& s, const std::vector<int32_t>& ids, size_t first)
{
  double weighted = 0, total = 0;
  for (size_t i = first + 1; i < ids.size(); ++i)
  {
    const double l = distance(s.points[ids[i - 1]], s.points[ids[i]]);
    weighted += l * 0.5 * (s.radius[ids[i - 1]] + s.radius[ids[i]]);
    total += l;
  }
  if (total > 0)
    return weighted / total;
  return s.radius[ids[std::min(first, ids.size() - 1)]];
}

// The length of the polyline through `ids` seen at the scale `sigma`: each
// interior point averaged with its neighbours along the polyline (Gaussian
// weights of deviation sigma in arc length, over a window symmetric about it
// and within the ends, which stay). A thick root's skeleton wanders inside
// it by a voxel or two (a straight stem of 7 voxels' radius measured 6-8 %
// long): at the scale of its radius that is not length.
double lengthAtScale(const RootSkeleton& s, const std::vector<int32_t>& ids, double sigma)
{
  const size_t n = ids.size();
  if (n < 3 || !(sigma > 0))
    return polylineLength(s, ids);
  std::vector<double> at(n, 0);
  for (size_t i = 1; i < n; ++i)
    at[i] = at[i - 1] + distance(s.points[ids[i - 1]], s.points[ids[i]]);
  std::vector<Point3> smooth(n);
  smooth.front() = s.points[ids.front()];
  smooth.back() = s.points[ids.back()];
  for (size_t i = 1; i + 1 < n; ++i)
  {
    const double half = std::min({ 2 * sigma, at[i], at[n - 1] - at[i] });
    Point3 sum{ 0, 0, 0 };
    double weights = 0;
    for (size_t j = i; j-- > 0 && at[i] - at[j] <= half;)
    {
      const double w = std::exp(-0.5 * std::pow((at[i] - at[j]) / sigma, 2));
      sum = add(sum, scaled(s.points[ids[j]], w));
      weights += w;
    }
    for (size_t j = i; j < n && at[j] - at[i] <= half; ++j)
    {
      const double w = std::exp(-0.5 * std::pow((at[j] - at[i]) / sigma, 2));
      sum = add(sum, scaled(s.points[ids[j]], w));
      weights += w;
    }
    smooth[i] = scaled(sum, 1.0 / weights);
  }
  double length = 0;
  for (size_t i = 1; i < n; ++i)
    length += distance(smooth[i - 1], smooth[i]);
  return length;
}

// The length at `scale` of the polyline from arc length `from` (on the
// polyline as sampled) to its end.
double lengthFrom(const RootSkeleton& s, const std::vector<int32_t>& ids, double from, double scale)
{
  if (!(from > 0))
    return lengthAtScale(s, ids, scale);
  double walked = 0;
  size_t k = 1;
  for (; k < ids.size(); ++k)
  {
    const double step = distance(s.points[ids[k - 1]], s.points[ids[k]]);
    if (walked + step >= from)
      break;
    walked += step;
  }
  if (k >= ids.size())
    return 0;
  const std::vector<int32_t> rest(ids.begin() + static_cast<std::ptrdiff_t>(k), ids.end());
  return distance(pointAlong(s, ids, from), s.points[ids[k]]) + lengthAtScale(s, rest, scale);
}

// The radius of the point of `line` nearest `x`.
double radiusNear(const RootSkeleton& s, const std::vector<int32_t>& line, const Point3& x)
{
  double best = std::numeric_limits<double>::infinity(), r = 0;
  for (int32_t q : line)
    if (distance(s.points[q], x) < best)
      best = distance(s.points[q], x), r = s.radius[q];
  return r;
}

// The parent as a tube near a place: the union of its segments, each
// swept by a ball whose radius goes linearly from one point's to the next
// (a cylinder where the radius holds, capped by a ball at an end), as the
// signed distance of a point to its surface.
class ParentTube
{
public:
  ParentTube(const RootSkeleton& s, const std::vector<int32_t>& parent, const Point3& near, double within)
    : S(s)
  {
    for (size_t k = 0; k < parent.size(); ++k)
    {
      const int32_t a = parent[k], b = parent[k + 1 < parent.size() ? k + 1 : k];
      if (distance(s.points[a], near) <= within + s.radius[a] || distance(s.points[b], near) <= within + s.radius[b])
        this->Segments.emplace_back(a, b);
    }
  }
  double signedDistance(const Point3& x) const
  {
    double d = std::numeric_limits<double>::infinity();
    for (const auto& [a, b] : this->Segments)
    {
      const Point3& p = this->S.points[a];
      const Point3 v = subtract(this->S.points[b], p);
      const double vv = dot(v, v);
      const double t = vv > 0 ? std::clamp(dot(subtract(x, p), v) / vv, 0.0, 1.0) : 0.0;
      const Point3 c = add(p, scaled(v, t));
      d = std::min(d, distance(x, c) - ((1 - t) * this->S.radius[a] + t * this->S.radius[b]));
    }
    return d;
  }
  // Arc length along `path` from its first point to where it first crosses
  // the surface, interpolated between samples, looking at most `limit`
  // along; infinity when it does not cross there.
  double arcToSurface(const std::vector<int32_t>& path, double limit) const
  {
    const double none = std::numeric_limits<double>::infinity();
    double along = 0, previous = path.empty() ? none : this->signedDistance(this->S.points[path.front()]);
    if (!std::isfinite(previous))
      return none;
    for (size_t k = 1; k < path.size() && along <= limit; ++k)
    {
      const double step = distance(this->S.points[path[k - 1]], this->S.points[path[k]]);
      const double d = this->signedDistance(this->S.points[path[k]]);
      if ((d >= 0) != (previous >= 0))
        return along + (step > 0 ? step * previous / (previous - d) : 0);
      along += step;
      previous = d;
    }
    return none;
  }

private:
  const RootSkeleton& S;
  std::vector<std::pair<int32_t, int32_t>> Segments;
};

double thickest(const RootSkeleton& s, const std::vector<int32_t>& ids)
{
  double r = 0;
  for (int32_t q : ids)
    r = std::max(r, s.radius[q]);
  return r;
}

// Arc length along the root from its base to where it first leaves the
// parent's tube: 0 for a base outside it, the root's length when it never
// does within four parent radii.
double exitFromTube(const RootSkeleton& s, const std::vector<int32_t>& parent, const std::vector<int32_t>& ids,
  double length)
{
  const double reach = 4 * thickest(s, parent);
  const ParentTube tube(s, parent, s.points[ids.front()], reach);
  if (tube.signedDistance(s.points[ids.front()]) >= 0)
    return 0;
  const double exit = tube.arcToSurface(ids, reach);
  return std::isfinite(exit) ? exit : length;
}

// How much longer a root is from where it leaves its parent's surface than
// from its base: the signed distance, along the line of its first part,
// from the base back to the parent's surface (the cylinder of the parent's
// radius around its axis near the base). Negative for a base on the
// parent's axis (a skeleton junction: the root starts inside the parent),
// positive for a base outside it (a nodal root starting at the edge of the
// stem region). A root along its parent's axis falls back to the radial gap.
double gapToSurface(const RootSkeleton& s, const std::vector<int32_t>& parent, const std::vector<int32_t>& ids,
  double length)
{
  const Point3& base = s.points[ids.front()];
  size_t nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < parent.size(); ++k)
  {
    const double d = distance(s.points[parent[k]], base);
    if (d < best)
      best = d, nearest = k;
  }
  if (!std::isfinite(best))
    return 0.0;
  const double radius = s.radius[parent[nearest]];
  const Point3& q = s.points[parent[nearest]];
  // The parent's axis at the scale of its radius, from a radius behind to a
  // radius ahead: a skeleton steps a voxel sideways where roots join it, so
  // its immediate neighbours can tilt the axis by 25 degrees.
  size_t behind = nearest, onward = nearest;
  for (double arc = 0; behind > 0 && arc < radius; --behind)
    arc += distance(s.points[parent[behind]], s.points[parent[behind - 1]]);
  for (double arc = 0; onward + 1 < parent.size() && arc < radius; ++onward)
    arc += distance(s.points[parent[onward]], s.points[parent[onward + 1]]);
  const Point3& a0 = s.points[parent[behind]];
  const Point3& a1 = s.points[parent[onward]];
  const Point3 axis = subtract(a1, a0);
  const double axisNorm = std::sqrt(dot(axis, axis));
  const Point3 ahead = pointAlong(s, ids, std::min(length, 2 * radius));
  const Point3 u = subtract(ahead, base);
  const double uNorm = std::sqrt(dot(u, u));
  const Point3 w = subtract(base, q);
  if (axisNorm > 0 && uNorm > 0)
  {
    auto perpendicular = [&](const Point3& v) { return subtract(v, scaled(axis, dot(v, axis) / (axisNorm * axisNorm))); };
    const Point3 wp = perpendicular(w);
    const Point3 up = perpendicular(unit(u));
    // |wp + t up| = radius: the crossing behind an outside base (t < 0) or
    // ahead of an inside one (t > 0).
    const double A = dot(up, up);
    const double B = 2 * dot(wp, up);
    const double C = dot(wp, wp) - radius * radius;
    const double disc = B * B - 4 * A * C;
    if (A > 1e-6 && disc >= 0)
    {
      const double root = std::sqrt(disc);
      // Inside: the exit ahead (the positive root); outside, heading away:
      // the nearer crossing behind (the larger of two negative roots).
      const double t = (-B + root) / (2 * A);
      if (C >= 0 && t <= 0)
        return -t;
      // Inside the cylinder, the parent's end may be nearer: a primary root
      // leaving the stem's lower end runs along the stem's axis, and the
      // cylinder would hold it for centimetres. The parent is its tube,
      // which ends with the parent: the root leaves it at most where it
      // leaves that.
      if (C < 0 && t >= 0)
        return -std::min(t, exitFromTube(s, parent, ids, length));
    }
  }
  if (best < radius)
    return -std::min(radius - best, exitFromTube(s, parent, ids, length));
  return best - radius;
}

// A base outside its parent (a nodal root starting at the stem region's
// edge) reaches the parent's surface through the stem region: the arc
// length of the region's skeleton from the base to where it enters the
// parent's tube, or NaN when no part of the region leads there. Measured
// on the skeleton rather than along a line: a root leaves the stem flatter
// than it goes on (the line of its first two stem radii put the surface
// 0.05 to 0.2 cm too far back on straight phantom roots).
double leadInToSurface(const RootSkeleton& s, const std::vector<int32_t>& parent,
  const std::vector<const std::vector<int32_t>*>& leadIns, int32_t base, Point3& surface)
{
  const double reach = 4 * thickest(s, parent);
  const ParentTube tube(s, parent, s.points[base], reach);
  if (!(tube.signedDistance(s.points[base]) > 0))
    return std::numeric_limits<double>::quiet_NaN();
  double best = std::numeric_limits<double>::infinity();
  for (const std::vector<int32_t>* part : leadIns)
  {
    std::vector<int32_t> path(*part);
    if (path.back() == base)
      std::reverse(path.begin(), path.end());
    const double arc = path.front() == base ? tube.arcToSurface(path, reach) : best;
    if (arc < best)
    {
      best = arc;
      surface = pointAlong(s, path, arc);
    }
  }
  return std::isfinite(best) ? best : std::numeric_limits<double>::quiet_NaN();
}

// Where a root whose skeleton starts inside its parent (a junction on the
// parent's axis) leaves the parent's surface. A medial axis leaves its
// parent square to it for about a parent radius beyond the surface, so the
// skeleton's own exit is too far out along a root that branches at an acute
// angle (first-order laterals of the protocol started 0.135 cm beyond their
// true base, a tenth of their length): the root is followed back from past
// that region, at two parent radii and four point spacings along it, along
// its direction there, to the parent's tube. Not found (false) for a root
// too short to be read past the region, or one that the line back does not
// take to the surface.
struct RootStart
{
  Point3 base{ 0, 0, 0 };
  double from = 0;  // arc length along the skeleton where the root's measured path joins it
  double extra = 0; // the straight way from `base` to there
};

bool startBeyondJunction(const RootSkeleton& s, const std::vector<int32_t>& parent, const std::vector<int32_t>& ids,
  double spacing, RootStart& out)
{
  const Point3& junction = s.points[ids.front()];
  const double rp = radiusNear(s, parent, junction);
  // Read past the region, towards a point as far again (or the tip, for a
  // short root that reaches at least two spacings past the region).
  const double readAt = 2 * rp + 4 * spacing, length = polylineLength(s, ids);
  const double towards = std::min(length, readAt + std::max(2 * rp, 4 * spacing));
  if (!(spacing > 0) || towards < readAt + 2 * spacing)
    return false;
  const ParentTube tube(s, parent, junction, 4 * thickest(s, parent) + 2 * towards);
  if (!(tube.signedDistance(junction) < 0))
    return false;
  const Point3 f = pointAlong(s, ids, readAt), g = pointAlong(s, ids, towards);
  const double l = distance(f, g);
  if (!(l > 0) || !(tube.signedDistance(f) > 0))
    return false;
  const Point3 back = unit(subtract(f, g)); // l > 0: f - g divided by l
  auto at = [&](double t) { return add(f, scaled(back, t)); };
  const double step = 0.25 * spacing, limit = readAt + 2 * rp;
  double outside = 0;
  for (double t = step; t <= limit; t += step)
  {
    if (tube.signedDistance(at(t)) > 0)
    {
      outside = t;
      continue;
    }
    double inside = t;
    for (int k = 0; k < 60; ++k)
    {
      const double mid = 0.5 * (outside + inside);
      (tube.signedDistance(at(mid)) > 0 ? outside : inside) = mid;
    }
    out.base = at(0.5 * (outside + inside));
    out.from = readAt;
    out.extra = 0.5 * (outside + inside);
    return true;
  }
  return false;
}

LevelTraitRow summarise(const std::string& name, int32_t level, const std::vector<const RootTraitRow*>& rows)
{
  LevelTraitRow g;
  g.group = name;
  g.level = level;
  g.count = static_cast<int64_t>(rows.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (rows.empty())
  {
    g.averageLength = g.averageRadius = g.averageTortuosity = nan;
    g.averageEmergenceAngle = g.averageMidpointAngle = g.averageTipAngle = g.averageChildren = nan;
    return g;
  }
  for (const RootTraitRow* r : rows)
  {
    g.totalLength += r->length;
    g.averageRadius += r->radius;
    g.averageTortuosity += r->tortuosity;
    g.averageEmergenceAngle += r->emergenceAngle;
    g.averageMidpointAngle += r->midpointAngle;
    g.averageTipAngle += r->tipAngle;
    g.averageChildren += r->children;
  }
  const double n = static_cast<double>(rows.size());
  g.averageLength = g.totalLength / n;
  g.averageRadius /= n;
  g.averageTortuosity /= n;
  g.averageEmergenceAngle /= n;
  g.averageMidpointAngle /= n;
  g.averageTipAngle /= n;
  g.averageChildren /= n;
  return g;
}
} // namespace

TraitsResult computeRootTraits(const RootSkeleton& s, const HierarchyResult& h, const TraitParameters& p)
{
  // A row per level is summarised: a level of 2e9 (a hand-edited file) asked
  // for 48 GB. No root system has a thousand levels.
  for (const HierarchyRoot& root : h.roots)
    if (root.level < -1 || root.level > kMaxRootLevel || h.levels > kMaxRootLevel)
      throw std::invalid_argument("root " + std::to_string(root.id) + " has level " +
        std::to_string(std::max(root.level, h.levels)) + "; levels run from 0 (stem) to " +
        std::to_string(kMaxRootLevel));
  TraitsResult t;
  t.global.growth = h.growth;
  std::map<int32_t, size_t> indexOf; // ids need not be positions (roots read from RSML)
  const double spacing = medianEdgeLength(s);
  for (size_t k = 0; k < h.roots.size(); ++k)
    indexOf[h.roots[k].id] = k;
  std::map<int32_t, std::vector<const std::vector<int32_t>*>> leadInsOf; // stem region parts by their ends
  for (const auto& part : h.stemRegion)
    if (part.size() >= 2)
    {
      leadInsOf[part.front()].push_back(&part);
      leadInsOf[part.back()].push_back(&part);
    }
  for (const HierarchyRoot& root : h.roots)
  {
    RootTraitRow r;
    r.id = root.id;
    r.parent = root.parent;
    r.level = root.level;
    const auto& ids = root.points;
    r.tip = s.points[ids.back()];
    // A root's base point lies on its parent; stems (and a primary root) own theirs.
    r.radius = meanRadius(s, ids, root.parent >= 0 ? 1 : 0);
    // Measured at the scale of the root's radius, and of two point spacings
    // at least: a voxel skeleton steps from voxel to voxel, and a thin root's
    // polyline ran 2-3 % longer than its centreline (protocol nodal roots of
    // 1.6 voxels' radius: tortuosity 1.04 for a true 1.015).
    const double scale = std::max(r.radius, 2 * spacing);
    const double polyline = lengthAtScale(s, ids, scale);
    // The root proper starts where it leaves its parent's surface: through
    // the stem region from a base at its edge, back from past the junction's
    // region for a base on the parent's axis, else along the line of its
    // first part (ahead of a base inside the parent, behind one outside it).
    const auto parent = indexOf.find(root.parent);
    RootStart start;
    start.base = s.points[ids.front()];
    if (parent != indexOf.end())
    {
      const auto& parentPoints = h.roots[parent->second].points;
      const auto leadIns = leadInsOf.find(ids.front());
      const double leadIn = leadIns == leadInsOf.end() ? std::numeric_limits<double>::quiet_NaN()
        : leadInToSurface(s, parentPoints, leadIns->second, ids.front(), start.base);
      if (std::isfinite(leadIn))
        start.extra = leadIn;
      else if (!startBeyondJunction(s, parentPoints, ids, spacing, start))
      {
        const double gap = gapToSurface(s, parentPoints, ids, polyline);
        start.from = std::clamp(-gap, 0.0, polyline);
        start.extra = std::max(0.0, gap);
        start.base = pointAlong(s, ids, start.from);
      }
    }
    r.base = start.base;
    const double along = lengthFrom(s, ids, start.from, scale) + start.extra; // from the root's base on
    r.length = along;
    const double chord = distance(r.base, r.tip);
    r.tortuosity = chord > 0 ? std::max(1.0, along / chord) : 1.0;
    // The emergence direction is read past the junction's region: the
    // skeleton of a thin branch leaves its parent square to it, as a medial
    // axis does, for about a parent radius beyond its surface (on the
    // protocol's laterals, 10 % of the length gave angles 6 degrees too
    // flat), so at least two parent radii and four point spacings along.
    double emergenceAt = p.emergenceFraction * along;
    if (parent != indexOf.end())
      emergenceAt = std::min(along, std::max(emergenceAt,
        2 * radiusNear(s, h.roots[parent->second].points, s.points[ids.front()]) + 4 * spacing));
    // Arc lengths from the base, as positions on the skeleton (the base may lie off it).
    auto onSkeleton = [&](double fromBase) {
      return pointAlong(s, ids, std::max(start.from, start.from - start.extra + fromBase));
    };
    if (r.level == 0)
    {
      // A stem emerges from no parent, and the growth direction is its own
      // axis: its angles say nothing, so they are NaN (empty cells), not 0.
      r.emergenceAngle = r.midpointAngle = r.tipAngle = std::numeric_limits<double>::quiet_NaN();
    }
    else
    {
      r.emergenceAngle = angleTo(h.growth, r.base, onSkeleton(emergenceAt));
      r.midpointAngle = angleTo(h.growth, r.base, onSkeleton(p.midpointFraction * along));
      r.tipAngle = angleTo(h.growth, r.base, r.tip);
    }
    t.roots.push_back(r);
  }
  for (const HierarchyRoot& root : h.roots)
  {
    const auto parent = indexOf.find(root.parent);
    if (parent != indexOf.end())
      ++t.roots[parent->second].children;
  }

  // Groups.
  std::vector<const RootTraitRow*> stems, laterals, all;
  int32_t levels = h.levels;
  for (const RootTraitRow& r : t.roots)
    levels = std::max(levels, r.level);
  std::vector<std::vector<const RootTraitRow*>> byLevel(static_cast<size_t>(levels) + 1);
  for (const RootTraitRow& r : t.roots)
  {
    if (r.level < 0)
      continue; // unassigned
    byLevel[r.level].push_back(&r);
    if (r.level == 0)
      stems.push_back(&r);
    if (r.level >= 1)
      all.push_back(&r);
    if (r.level >= 2)
      laterals.push_back(&r);
  }
  t.levels.push_back(summarise("stem", 0, stems));
  for (int32_t level = 1; level <= levels; ++level)
    t.levels.push_back(summarise(levelName(level), level, byLevel[level]));
  t.levels.push_back(summarise("laterals", -1, laterals));
  t.levels.push_back(summarise("all roots", -1, all));

  // The whole system.
  GlobalTraits& g = t.global;
  double stemRadiusWeighted = 0;
  for (const RootTraitRow* r : stems)
  {
    g.stemLength += r->length;
    stemRadiusWeighted += r->radius * r->length;
  }
  // Without a stem (a taproot) its radius, and without roots their mean
  // length, have no value: NaN (an empty cell), not a 0 that reads as one.
  const double none = std::numeric_limits<double>::quiet_NaN();
  g.stemRadius = g.stemLength > 0 ? stemRadiusWeighted / g.stemLength : none;
  g.rootCount = static_cast<int64_t>(all.size());
  for (const RootTraitRow* r : all)
    g.totalLength += r->length;
  g.averageLength = g.rootCount ? g.totalLength / g.rootCount : none;
  std::vector<uint8_t> used(s.points.size(), 0);
  for (const auto& line : s.polylines)
    for (int32_t q : line)
      used[q] = 1;
  std::vector<Point3> points;
  for (size_t q = 0; q < s.points.size(); ++q)
    if (used[q])
      points.push_back(s.points[q]);
  // Depth along the growth direction; width across it (an orthonormal u, v).
  const Point3& z = h.growth;
  Point3 u = std::abs(z[0]) < 0.9 ? Point3{ 1, 0, 0 } : Point3{ 0, 1, 0 };
  u = unit(subtract(u, scaled(z, dot(u, z))));
  const Point3 v = cross(z, u);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  std::vector<std::array<double, 2>> across;
  for (const Point3& q : points)
  {
    const double along = dot(q, z);
    lo = std::min(lo, along);
    hi = std::max(hi, along);
    across.push_back({ dot(q, u), dot(q, v) });
  }
  g.depth = points.empty() ? 0 : hi - lo;
  g.width = diameter2D(std::move(across));
  g.convexHullVolume = convexHullVolume(points);
  return t;
}

void measureSegmentation(const uint8_t* mask, const GridDims& d, const double spacing[3], GlobalTraits& out)
{
  int64_t voxels = 0, faces[3] = { 0, 0, 0 };
  for (int64_t z = 0; z < d.nz; ++z)
    for (int64_t y = 0; y < d.ny; ++y)
      for (int64_t x = 0; x < d.nx; ++x)
      {
        const bool in = mask[d.index(x, y, z)] != 0;
        voxels += in;
        // Faces between this voxel and its lower neighbour (or the border).
        const bool lx = x > 0 && mask[d.index(x - 1, y, z)];
        const bool ly = y > 0 && mask[d.index(x, y - 1, z)];
        const bool lz = z > 0 && mask[d.index(x, y, z - 1)];
        faces[0] += in != lx;
        faces[1] += in != ly;
        faces[2] += in != lz;
        faces[0] += in && x == d.nx - 1;
        faces[1] += in && y == d.ny - 1;
        faces[2] += in && z == d.nz - 1;
      }
  out.volume = static_cast<double>(voxels) * spacing[0] * spacing[1] * spacing[2];
  out.surfaceArea = (2.0 / 3.0) *
    (faces[0] * spacing[1] * spacing[2] + faces[1] * spacing[0] * spacing[2] + faces[2] * spacing[0] * spacing[1]);
}

} // namespace toporoot
