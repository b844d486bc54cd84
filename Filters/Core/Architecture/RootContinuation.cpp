#include "RootContinuation.h"

#include "SkeletonStretch.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace toporoot
{
namespace
{
class StretchMeter
{
public:
  StretchMeter(const RootSkeleton& s, const std::vector<TreeBranch>& b, const std::vector<int>& continuation)
    : S(s)
    , Branches(b)
    , Continuation(continuation)
    , Spacing(medianEdgeLength(s))
  {
  }

  // The root arriving at the last point of branch `b`, walked backwards
  // through the branches continued into it.
  Stretch arriving(int b) const
  {
    const int32_t junction = this->Branches[b].points.back();
    StretchWalk w(this->S, this->S.points[junction], this->S.radius[junction], this->window(junction));
    int current = b;
    for (int i = static_cast<int>(this->Branches[current].points.size()) - 2; !w.done();)
    {
      if (i < 0)
      {
        const int parent = this->Branches[current].parent;
        if (parent < 0)
        {
          for (size_t k = 0; k < this->Branches[current].leadIn.size() && !w.done(); ++k)
            w.visit(this->Branches[current].leadIn[k]);
          break;
        }
        if (this->Continuation[parent] != current)
          break;
        current = parent;
        i = static_cast<int>(this->Branches[current].points.size()) - 2;
        continue;
      }
      w.visit(this->Branches[current].points[i--]);
    }
    Stretch st = w.result();
    st.direction = scaled(st.direction, -1.0); // towards the junction
    return st;
  }

  // The branches of `path` from their junction, run on into the
  // straightest descendant where they are shorter than the stretch.
  Stretch leaving(const std::vector<int>& path) const
  {
    const int32_t junction = this->Branches[path.front()].points.front();
    StretchWalk w(this->S, this->S.points[junction], this->S.radius[junction], this->window(junction));
    size_t step = 0;
    int current = path.front();
    for (size_t i = 1; !w.done();)
    {
      if (i >= this->Branches[current].points.size())
      {
        const auto& children = this->Branches[current].children;
        if (++step < path.size())
          current = path[step];
        else if (children.empty())
          break;
        else
          current = this->straightest(children, w.heading());
        i = 1;
        continue;
      }
      w.visit(this->Branches[current].points[i++]);
    }
    return w.result();
  }

  // Where the root at the end of `b` can go on: its children, and in place
  // of a child that ends before its stretch does (the voxel graph splits a
  // crossing or two close branchings into junctions a voxel or two apart),
  // that child's own outlets. Each outlet is the chain of branches from the
  // junction to it.
  std::vector<std::vector<int>> outlets(int b) const
  {
    const int32_t junction = this->Branches[b].points.back();
    std::vector<std::vector<int>> out, open;
    for (int c : this->Branches[b].children)
      open.push_back({ c });
    while (!open.empty())
    {
      std::vector<int> path = std::move(open.back());
      open.pop_back();
      const TreeBranch& last = this->Branches[path.back()];
      const bool within =
        distance(this->S.points[last.points.back()], this->S.points[junction]) < this->window(junction);
      if (within && !last.children.empty() && path.size() < 8)
        for (int c : last.children)
        {
          path.push_back(c);
          open.push_back(path);
          path.pop_back();
        }
      else
        out.push_back(std::move(path));
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  // How much thinner `out` is than `in`: ln(r_in / r_out), 0 when not
  // thinner, with half a point spacing added to both radii. A root keeps
  // its radius where it goes on; a lateral is thinner. A child measured
  // thicker is no evidence against it (junctions inflate radii), and at the
  // voxel scale radii come in steps (1, 1.41, 1.73 voxels) that are not a
  // change of the root.
  double spacing() const { return this->Spacing; }

  double thinning(const Stretch& in, const Stretch& out) const
  {
    const double pad = 0.5 * this->Spacing;
    if (!(in.radius > 0) || !(out.radius > 0))
      return 0;
    return std::max(0.0, std::log((in.radius + pad) / (out.radius + pad)));
  }

private:
  double window(int32_t junction) const { return 2 * this->S.radius[junction] + 4 * this->Spacing; }

  int straightest(const std::vector<int>& children, const Point3& heading) const
  {
    int next = children.front();
    double best = -2;
    for (int child : children)
    {
      const auto& pts = this->Branches[child].points;
      const size_t ahead = std::min<size_t>(pts.size() - 1, 3);
      const double alignment = dot(heading, unit(subtract(this->S.points[pts[ahead]], this->S.points[pts[0]])));
      if (alignment > best)
        best = alignment, next = child;
    }
    return next;
  }

  const RootSkeleton& S;
  const std::vector<TreeBranch>& Branches;
  const std::vector<int>& Continuation;
  double Spacing;
};
} // namespace

std::vector<int> chooseContinuations(
  const RootSkeleton& s, const std::vector<TreeBranch>& branches, const ContinuationParameters& p)
{
  if (!(p.radiusWeight >= 0) || !std::isfinite(p.radiusWeight) || !(p.tieTolerance >= 0) ||
    !(p.reachWeight >= 0) || !std::isfinite(p.reachWeight))
    throw std::invalid_argument("the continuation's radius and reach weights and tie tolerance must be numbers >= 0");
  const int count = static_cast<int>(branches.size());
  // Bottom-up: depth (junctions below, the thesis' d(b)) and reach along the
  // deepest chain (l(b)), and the farthest reach below each branch.
  std::vector<int> depth(count, 0), deepest(count, -1);
  std::vector<double> reach(count, 0), farthest(count, 0);
  for (int k = count - 1; k >= 0; --k)
  {
    const TreeBranch& b = branches[k];
    reach[k] = farthest[k] = b.length;
    for (int c : b.children)
    {
      farthest[k] = std::max(farthest[k], b.length + farthest[c]);
      if (deepest[k] < 0 || depth[c] > depth[deepest[k]] ||
        (depth[c] == depth[deepest[k]] && reach[c] > reach[deepest[k]]))
        deepest[k] = c;
    }
    if (deepest[k] >= 0)
    {
      depth[k] = depth[deepest[k]] + 1;
      reach[k] = reach[deepest[k]] + b.length;
    }
  }
  if (p.rule == ContinuationRule::Reach)
    return deepest;

  std::vector<int> continuation(count, -1);
  std::vector<uint8_t> decided(count, 0); // inside a junction's ball, by the junction before it
  const StretchMeter meter(s, branches, continuation);
  for (int k = 0; k < count; ++k)
  {
    const TreeBranch& b = branches[k];
    if (b.children.empty() || decided[k])
      continue;
    if (b.children.size() == 1)
    {
      continuation[k] = b.children.front();
      continue;
    }
    const Stretch in = meter.arriving(k);
    const std::vector<std::vector<int>> outlets = meter.outlets(k);
    // How far each outlet reaches (its chain, then the longest way below it).
    std::vector<double> reachOf;
    for (const auto& path : outlets)
    {
      double l = farthest[path.back()];
      for (size_t i = 0; i + 1 < path.size(); ++i)
        l += branches[path[i]].length;
      reachOf.push_back(l);
    }
    const double longest = *std::max_element(reachOf.begin(), reachOf.end());
    const double pad = 4 * meter.spacing();
    std::vector<double> cost;
    for (size_t i = 0; i < outlets.size(); ++i)
    {
      const Stretch out = meter.leaving(outlets[i]);
      cost.push_back(1 - dot(in.direction, out.direction) + p.radiusWeight * meter.thinning(in, out) +
        p.reachWeight * std::log((longest + pad) / (reachOf[i] + pad)));
    }
    const double least = *std::min_element(cost.begin(), cost.end());
    size_t chosen = outlets.size();
    for (size_t i = 0; i < outlets.size(); ++i)
      if (cost[i] <= least + p.tieTolerance &&
        (chosen == outlets.size() || farthest[outlets[i].back()] > farthest[outlets[chosen].back()]))
        chosen = i;
    // The chain to the chosen outlet continues the root; the junctions on
    // it are decided with this one.
    int from = k;
    for (int next : outlets[chosen])
    {
      continuation[from] = next;
      decided[from] = 1;
      from = next;
    }
  }
  return continuation;
}

} // namespace toporoot
