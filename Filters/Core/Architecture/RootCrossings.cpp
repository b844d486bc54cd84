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

  // The ends of branches at each junction, as arms.
  std::vector<std::vector<Arm>> armsAt() const
  {
    std::vector<std::vector<Arm>> at(this->S.points.size());
    for (size_t k = 0; k < this->Branches.size(); ++k)
    {
      const auto& b = this->Branches[k];
      if (this->isJunction(b.front()))
        at[b.front()].push_back({ static_cast<int>(k), true });
      if (this->isJunction(b.back()))
        at[b.back()].push_back({ static_cast<int>(k), false });
    }
    return at;
  }

  // Whether junction q (of three arms) is where two roots running side by
  // side merge into the fused branch `k`: its two other arms leave it the
  // same way, within `maximumSpread` degrees of each other.
  bool mergesInto(int32_t q, int k, const std::vector<std::vector<Arm>>& at) const
  {
    if (at[q].size() != 3)
      return false;
    std::vector<Stretch> others;
    for (const Arm& arm : at[q])
      if (arm.branch != k)
        others.push_back(this->measure(arm, this->S.points[q], this->S.radius[q]));
    return others.size() == 2 &&
      dot(others[0].direction, others[1].direction) >= std::cos(this->P.maximumSpread * M_PI / 180);
  }

  // Junctions joined by branches no longer than their radii, or by a fused
  // stretch of two roots (a branch at most fusedLength radii long between
  // two junctions where two arms merge into it), with their arms.
  std::vector<Cluster> clusters()
  {
    const int32_t n = this->S.pointCount();
    UnionFind uf(static_cast<size_t>(n));
    std::vector<uint8_t> joining(this->Branches.size(), 0);
    const std::vector<std::vector<Arm>> at = this->armsAt();
    for (size_t k = 0; k < this->Branches.size(); ++k)
    {
      const auto& b = this->Branches[k];
      const int32_t a = b.front(), c = b.back();
      if (a == c || !this->isJunction(a) || !this->isJunction(c))
        continue;
      const double radius = std::max(this->S.radius[a], this->S.radius[c]);
      const double length = polylineLength(this->S, b);
      const bool shortJoin = length <= radius;
      const bool fused = !shortJoin && length <= this->P.fusedLength * radius &&
        this->mergesInto(a, static_cast<int>(k), at) && this->mergesInto(c, static_cast<int>(k), at);
      if (shortJoin || fused)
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

  // The arm's direction away from its junction (at `centre`, ball `ball`),
  // outside the ball.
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
    double ball = 0;
    for (int32_t q : c.members)
      ball = std::max(ball, this->S.radius[q]);
    std::array<Stretch, 4> st;
    for (int k = 0; k < 4; ++k)
    {
      const auto& line = this->Branches[c.arms[k].branch];
      const int32_t at = c.arms[k].atFront ? line.front() : line.back();
      st[k] = this->measure(c.arms[k], this->S.points[at], ball);
    }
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
    // The pair's way through the cluster: a copy of the cluster's branches
    // between its two ends (a fused stretch of two roots belongs to both),
    // or, where the ends are closer than the junctions' radii, one copy
    // point (of the member nearest the middle of the two ends) that both
    // ends share.
    const int32_t oldA = end(a), oldB = end(b);
    std::vector<int32_t> through = this->internalPath(c, oldA, oldB);
    const size_t pointsBefore = this->Points.size(), branchesBefore = this->Branches.size();
    auto copyOf = [&](int32_t q) {
      this->Points.push_back(this->S.points[q]);
      this->Radius.push_back(this->S.radius[q]);
      this->Source.push_back(q);
      return static_cast<int32_t>(this->Points.size()) - 1;
    };
    if (through.size() < 2 || polylineLength(this->S, through) <= ball)
    {
      const Point3 middle = scaled(add(this->S.points[oldA], this->S.points[oldB]), 0.5);
      int32_t source = c.members.front();
      for (int32_t m : c.members)
        if (distance(this->S.points[m], middle) < distance(this->S.points[source], middle))
          source = m;
      end(a) = end(b) = copyOf(source);
    }
    else
    {
      std::vector<int32_t> line;
      for (int32_t q : through)
        line.push_back(copyOf(q));
      end(a) = line.front();
      end(b) = line.back();
      this->Branches.push_back(std::move(line));
      this->Live.push_back(1);
    }

    // Drop the cluster's branches left hanging, and keep the change only if
    // the points stay connected.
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
    if (!this->connected(static_cast<int32_t>(this->Points.size())))
    {
      end(a) = oldA;
      end(b) = oldB;
      for (int k : dropped)
        this->Live[k] = 1;
      this->Points.resize(pointsBefore);
      this->Radius.resize(pointsBefore);
      this->Source.resize(pointsBefore);
      this->Branches.resize(branchesBefore);
      this->Live.resize(branchesBefore);
      return 0;
    }
    this->Ends = std::move(ends);
    this->Ends.resize(this->Points.size(), 0);
    for (size_t k = branchesBefore; k < this->Branches.size(); ++k)
      ++this->Ends[this->Branches[k].front()], ++this->Ends[this->Branches[k].back()];
    ++this->Ends[end(a)], ++this->Ends[end(b)];
    return 1;
  }

  // The points from member `from` to member `to` along the cluster's own
  // branches (empty when none joins them; the one point when they are one).
  std::vector<int32_t> internalPath(const Cluster& c, int32_t from, int32_t to) const
  {
    if (from == to)
      return { from };
    // Breadth first over the members, through live internal branches.
    std::vector<int32_t> order{ from };
    std::vector<int> via{ -1 };
    std::vector<size_t> parentOf{ 0 };
    for (size_t i = 0; i < order.size(); ++i)
      for (int k : c.internal)
      {
        if (!this->Live[k])
          continue;
        const auto& line = this->Branches[k];
        const int32_t next = line.front() == order[i] ? line.back() : line.back() == order[i] ? line.front() : -1;
        if (next < 0 || std::find(order.begin(), order.end(), next) != order.end())
          continue;
        order.push_back(next);
        via.push_back(k);
        parentOf.push_back(i);
        if (next == to)
        {
          std::vector<int32_t> path{ to };
          for (size_t j = order.size() - 1; j > 0; j = parentOf[j])
          {
            const auto& l = this->Branches[via[j]];
            const bool forward = l.back() == order[j];
            for (size_t t = 1; t < l.size(); ++t)
              path.push_back(forward ? l[l.size() - 1 - t] : l[t]);
          }
          std::reverse(path.begin(), path.end());
          return path;
        }
      }
    return {};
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
