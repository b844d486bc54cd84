#include "SyntheticRootSystem.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace toporoot
{
namespace
{
// A root while it is generated: its parent's index in the list being built.
struct Draft
{
  int level = 0;
  int parent = -1;
  std::vector<int32_t> points; // base (a point of the parent) first
};

class Generator
{
public:
  Generator(const SyntheticRootParameters& p, SyntheticRootSystem& out)
    : P(p)
    , Out(out)
    , Rng(p.seed)
  {
  }

  void run()
  {
    const int whorls = this->P.whorls > 0 ? this->P.whorls : this->integer(5, 6);
    const int nodal = this->P.nodalRoots > 0 ? this->P.nodalRoots : this->integer(31, 69);
    if (nodal < whorls)
      throw std::invalid_argument("A root system needs at least one nodal root per whorl.");
    const double stemRadius = this->P.stemDiameter / 2;
    const double whorlSpacing = 0.6;
    // The lowest whorl sits a little above the stem's rounded lower end, so
    // every nodal root leaves the stem through its cylindrical side.
    const double lowestWhorl = stemRadius + 0.3;
    // Above the top whorl, 3 cm of stem as excavated crowns are cut: the stem
    // stays the longest thick path of the crown even with a single whorl.
    const double stemHeight = lowestWhorl + whorlSpacing * whorls + 3.0;

    // The stem, top (cut, as excavated) to bottom, so the growth runs along it.
    Draft stem;
    for (double z = stemHeight; z > -1e-9; z -= this->P.step)
      stem.points.push_back(this->point({ 0, 0, z }, stemRadius));
    this->Drafts.push_back(stem);

    // Later (upper) whorls carry more roots, as in maize: weights 2, 3, 4, ...
    std::vector<int> perWhorl(static_cast<size_t>(whorls));
    double weightSum = 0;
    for (int w = 0; w < whorls; ++w)
      weightSum += w + 2;
    int assigned = 0;
    for (int w = 0; w < whorls; ++w)
    {
      perWhorl[w] = std::max(1, static_cast<int>(std::floor(nodal * (w + 2) / weightSum)));
      assigned += perWhorl[w];
    }
    for (int w = whorls - 1; assigned < nodal; w = (w + whorls - 1) % whorls, ++assigned)
      ++perWhorl[w];
    for (int w = 0; w < whorls && assigned > nodal; ++w)
      if (perWhorl[w] > 1)
        --perWhorl[w], --assigned;

    for (int w = 0; w < whorls; ++w)
    {
      const double z = lowestWhorl + whorlSpacing * w;
      const int32_t base = this->Drafts[0].points[this->nearestSample(this->Drafts[0], z)];
      for (int k = 0; k < perWhorl[w]; ++k)
      {
        const double azimuth =
          2 * M_PI * (k + 0.5 * (w % 2)) / perWhorl[w] + this->uniform(-0.15, 0.15);
        const double dip = this->uniform(0.15, 0.6); // below horizontal, radians
        const Point3 direction = { std::cos(azimuth) * std::cos(dip), std::sin(azimuth) * std::cos(dip),
          -std::sin(dip) };
        const double length = this->uniform(this->P.nodalLengthMin, this->P.nodalLengthMax);
        const int index = this->grow(0, 1, base, direction, length, this->P.gravitropism, [this](double s) {
          const double f = std::min(1.0, s / this->P.nodalTaperLength);
          return (this->P.nodalBaseDiameter + f * (this->P.nodalTipDiameter - this->P.nodalBaseDiameter)) / 2;
        });
        if (this->P.maxLevel >= 2)
          this->branch(index, 2, stemRadius + 1.0, 1.0);
      }
    }
    this->finish();
  }

private:
  int integer(int a, int b) { return std::uniform_int_distribution<int>(a, b)(this->Rng); }
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(this->Rng); }
  double gaussian(double sigma) { return std::normal_distribution<double>(0.0, sigma)(this->Rng); }

  int32_t point(const Point3& x, double radius)
  {
    this->Out.skeleton.points.push_back(x);
    this->Out.skeleton.radius.push_back(radius);
    return this->Out.skeleton.pointCount() - 1;
  }

  size_t nearestSample(const Draft& d, double z) const
  {
    size_t best = 0;
    for (size_t i = 1; i < d.points.size(); ++i)
      if (std::abs(this->Out.skeleton.points[d.points[i]][2] - z) <
        std::abs(this->Out.skeleton.points[d.points[best]][2] - z))
        best = i;
    return best;
  }

  // Grows a root of `length` from point `base` of root `parent`, bending
  // towards -z by `bend` radians per cm (scaled by how far from vertical it
  // points) with a small random wander. Returns its index.
  template <typename Radius>
  int grow(int parent, int level, int32_t base, Point3 direction, double length, double bend, Radius radius)
  {
    Draft d;
    d.level = level;
    d.parent = parent;
    d.points.push_back(base);
    Point3 x = this->Out.skeleton.points[base];
    direction = normalised(direction);
    const double step = this->P.step;
    const int steps = std::max(2, static_cast<int>(std::lround(length / step)));
    for (int i = 1; i <= steps; ++i)
    {
      const double horizontal = std::sqrt(std::max(0.0, 1 - direction[2] * direction[2]));
      const double wander = 0.04 * std::sqrt(step);
      direction = normalised(add(direction,
        Point3{ this->gaussian(wander), this->gaussian(wander), -bend * step * horizontal + this->gaussian(wander) }));
      x = add(x, scaled(direction, step));
      d.points.push_back(this->point(x, radius(i * step)));
    }
    this->Drafts.push_back(std::move(d));
    return static_cast<int>(this->Drafts.size()) - 1;
  }

  // Branches of `level` along root `parent`, from `startOffset` cm after its
  // base to `endOffset` cm before its tip, every 0.3-0.7 cm (the protocol's
  // branching frequency), in random directions around the parent.
  void branch(int parent, int level, double startOffset, double endOffset)
  {
    const bool fine = level >= 3;
    const double diameter = fine ? this->P.fineLateralDiameter : this->P.lateralDiameter;
    const double minLength = fine ? this->P.fineLateralLengthMin : this->P.lateralLengthMin;
    const double maxLength = fine ? this->P.fineLateralLengthMax : this->P.lateralLengthMax;
    const std::vector<int32_t> line = this->Drafts[parent].points; // a copy: Drafts grows below
    const double length = polylineLength(this->Out.skeleton, line);
    double at = startOffset + this->uniform(0, this->P.branchSpacingMax);
    std::vector<int> children;
    double walked = 0;
    size_t i = 1;
    for (; at < length - endOffset; at += this->uniform(this->P.branchSpacingMin, this->P.branchSpacingMax))
    {
      while (i < line.size() && walked + distance(this->Out.skeleton.points[line[i - 1]],
                                            this->Out.skeleton.points[line[i]]) < at)
        walked += distance(this->Out.skeleton.points[line[i - 1]], this->Out.skeleton.points[line[i]]), ++i;
      if (i >= line.size() - 1)
        break;
      const Point3& a = this->Out.skeleton.points[line[i - 1]];
      const Point3& b = this->Out.skeleton.points[line[i + 1]];
      const Point3 tangent = normalised(Point3{ b[0] - a[0], b[1] - a[1], b[2] - a[2] });
      Point3 side = cross(tangent, Point3{ 0, 0, 1 });
      if (dot(side, side) < 1e-6)
        side = cross(tangent, Point3{ 1, 0, 0 });
      side = normalised(side);
      const Point3 other = cross(tangent, side);
      const double psi = this->uniform(0, 2 * M_PI);
      // Laterals leave at 60-90 degrees from the parent, pointing forward.
      const double forward = this->uniform(0.0, 0.5);
      const Point3 direction =
        add(add(scaled(side, std::cos(psi)), scaled(other, std::sin(psi))), scaled(tangent, forward));
      // Branches develop from the base towards the tip, so the younger ones
      // near the tip are shorter: at most half of what is left of the parent.
      const double room = 0.5 * (length - at);
      if (room < minLength)
        break;
      const double r = diameter / 2;
      children.push_back(this->grow(parent, level, line[i], direction,
        std::min(room, this->uniform(minLength, maxLength)), fine ? 0.0 : this->P.gravitropism * 0.3,
        [r](double) { return r; }));
    }
    if (level + 1 <= this->P.maxLevel)
      for (int c : children)
        this->branch(c, level + 1, 0.2, 0.15);
  }

  // Orders the roots as a HierarchyResult does (stem, then by level, then by
  // generation order, which is base order along each parent) and fills the
  // per-point labels.
  void finish()
  {
    std::vector<int> order(this->Drafts.size());
    for (size_t i = 0; i < order.size(); ++i)
      order[i] = static_cast<int>(i);
    std::stable_sort(order.begin(), order.end(),
      [this](int a, int b) { return this->Drafts[a].level < this->Drafts[b].level; });
    std::vector<int> newId(order.size());
    for (size_t k = 0; k < order.size(); ++k)
      newId[order[k]] = static_cast<int>(k);
    HierarchyResult& h = this->Out.hierarchy;
    const size_t n = this->Out.skeleton.points.size();
    h.level.assign(n, -1);
    h.rootId.assign(n, -1);
    for (int k : order)
    {
      const Draft& d = this->Drafts[k];
      HierarchyRoot root;
      root.id = newId[k];
      root.parent = d.parent < 0 ? -1 : newId[d.parent];
      root.level = d.level;
      // A root starts where it leaves its parent's surface (the part inside
      // the parent is the parent); its tube is rendered from the axis.
      size_t first = 0;
      if (d.parent >= 0)
      {
        const RootSkeleton& sk = this->Out.skeleton;
        auto insideParent = [&](int32_t q) {
          for (int32_t a : this->Drafts[d.parent].points)
            if (distance(sk.points[q], sk.points[a]) < sk.radius[a])
              return true;
          return false;
        };
        while (first + 2 < d.points.size() && insideParent(d.points[first]))
          ++first;
      }
      root.points.assign(d.points.begin() + static_cast<std::ptrdiff_t>(first), d.points.end());
      for (size_t i = d.parent < 0 ? 0 : 1; i < d.points.size(); ++i)
      {
        h.level[d.points[i]] = d.level;
        h.rootId[d.points[i]] = root.id;
      }
      h.levels = std::max(h.levels, d.level);
      h.roots.push_back(std::move(root));
      this->Out.skeleton.polylines.push_back(d.points);
    }
    h.stems = 1;
    h.growth = { 0, 0, -1 };
    h.growthFromSkeleton = false;
  }

  const SyntheticRootParameters& P;
  SyntheticRootSystem& Out;
  std::mt19937_64 Rng;
  std::vector<Draft> Drafts;
};

void requireRange(double low, double high, const char* what)
{
  if (!(low > 0 && low <= high && std::isfinite(high)))
    throw std::invalid_argument(std::string("The ") + what + " range must satisfy 0 < min <= max.");
}
} // namespace

SyntheticRootSystem makeSyntheticRootSystem(const SyntheticRootParameters& p)
{
  if (p.whorls < 0 || p.nodalRoots < 0)
    throw std::invalid_argument("The numbers of whorls and nodal roots must not be negative (0 = from the protocol).");
  if (p.maxLevel < 1 || p.maxLevel > 3)
    throw std::invalid_argument("The highest level must be 1 (nodal roots), 2 (laterals) or 3 (fine laterals).");
  for (double d : { p.stemDiameter, p.nodalBaseDiameter, p.nodalTipDiameter, p.lateralDiameter,
         p.fineLateralDiameter, p.step, p.nodalTaperLength })
    if (!(d > 0 && std::isfinite(d)))
      throw std::invalid_argument("Diameters, the taper length and the sample step must be positive.");
  if (!(p.gravitropism >= 0 && std::isfinite(p.gravitropism)))
    throw std::invalid_argument("The gravitropism must not be negative.");
  requireRange(p.nodalLengthMin, p.nodalLengthMax, "nodal root length");
  requireRange(p.lateralLengthMin, p.lateralLengthMax, "lateral root length");
  requireRange(p.fineLateralLengthMin, p.fineLateralLengthMax, "fine lateral root length");
  requireRange(p.branchSpacingMin, p.branchSpacingMax, "branch spacing");
  SyntheticRootSystem out;
  Generator(p, out).run();
  return out;
}

} // namespace toporoot
