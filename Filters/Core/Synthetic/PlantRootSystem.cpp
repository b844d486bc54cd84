#include "PlantRootSystem.h"

#include "RootDrafts.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace toporoot
{
namespace
{
constexpr double kPi = 3.14159265358979323846;

// How a class of laterals grows along its parent.
struct LateralClass
{
  double basalZone, apicalZone;       // unbranched from the base and before the tip (cm)
  double spacingMin, spacingMax;      // between branches (cm)
  double radiusMin, radiusMax;        // cm; or, when `relativeRadius`, times the parent's local radius
  bool relativeRadius = false;
  double lengthMin, lengthMax;        // times what is left of the parent beyond the branch, capped by lengthCap
  double lengthCap;                   // cm
  double angleMin, angleMax;          // from the parent's tangent (degrees)
  double bend;                        // gravitropism (rad / cm)
  double reachingShare = 0;           // share that bends down and grows beyond the parent's tip
};

class PlantGenerator
{
public:
  PlantGenerator(const PlantRootParameters& p, SyntheticRootSystem& out)
    : P(p)
    , D(out, p.seed, p.step)
  {
  }

  void run()
  {
    if (this->P.species == PlantSpecies::Maize)
      this->maize();
    else
      this->taproot();
    if (this->P.excavationDepth > 0)
      this->D.cutBelow(-this->P.excavationDepth);
    this->D.finish(this->P.species == PlantSpecies::Maize ? 1 : 0);
  }

private:
  double u(double a, double b) { return this->D.uniform(a, b); }

  // A direction `angle` degrees from unit `axis`, at `azimuth` radians around it.
  static Point3 around(const Point3& axis, double angle, double azimuth)
  {
    Point3 side = cross(axis, Point3{ 0, 0, 1 });
    if (dot(side, side) < 1e-6)
      side = cross(axis, Point3{ 1, 0, 0 });
    side = normalised(side);
    const Point3 other = cross(axis, side);
    const double a = angle * kPi / 180;
    return add(scaled(axis, std::cos(a)),
      scaled(add(scaled(side, std::cos(azimuth)), scaled(other, std::sin(azimuth))), std::sin(a)));
  }

  // A direction `dip` radians below horizontal at `azimuth`.
  static Point3 outward(double azimuth, double dip)
  {
    return { std::cos(azimuth) * std::cos(dip), std::sin(azimuth) * std::cos(dip), -std::sin(dip) };
  }

  static auto taper(double base, double tip, double length)
  {
    return [=](double s) { return base + std::min(1.0, s / length) * (tip - base); };
  }

  void maize()
  {
    const double stemRadius = this->u(0.25, 0.40), stemLength = this->u(2.0, 3.5);
    const double tiltX = this->u(-0.07, 0.07), tiltY = this->u(-0.07, 0.07);
    RootDraft stem;
    for (double z = stemLength; z > -1e-9; z -= this->D.step())
      stem.points.push_back(this->D.point({ tiltX * z, tiltY * z, z }, stemRadius));
    this->D.Drafts.push_back(stem);
    auto stemAt = [&](double height) {
      const auto& line = this->D.Drafts[0].points;
      size_t best = 0;
      for (size_t i = 1; i < line.size(); ++i)
        if (std::abs(this->D.position(line[i])[2] - height) < std::abs(this->D.position(line[best])[2] - height))
          best = i;
      return line[best];
    };
    const LateralClass first{ 0.6, 1.0, 0.25, 0.6, 0.015, 0.025, false, 0.15, 0.6, 5.0, 60, 90, 0.08, 0.12 };
    std::vector<int> levelOne;

    // The primary root from the stem's end, and the seminal roots beside it.
    const double primaryRadius = this->u(0.04, 0.055), primaryLength = this->u(10, 16);
    levelOne.push_back(this->D.grow(0, 1, stemAt(0), { this->u(-0.1, 0.1), this->u(-0.1, 0.1), -1 },
      primaryLength, 0.5, taper(primaryRadius, 0.75 * primaryRadius, primaryLength)));
    const int seminal = this->D.integer(2, 4);
    const double seminalAzimuth = this->u(0, 2 * kPi);
    for (int k = 0; k < seminal; ++k)
    {
      const double r = this->u(0.035, 0.05), length = this->u(6, 12);
      levelOne.push_back(this->D.grow(0, 1, stemAt(this->u(0.05, 0.25)),
        outward(seminalAzimuth + 2 * kPi * k / seminal + this->u(-0.3, 0.3), this->u(0.5, 1.1)), length, 0.3,
        taper(r, 0.75 * r, length)));
    }

    // Whorls of nodal roots up the stem; the top one young and short.
    const int whorls = this->D.integer(2, 4);
    double height = this->u(0.4, 0.7);
    for (int w = 0; w < whorls && height < stemLength - 0.4; ++w, height += this->u(0.35, 0.7))
    {
      const bool young = w == whorls - 1;
      const int count = std::min(10, this->D.integer(4, 7) + w);
      const double offset = this->u(0, 2 * kPi);
      for (int k = 0; k < count; ++k)
      {
        const double r = stemRadius / this->u(4, 6);
        const double length = young ? this->u(0.15, 1.0) : this->u(4, 10) * (1 - 0.12 * w);
        const int root = this->D.grow(0, 1, stemAt(height),
          outward(offset + 2 * kPi * k / count + this->u(-0.25, 0.25), this->u(0.05, 0.5)), length,
          this->u(0.15, 0.35), taper(r, 0.7 * r, length));
        if (!young)
          levelOne.push_back(root);
      }
    }
    if (this->P.maxLevel >= 2)
      for (int root : levelOne)
        this->branch(root, 2, first, root == levelOne.front() ? 0.3 : stemRadius + first.basalZone);
  }

  void taproot()
  {
    const double top = this->u(0.12, 0.22), length = this->u(8, 14);
    const double tip = std::max(0.03, 0.2 * top);
    const int32_t start = this->D.point({ 0, 0, 0 }, top);
    const int primary = this->D.grow(-1, 1, start, { this->u(-0.05, 0.05), this->u(-0.05, 0.05), -1 }, length, 0.6,
      taper(top, tip, length), 0.02);
    const LateralClass first{ 0.3, 1.0, 0.25, 0.5, 0.25, 0.4, true, 0.3, 0.9, 10.0, 50, 80, 0.18, 0.25 };
    if (this->P.maxLevel >= 2)
      this->branch(primary, 2, first, first.basalZone);
  }

  // Laterals of `level` along draft `parent`, from `start` cm after its base
  // to the apical zone before its tip, and laterals of the next level on
  // the longer ones.
  void branch(int parent, int level, const LateralClass& c, double start)
  {
    const std::vector<int32_t> line = this->D.Drafts[parent].points; // a copy: Drafts grows below
    std::vector<double> along(line.size(), 0);
    for (size_t i = 1; i < line.size(); ++i)
      along[i] = along[i - 1] + distance(this->D.position(line[i - 1]), this->D.position(line[i]));
    const double length = along.back();
    std::vector<std::pair<int, double>> children; // draft, length
    size_t i = 1;
    for (double at = start + this->u(0, c.spacingMax); at < length - c.apicalZone;
         at += this->u(c.spacingMin, c.spacingMax))
    {
      while (i + 1 < line.size() && along[i] < at)
        ++i;
      if (i + 1 >= line.size())
        break;
      const Point3 tangent = this->D.tangent(parent, i);
      const Point3 direction = around(tangent, this->u(c.angleMin, c.angleMax), this->u(0, 2 * kPi));
      const double left = length - at;
      const bool reaching = this->u(0, 1) < c.reachingShare;
      double grown = reaching ? left + this->u(0.5, 3.0) : std::min(c.lengthCap, this->u(c.lengthMin, c.lengthMax) * left);
      grown = std::max(grown, 0.1);
      const double r0 =
        c.relativeRadius ? std::max(0.015, this->u(c.radiusMin, c.radiusMax) * this->D.skeleton().radius[line[i]])
                         : this->u(c.radiusMin, c.radiusMax);
      const int child = this->D.grow(parent, level, line[i], direction, grown, reaching ? 3 * c.bend : c.bend,
        taper(r0, 0.8 * r0, grown));
      children.emplace_back(child, grown);
    }
    if (level + 1 > this->P.maxLevel)
      return;
    const LateralClass second{ 0.3, 0.3, 0.4, 0.8, 0.012, 0.018, false, 0.2, 0.5, 0.8, 60, 90, 0.0, 0.0 };
    for (const auto& [child, grown] : children)
      if (grown > 2.0)
        this->branch(child, level + 1, second, second.basalZone);
  }

  const PlantRootParameters& P;
  RootDrafts D;
};
} // namespace

SyntheticRootSystem makePlantRootSystem(const PlantRootParameters& p)
{
  if (p.maxLevel < 1 || p.maxLevel > 3)
    throw std::invalid_argument("The highest level must be 1, 2 (first-order laterals) or 3 (second-order).");
  if (!(p.excavationDepth >= 0) || !std::isfinite(p.excavationDepth))
    throw std::invalid_argument("The excavation depth must be a number >= 0 (0: the whole plant).");
  if (!(p.step > 0) || !std::isfinite(p.step))
    throw std::invalid_argument("The sample step must be positive.");
  SyntheticRootSystem out;
  PlantGenerator(p, out).run();
  return out;
}

} // namespace toporoot
