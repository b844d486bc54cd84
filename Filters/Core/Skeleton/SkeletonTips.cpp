#include "SkeletonTips.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace toporoot
{
namespace skeleton
{
namespace
{
using Vec = std::array<double, 3>;

Vec minus(const Vec& a, const Vec& b) { return { a[0] - b[0], a[1] - b[1], a[2] - b[2] }; }
double dotOf(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The voxels one flood has reached, as bits over the box around the tip that
// the flood cannot leave (every voxel it takes is within the tube's reach of
// the tip). The words are reused from tip to tip; a node-based hash set
// allocated per tip cost a third of the skeleton on a 4x finer scan.
class VisitedVoxels
{
public:
  /// An empty box of `reach` (world units) around voxel `centre`.
  void reset(const std::array<int64_t, 3>& centre, double reach, const double spacing[3])
  {
    size_t bits = 1;
    for (int a = 0; a < 3; ++a)
    {
      const int64_t half = static_cast<int64_t>(std::ceil(reach / spacing[a])) + 1;
      this->Low[a] = centre[a] - half;
      this->Size[a] = 2 * half + 1;
      bits *= static_cast<size_t>(this->Size[a]);
    }
    this->Words.assign((bits + 63) / 64, 0);
  }
  bool inBox(const std::array<int64_t, 3>& c) const
  {
    for (int a = 0; a < 3; ++a)
      if (c[a] < this->Low[a] || c[a] >= this->Low[a] + this->Size[a])
        return false;
    return true;
  }
  /// Adds `c` (in the box); false when it was there.
  bool insert(const std::array<int64_t, 3>& c)
  {
    const size_t bit = this->bitOf(c);
    uint64_t& word = this->Words[bit >> 6];
    const uint64_t mask = uint64_t(1) << (bit & 63);
    if (word & mask)
      return false;
    word |= mask;
    return true;
  }
  bool contains(const std::array<int64_t, 3>& c) const
  {
    const size_t bit = this->bitOf(c);
    return (this->Words[bit >> 6] >> (bit & 63)) & 1u;
  }

private:
  size_t bitOf(const std::array<int64_t, 3>& c) const
  {
    return static_cast<size_t>(
      (c[0] - this->Low[0]) + this->Size[0] * ((c[1] - this->Low[1]) + this->Size[1] * (c[2] - this->Low[2])));
  }
  std::array<int64_t, 3> Low{}, Size{};
  std::vector<uint64_t> Words;
};
} // namespace

int64_t extendTips(SkeletonGraph& g, const MaskedValues& shape, const GridDims& d, const double spacing[3],
  const double origin[3])
{
  const double h = (spacing[0] + spacing[1] + spacing[2]) / 3;
  int64_t moved = 0;
  VisitedVoxels seen;
  for (size_t n = 0; n < g.nodes.size(); ++n)
  {
    Node& end = g.nodes[n];
    if (!end.alive || end.junction || g.degree(static_cast<int>(n)) != 1)
      continue;
    Branch& b = g.branches[end.branches.front()];
    if (!b.alive || b.a == b.b)
      continue;
    const bool atA = b.a == static_cast<int>(n);
    // The branch's direction at the end: its chord over the last 3 voxels,
    // or over a radius for a thick root.
    const Vec& tip = end.sample.position;
    double r = end.sample.radius; // the root's radius there: the largest over the same samples
    Vec inner = tip;
    for (double window = 3 * h;;)
    {
      inner = g.nodes[atA ? b.b : b.a].sample.position;
      for (size_t k = 0; k < b.interior.size(); ++k)
      {
        const Sample& sample = b.interior[atA ? k : b.interior.size() - 1 - k];
        inner = sample.position;
        r = std::max(r, static_cast<double>(sample.radius));
        if (std::sqrt(dotOf(minus(tip, inner), minus(tip, inner))) >= window)
          break;
      }
      if (window >= r)
        break;
      window = r;
    }
    Vec dir = minus(tip, inner);
    const double norm = std::sqrt(dotOf(dir, dir));
    if (!(norm >= 1.5 * h))
      continue;
    for (double& c : dir)
      c /= norm;

    // A thin tip may have lost 20 voxels; a thick end's face is a radius away.
    const bool thick = r > 2.5 * h;
    const double tube = std::max(1.5 * r, r + h), ahead = thick ? r + 3 * h : 40 * h;
    const double deepest2 = (1.2 * r + h) * (1.2 * r + h);
    int64_t start[3];
    for (int a = 0; a < 3; ++a)
      start[a] = std::llround((tip[a] - origin[a]) / spacing[a]);
    if (!d.contains(start[0], start[1], start[2]) || !shape.contains(d.index(start[0], start[1], start[2])))
      continue;
    double farthest = 0;
    std::vector<std::pair<double, double>> reached; // (ahead, across) of each voxel
    // The flood reaches the same voxels in any order: each is judged by its
    // own position, so only the set matters.
    std::vector<std::array<int64_t, 3>> open{ { start[0], start[1], start[2] } };
    // A voxel the flood takes has t in [-h, ahead] and is at most `tube`
    // across: within sqrt(ahead^2 + tube^2) of the tip (ahead >= h), plus
    // the rounding of the tip to its voxel.
    seen.reset(open.front(), std::sqrt(ahead * ahead + tube * tube) + h, spacing);
    seen.insert(open.front());
    while (!open.empty())
    {
      const std::array<int64_t, 3> c = open.back();
      open.pop_back();
      for (int64_t dz = -1; dz <= 1; ++dz)
        for (int64_t dy = -1; dy <= 1; ++dy)
          for (int64_t dx = -1; dx <= 1; ++dx)
          {
            const std::array<int64_t, 3> cj{ c[0] + dx, c[1] + dy, c[2] + dz };
            if ((dx == 0 && dy == 0 && dz == 0) || !d.contains(cj[0], cj[1], cj[2]))
              continue;
            if (!seen.inBox(cj) || seen.contains(cj))
              continue;
            const int64_t j = d.index(cj[0], cj[1], cj[2]);
            if (!shape.contains(j))
              continue;
            const Vec x{ origin[0] + cj[0] * spacing[0], origin[1] + cj[1] * spacing[1], origin[2] + cj[2] * spacing[2] };
            const Vec rel = minus(x, tip);
            const double t = dotOf(rel, dir);
            const double across2 = dotOf(rel, rel) - t * t;
            // Only through the root's own tube: a voxel deeper inside the shape
            // than the root is thick belongs to something thicker (a spur
            // pointing into the stem would run on through it).
            if (t < -h || t > ahead || across2 > tube * tube || shape[j] > deepest2)
              continue;
            seen.insert(cj);
            open.push_back(cj);
            farthest = std::max(farthest, t);
            reached.emplace_back(t, std::sqrt(std::max(0.0, across2)));
          }
    }
    // Where the centreline ends: a radius inside a rounded end; at a cut
    // end (a flat face, where the symmetric thinning stops a radius short,
    // as a medial axis does) on the face. The shape's width 1.5 voxels below
    // the farthest point tells them apart: a hemisphere is sqrt(3 r h) wide
    // there, a cut as wide as the root.
    double flat = 0;
    if (thick)
    {
      double width = 0;
      for (const auto& [t, across] : reached)
        if (t >= farthest - 1.5 * h)
          width = std::max(width, across);
      const double hemisphere = std::sqrt(3 * r * h);
      flat = std::clamp((width - hemisphere) / (r - hemisphere), 0.0, 1.0);
    }
    if (thick && flat < 0.5)
      continue; // a rounded end: its centreline ends where it is
    const double extension = farthest - (1 - flat) * r;
    if (!(extension >= h))
      continue;
    // The old end becomes a sample; new samples every voxel out to the new end.
    std::vector<Sample> added;
    added.push_back(end.sample);
    const int steps = static_cast<int>(std::floor(extension / h));
    for (int k = 1; k < steps; ++k)
      added.push_back(Sample{ { tip[0] + dir[0] * k * h, tip[1] + dir[1] * k * h, tip[2] + dir[2] * k * h },
        end.sample.radius });
    const Vec newTip{ tip[0] + dir[0] * extension, tip[1] + dir[1] * extension, tip[2] + dir[2] * extension };
    if (atA)
      b.interior.insert(b.interior.begin(), added.rbegin(), added.rend());
    else
      b.interior.insert(b.interior.end(), added.begin(), added.end());
    end.sample.position = newTip;
    ++moved;
  }
  return moved;
}

} // namespace skeleton
} // namespace toporoot
