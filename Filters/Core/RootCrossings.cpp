#include "RootCrossings.h"

#include "PointGraph.h"
#include "SkeletonBranches.h"
#include "SkeletonStretch.h"
#include "UnionFind.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace toporoot
{
namespace
{
struct Arm
{
  int branch;
  bool atFront; // which end of the branch lies in the cluster
};

struct Cluster
{
  std::vector<int32_t> members; // junction points
  std::vector<Arm> arms;
  std::vector<int> internal; // branches joining two members
  bool usable = true;        // no loop, no fixed point
};

class CrossingFinder
{
public:
  CrossingFinder(const RootSkeleton& s, const std::vector<uint8_t>& allowed, const std::vector<uint8_t>& fixed,
    const CrossingParameters& p)
    : S(s)
    , Fixed(fixed)
    , P(p)
    , Spacing(medianEdgeLength(s))
  {
    this->Branches = splitIntoBranches(PointGraph(s), allowed);
    this->Live.assign(this->Branches.size(), 1);
    this->Ends.assign(static_cast<size_t>(s.pointCount()), 0);
    for (const auto& b : this->Branches)
      ++this->Ends[b.front()], ++this->Ends[b.back()];
    this->Points = s.points;
    this->Radius = s.radius;
    this->Source.resize(s.points.size());
    std::iota(this->Source.begin(), this->Source.end(), 0);
  }

  int64_t run()
  {
    int64_t crossings = 0;
    for (Cluster& c : this->clusters())
      if (c.usable && c.arms.size() == 4)
        crossings += this->passOver(c);
    return crossings;
  }

  CrossingResult result() &&
  {
    CrossingResult r;
    r.skeleton.points = std::move(this->Points);
    r.skeleton.radius = std::move(this->Radius);
    for (size_t b = 0; b < this->Branches.size(); ++b)
      if (this->Live[b])
        r.skeleton.polylines.push_back(std::move(this->Branches[b]));
    r.sourcePoint = std::move(this->Source);
    return r;
  }

private:
  bool isJunction(int32_t q) const { return this->Ends[q] >= 3; }

  // Junctions joined by branches no longer than their radii, with their arms.
  std::vector<Cluster> clusters()
  {
    const int32_t n = this->S.pointCount();
    UnionFind uf(static_cast<size_t>(n));
    std::vector<uint8_t> joining(this->Branches.size(), 0);
    for (size_t k = 0; k < this->Branches.size(); ++k)
    {
      const auto& b = this->Branches[k];
      const int32_t a = b.front(), c = b.back();
      if (a != c && this->isJunction(a) && this->isJunction(c) &&
        polylineLength(this->S, b) <= std::max(this->S.radius[a], this->S.radius[c]))
      {
        uf.unite(a, c);
        joining[k] = 1;
      }
    }
    std::vector<int> index(static_cast<size_t>(n), -1);
    std::vector<Cluster> out;
    for (int32_t q = 0; q < n; ++q)
      if (this->isJunction(q))
      {
        int& i = index[uf.find(q)];
        if (i < 0)
        {
          i = static_cast<int>(out.size());
          out.emplace_back();
        }
        out[i].members.push_back(q);
        out[i].usable = out[i].usable && !(q < static_cast<int32_t>(this->Fixed.size()) && this->Fixed[q]);
      }
    for (size_t k = 0; k < this->Branches.size(); ++k)
    {
      const auto& b = this->Branches[k];
      const bool front = this->isJunction(b.front()), back = this->isJunction(b.back());
      const int cf = front ? index[uf.find(b.front())] : -1, cb = back ? index[uf.find(b.back())] : -1;
      if (cf >= 0 && cf == cb)
      {
        if (joining[k])
          out[cf].internal.push_back(static_cast<int>(k));
        else
          out[cf].usable = false; // a loop through the cluster: not a plain crossing
        continue;
      }
      if (cf >= 0)
        out[cf].arms.push_back({ static_cast<int>(k), true });
      if (cb >= 0)
        out[cb].arms.push_back({ static_cast<int>(k), false });
    }
    return out;
  }

  Stretch measure(const Arm& arm, const Point3& centre, double ball) const
  {
    const auto& b = this->Branches[arm.branch];
    StretchWalk w(this->S, centre, ball, 2 * ball + 4 * this->Spacing);
    for (size_t i = 0; i < b.size() && !w.done(); ++i)
      w.visit(arm.atFront ? b[i] : b[b.size() - 1 - i]);
    return w.result();
  }

  bool straight(const Stretch& a, const Stretch& b) const
  {
    const double turn = 1 + dot(a.direction, b.direction); // 0 straight through
    const double thin = std::min(a.radius, b.radius), thick = std::max(a.radius, b.radius);
    return turn <= 1 - std::cos(this->P.maximumTurn * M_PI / 180) && thick <= this->P.maximumRadiusRatio * thin;
  }

  int64_t passOver(const Cluster& c)
  {
    Point3 centre{ 0, 0, 0 };
    double ball = 0;
    for (int32_t q : c.members)
    {
      centre = add(centre, scaled(this->S.points[q], 1.0 / static_cast<double>(c.members.size())));
      ball = std::max(ball, this->S.radius[q]);
    }
    std::array<Stretch, 4> st;
    for (int k = 0; k < 4; ++k)
      st[k] = this->measure(c.arms[k], centre, ball);
    static const int pairings[3][4] = { { 0, 1, 2, 3 }, { 0, 2, 1, 3 }, { 0, 3, 1, 2 } };
    int best = -1;
    double bestTurn = 0;
    for (int k = 0; k < 3; ++k)
    {
      const int* q = pairings[k];
      if (!this->straight(st[q[0]], st[q[1]]) || !this->straight(st[q[2]], st[q[3]]))
        continue;
      const double turn = 2 + dot(st[q[0]].direction, st[q[1]].direction) + dot(st[q[2]].direction, st[q[3]].direction);
      if (best < 0 || turn < bestTurn)
        best = k, bestTurn = turn;
    }
    if (best < 0)
      return 0;
    const int* q = pairings[best];
    // The thinner pair passes over.
    const bool secondThinner = st[q[2]].radius + st[q[3]].radius < st[q[0]].radius + st[q[1]].radius;
    const Arm a = c.arms[secondThinner ? q[2] : q[0]], b = c.arms[secondThinner ? q[3] : q[1]];
    auto end = [&](const Arm& arm) -> int32_t& {
      auto& line = this->Branches[arm.branch];
      return arm.atFront ? line.front() : line.back();
    };
    // The copy: of the member nearest the middle of the pair's two ends.
    const Point3 middle = scaled(add(this->S.points[end(a)], this->S.points[end(b)]), 0.5);
    int32_t source = c.members.front();
    for (int32_t m : c.members)
      if (distance(this->S.points[m], middle) < distance(this->S.points[source], middle))
        source = m;

    // Try it: re-attach the pair to the copy, drop the cluster's branches
    // left hanging, and keep it only if the points stay connected.
    const int32_t copy = static_cast<int32_t>(this->Points.size());
    const int32_t oldA = end(a), oldB = end(b);
    std::vector<int> ends = this->Ends; // a local count, members only matter
    --ends[oldA], --ends[oldB];
    std::vector<int> dropped;
    for (bool changed = true; changed;)
    {
      changed = false;
      for (int k : c.internal)
      {
        const auto& line = this->Branches[k];
        if (!this->Live[k] || std::find(dropped.begin(), dropped.end(), k) != dropped.end())
          continue;
        if (ends[line.front()] == 1 || ends[line.back()] == 1)
        {
          dropped.push_back(k);
          --ends[line.front()], --ends[line.back()];
          changed = true;
        }
      }
    }
    for (int k : dropped)
      this->Live[k] = 0;
    end(a) = copy;
    end(b) = copy;
    if (!this->connected(copy + 1))
    {
      end(a) = oldA;
      end(b) = oldB;
      for (int k : dropped)
        this->Live[k] = 1;
      return 0;
    }
    this->Ends = std::move(ends);
    this->Ends.push_back(2);
    this->Points.push_back(this->S.points[source]);
    this->Radius.push_back(this->S.radius[source]);
    this->Source.push_back(source);
    return 1;
  }

  // Whether the live branches form one component (points 0 .. count - 1).
  bool connected(int32_t count) const
  {
    UnionFind uf(static_cast<size_t>(count));
    int64_t sets = 0;
    std::vector<uint8_t> used(static_cast<size_t>(count), 0);
    for (size_t k = 0; k < this->Branches.size(); ++k)
      if (this->Live[k])
      {
        const int32_t a = this->Branches[k].front(), b = this->Branches[k].back();
        sets += !used[a] + (a != b && !used[b]);
        used[a] = used[b] = 1;
        sets -= uf.unite(a, b);
      }
    return sets <= 1;
  }

  const RootSkeleton& S;
  const std::vector<uint8_t>& Fixed;
  const CrossingParameters& P;
  double Spacing;
  std::vector<std::vector<int32_t>> Branches;
  std::vector<uint8_t> Live;
  std::vector<int> Ends; // branch ends at each point
  std::vector<Point3> Points;
  std::vector<double> Radius;
  std::vector<int32_t> Source;
};
} // namespace

CrossingResult passOverCrossings(const RootSkeleton& s, const std::vector<uint8_t>& allowed,
  const std::vector<uint8_t>& fixed, const CrossingParameters& p)
{
  if (!(p.maximumTurn >= 0 && p.maximumTurn <= 90) || !(p.maximumRadiusRatio >= 1))
    throw std::invalid_argument(
      "a crossing's pairs must turn by 0 to 90 degrees at most, with a radius ratio of at least 1");
  CrossingFinder finder(s, allowed, fixed, p);
  const int64_t crossings = finder.run();
  CrossingResult r = std::move(finder).result();
  r.crossings = crossings;
  return r;
}

} // namespace toporoot
