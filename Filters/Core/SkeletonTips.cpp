#include "SkeletonTips.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace toporoot
{
namespace skeleton
{
namespace
{
using Vec = std::array<double, 3>;

Vec minus(const Vec& a, const Vec& b) { return { a[0] - b[0], a[1] - b[1], a[2] - b[2] }; }
double dotOf(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
} // namespace

int64_t extendTips(SkeletonGraph& g, const MaskedValues& shape, const GridDims& d, const double spacing[3],
  const double origin[3])
{
  const double h = (spacing[0] + spacing[1] + spacing[2]) / 3;
  int64_t moved = 0;
  for (size_t n = 0; n < g.nodes.size(); ++n)
  {
    Node& end = g.nodes[n];
    if (!end.alive || end.junction || g.degree(static_cast<int>(n)) != 1)
      continue;
    Branch& b = g.branches[end.branches.front()];
    if (!b.alive || b.a == b.b)
      continue;
    const bool atA = b.a == static_cast<int>(n);
    // The branch's direction at the end: its chord over the last 3 voxels.
    const Vec& tip = end.sample.position;
    Vec inner = g.nodes[atA ? b.b : b.a].sample.position;
    double r = end.sample.radius; // the root's radius there: the largest over the same samples
    for (size_t k = 0; k < b.interior.size(); ++k)
    {
      const Sample& sample = b.interior[atA ? k : b.interior.size() - 1 - k];
      inner = sample.position;
      r = std::max(r, static_cast<double>(sample.radius));
      if (std::sqrt(dotOf(minus(tip, inner), minus(tip, inner))) >= 3 * h)
        break;
    }
    // Only thin roots lose their tips; a thick one's end (the stem's cut
    // top) sits about a radius inside its cap already.
    if (r > 2.5 * h)
      continue;
    Vec dir = minus(tip, inner);
    const double norm = std::sqrt(dotOf(dir, dir));
    if (!(norm >= 1.5 * h))
      continue;
    for (double& c : dir)
      c /= norm;

    const double tube = std::max(1.5 * r, r + h), ahead = 40 * h;
    int64_t start[3];
    for (int a = 0; a < 3; ++a)
      start[a] = std::llround((tip[a] - origin[a]) / spacing[a]);
    if (!d.contains(start[0], start[1], start[2]) || !shape.contains(d.index(start[0], start[1], start[2])))
      continue;
    double farthest = 0;
    std::vector<int64_t> open{ d.index(start[0], start[1], start[2]) };
    std::unordered_set<int64_t> seen(open.begin(), open.end());
    while (!open.empty())
    {
      const int64_t v = open.back();
      open.pop_back();
      const std::array<int64_t, 3> c = d.coordinates(v);
      d.forEachNeighbour26(c[0], c[1], c[2], [&](int64_t j) {
        if (seen.count(j) || !shape.contains(j))
          return;
        const std::array<int64_t, 3> cj = d.coordinates(j);
        const Vec x{ origin[0] + cj[0] * spacing[0], origin[1] + cj[1] * spacing[1], origin[2] + cj[2] * spacing[2] };
        const Vec rel = minus(x, tip);
        const double t = dotOf(rel, dir);
        const double across2 = dotOf(rel, rel) - t * t;
        if (t < -h || t > ahead || across2 > tube * tube)
          return;
        seen.insert(j);
        open.push_back(j);
        farthest = std::max(farthest, t);
      });
    }
    const double extension = farthest - r;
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

int64_t trimCaps(SkeletonGraph& g, double h)
{
  int64_t moved = 0;
  for (size_t n = 0; n < g.nodes.size(); ++n)
  {
    Node& end = g.nodes[n];
    if (!end.alive || end.junction || g.degree(static_cast<int>(n)) != 1)
      continue;
    Branch& b = g.branches[end.branches.front()];
    if (!b.alive || b.a == b.b || b.interior.empty())
      continue;
    const bool atA = b.a == static_cast<int>(n);
    // Samples from the end inwards: the end, then the interior.
    std::vector<const Sample*> line{ &end.sample };
    for (size_t k = 0; k < b.interior.size(); ++k)
      line.push_back(&b.interior[atA ? k : b.interior.size() - 1 - k]);
    auto contains = [&](const Sample& p, const Sample& q) {
      const Vec d = minus(q.position, p.position);
      return std::sqrt(dotOf(d, d)) + q.radius <= p.radius + std::max(2 * h, 0.15 * p.radius);
    };
    size_t cut = 0; // line[cut] becomes the end
    for (size_t i = 1; i < line.size(); ++i)
    {
      const Sample& p = *line[i];
      if (p.radius < 3 * h)
        continue; // a thin root's cap is a voxel
      if (std::sqrt(dotOf(minus(p.position, end.sample.position), minus(p.position, end.sample.position))) >
        2 * p.radius + h)
        break; // beyond any cap of this thickness
      bool holds = true;
      for (size_t j = 0; j < i && holds; ++j)
        holds = contains(p, *line[j]);
      if (holds)
        cut = i;
    }
    if (cut == 0)
      continue;
    end.sample = *line[cut];
    if (atA)
      b.interior.erase(b.interior.begin(), b.interior.begin() + static_cast<std::ptrdiff_t>(cut));
    else
      b.interior.erase(b.interior.end() - static_cast<std::ptrdiff_t>(cut), b.interior.end());
    ++moved;
  }
  return moved;
}

} // namespace skeleton
} // namespace toporoot
