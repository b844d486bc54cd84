// The hierarchy while applyEdits (HierarchyEdits.h) edits it: roots by
// index, parents as indices, removed roots kept (dead) so that indices stay
// valid, and the operations the edits are made of. Internal to
// HierarchyEdits.cpp (not installed); the edits' rules are documented there.
#pragma once

#include "RootHierarchy.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace toporoot
{
namespace editing
{
inline std::string pointText(const Point3& p)
{
  char text[96];
  std::snprintf(text, sizeof text, "(%.5g, %.5g, %.5g)", p[0], p[1], p[2]);
  return text;
}

inline std::string numberText(double v)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

class EditableHierarchy
{
public:
  EditableHierarchy(const RootSkeleton& s, const HierarchyResult& h)
    : s_(s)
  {
    std::map<int32_t, int32_t> indexOf;
    for (size_t k = 0; k < h.roots.size(); ++k)
      indexOf[h.roots[k].id] = static_cast<int32_t>(k);
    roots_ = h.roots;
    for (HierarchyRoot& r : roots_)
    {
      if (r.parent >= 0)
      {
        const auto found = indexOf.find(r.parent);
        if (found == indexOf.end())
          throw std::invalid_argument("root " + std::to_string(r.id) + " has parent " + std::to_string(r.parent) +
            ", which is not a root of the hierarchy");
        r.parent = found->second;
      }
    }
    // Parents must lead to a root without one: a cycle (a file edited by
    // hand) would have no levels.
    for (size_t k = 0; k < roots_.size(); ++k)
    {
      size_t steps = 0;
      for (int32_t j = static_cast<int32_t>(k); j >= 0; j = roots_[j].parent)
        if (++steps > roots_.size())
          throw std::invalid_argument("the roots' parents form a cycle (root " + std::to_string(h.roots[k].id) +
            " is among its own ancestors)");
    }
    alive_.assign(roots_.size(), 1);
    edited_.assign(roots_.size(), 0);
    // The stem region's parts belong to the stem one of their points is on
    // (a hierarchy read back gives its region points no root), else the nearest stem.
    for (const auto& part : h.stemRegion)
    {
      int32_t owner = -1;
      for (int32_t q : part)
      {
        const auto found = indexOf.find(q < static_cast<int32_t>(h.rootId.size()) ? h.rootId[q] : -1);
        if (found != indexOf.end() && isBase(found->second))
        {
          owner = found->second;
          break;
        }
      }
      if (owner < 0 && !part.empty())
        owner = nearestRoot(s.points[part.front()], [&](int32_t j) { return isBase(j) && roots_[j].level == 0; });
      regionOwner_.push_back(owner);
    }
  }

  bool isBase(int32_t k) const { return roots_[k].parent < 0; }
  const Point3& tipOf(int32_t k) const { return s_.points[roots_[k].points.back()]; }
  const Point3& pointOf(int32_t point) const { return s_.points[point]; }
  // The first point that is the root's own (its base point is its parent's).
  int32_t firstOwnPoint(int32_t k) const
  {
    const auto& p = roots_[k].points;
    return p.size() > 1 && !isBase(k) ? p[1] : p.front();
  }
  std::string describe(int32_t k) const { return "the root with its tip at " + pointText(tipOf(k)); }

  // True when `k` is `of` or one of its laterals (of any order).
  bool isWithin(int32_t k, int32_t of) const
  {
    for (size_t guard = 0; k >= 0 && guard <= roots_.size(); ++guard, k = roots_[k].parent)
      if (k == of)
        return true;
    return false;
  }

  // The live root whose tip is nearest `p` and within `tolerance`, or -1 with why not.
  int32_t rootAt(const Point3& p, double tolerance, std::string& why) const
  {
    int32_t best = -1;
    double bestDistance = std::numeric_limits<double>::infinity(), second = bestDistance;
    for (size_t k = 0; k < roots_.size(); ++k)
      if (alive_[k])
      {
        const double d = distance(tipOf(static_cast<int32_t>(k)), p);
        if (d < bestDistance)
        {
          second = bestDistance;
          bestDistance = d;
          best = static_cast<int32_t>(k);
        }
        else if (d < second)
          second = d;
      }
    // Two tips in range name no root for sure: a wrong one would be edited.
    if (best >= 0 && bestDistance <= tolerance && second <= tolerance)
    {
      why = "two roots have their tips within " + numberText(tolerance) + " of " + pointText(p) +
        " (at " + numberText(bestDistance) + " and " + numberText(second) + "): the edit names neither for sure";
      return -1;
    }
    if (best >= 0 && bestDistance <= tolerance)
      return best;
    why = "no root has its tip within " + numberText(tolerance) + " of " + pointText(p) +
      (best >= 0 ? " (the nearest tip is " + numberText(bestDistance) + " away)" : std::string()) +
      ": the root is gone or has moved";
    return -1;
  }

  // The position of root `k`'s own point nearest point `p`, and its distance.
  // Own points only: a lateral must stay on its parent when the parent moves.
  size_t nearestOn(int32_t k, const Point3& p, double* d = nullptr) const
  {
    const auto& points = roots_[k].points;
    size_t best = points.size() > 1 && !isBase(k) ? 1 : 0;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (size_t i = best; i < points.size(); ++i)
    {
      const double di = distance(s_.points[points[i]], p);
      if (di < bestDistance)
      {
        bestDistance = di;
        best = i;
      }
    }
    if (d)
      *d = bestDistance;
    return best;
  }

  // Of the live roots accepted by `allow`, the one passing nearest `p`.
  template <typename Allow>
  int32_t nearestRoot(const Point3& p, Allow allow) const
  {
    int32_t best = -1;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < roots_.size(); ++k)
    {
      const auto ki = static_cast<int32_t>(k);
      if (!alive_[k] || !allow(ki))
        continue;
      double d;
      nearestOn(ki, p, &d);
      if (d < bestDistance)
      {
        bestDistance = d;
        best = ki;
      }
    }
    return best;
  }

  // Root `k` leaves its parent for `parent`: its old base point stays with the
  // old parent and it starts at the point of `parent` nearest its first own point.
  void reattach(int32_t k, int32_t parent)
  {
    HierarchyRoot& r = roots_[k];
    std::vector<int32_t> own(r.points.begin() + (r.points.size() > 1 && !isBase(k) ? 1 : 0), r.points.end());
    const int32_t base = roots_[parent].points[nearestOn(parent, s_.points[own.front()])];
    r.points.assign(1, base);
    if (own.front() == base)
      own.erase(own.begin());
    r.points.insert(r.points.end(), own.begin(), own.end());
    if (r.points.size() < 2) // a root must span a step; keep the own point twice rather than lose it
      r.points.push_back(r.points.back());
    r.parent = parent;
    edited_[k] = 1;
  }

  int32_t removeWithin(int32_t k)
  {
    int32_t removed = 0;
    for (size_t j = 0; j < roots_.size(); ++j)
      if (alive_[j] && isWithin(static_cast<int32_t>(j), k))
      {
        alive_[j] = 0;
        ++removed;
      }
    return removed;
  }

  void moveChildren(int32_t from, int32_t to)
  {
    for (size_t j = 0; j < roots_.size(); ++j)
      if (alive_[j] && roots_[j].parent == from)
        roots_[j].parent = to;
  }

  // `branch` (a lateral of `root`) continues `root` from its base on; the
  // rest of `root` becomes a lateral there, with the laterals based on it.
  void joinBranch(int32_t root, int32_t branch)
  {
    const std::vector<int32_t> old = roots_[root].points;
    const auto position = [&](int32_t point) {
      const auto at = std::find(old.begin(), old.end(), point);
      return at != old.end() ? static_cast<size_t>(at - old.begin()) : nearestOn(root, s_.points[point]);
    };
    const size_t junction = position(roots_[branch].points.front());
    std::vector<int32_t> joined(old.begin(), old.begin() + static_cast<std::ptrdiff_t>(junction) + 1);
    joined.insert(joined.end(), roots_[branch].points.begin() + 1, roots_[branch].points.end());
    int32_t rest = -1;
    if (junction + 1 < old.size())
    {
      HierarchyRoot tail;
      tail.parent = root;
      tail.level = roots_[root].level + 1;
      tail.points.assign(old.begin() + static_cast<std::ptrdiff_t>(junction), old.end());
      rest = static_cast<int32_t>(roots_.size());
      tail.id = rest;
      roots_.push_back(std::move(tail));
      alive_.push_back(1);
      edited_.push_back(1);
    }
    for (size_t j = 0; j < roots_.size(); ++j)
      if (rest >= 0 && alive_[j] && roots_[j].parent == root && static_cast<int32_t>(j) != branch &&
        static_cast<int32_t>(j) != rest && position(roots_[j].points.front()) > junction)
        roots_[j].parent = rest;
    moveChildren(branch, root);
    roots_[root].points = std::move(joined);
    alive_[branch] = 0;
    edited_[root] = 1;
  }

  // `distal` continues `proximal` from its tip, from whichever end of its own points is nearer.
  void joinPieces(int32_t proximal, int32_t distal)
  {
    const HierarchyRoot& d = roots_[distal];
    std::vector<int32_t> own(d.points.begin() + (d.points.size() > 1 ? 1 : 0), d.points.end());
    const Point3& tip = tipOf(proximal);
    if (distance(s_.points[own.back()], tip) < distance(s_.points[own.front()], tip))
      std::reverse(own.begin(), own.end());
    auto& points = roots_[proximal].points;
    points.insert(points.end(), own.begin(), own.end());
    moveChildren(distal, proximal);
    alive_[distal] = 0;
    edited_[proximal] = 1;
  }

  // The live roots, stems first, with levels from the parents, per-point
  // ownership and the hierarchy's ids.
  void finish(const HierarchyResult& h, EditsResult& out) const
  {
    std::vector<int32_t> order;
    for (int pass = 0; pass < 2; ++pass)
      for (size_t k = 0; k < roots_.size(); ++k)
        if (alive_[k] && ((isBase(static_cast<int32_t>(k)) && roots_[k].level == 0) == (pass == 0)))
          order.push_back(static_cast<int32_t>(k));
    std::vector<int32_t> newIndex(roots_.size(), -1);
    for (size_t i = 0; i < order.size(); ++i)
      newIndex[order[i]] = static_cast<int32_t>(i);

    HierarchyResult& r = out.hierarchy;
    r = h;
    r.roots.clear();
    r.stems = 0;
    std::vector<uint8_t> edited;
    for (int32_t k : order)
    {
      HierarchyRoot root = roots_[k];
      root.id = newIndex[k];
      root.parent = root.parent >= 0 ? newIndex[root.parent] : -1;
      if (root.parent < 0 && root.level == 0)
        ++r.stems;
      r.roots.push_back(std::move(root));
      edited.push_back(edited_[k]);
    }
    r.levels = 0; // the levels are relevel()'s
    for (const HierarchyRoot& root : r.roots)
      r.levels = std::max(r.levels, root.level);
    r.level.assign(s_.points.size(), -1);
    r.rootId.assign(s_.points.size(), -1);
    r.stemRegion.clear();
    for (size_t part = 0; part < h.stemRegion.size(); ++part)
    {
      const int32_t owner = regionOwner_[part] >= 0 ? newIndex[regionOwner_[part]] : -1;
      if (owner < 0)
        continue; // its stem is gone (cannot happen: stems are never deleted)
      r.stemRegion.push_back(h.stemRegion[part]);
      for (int32_t q : h.stemRegion[part])
      {
        r.level[q] = 0;
        r.rootId[q] = owner;
      }
    }
    for (const HierarchyRoot& root : r.roots)
      for (size_t i = root.parent < 0 ? 0 : 1; i < root.points.size(); ++i)
      {
        r.level[root.points[i]] = root.level;
        r.rootId[root.points[i]] = root.id;
      }
    const std::vector<int32_t> newId = renumberRoots(s_, r);
    out.edited.assign(r.roots.size(), 0);
    for (size_t k = 0; k < edited.size(); ++k)
      out.edited[newId[k]] = edited[k];
  }

  // Levels from the parents (a root without parent keeps its own), after every edit.
  void relevel()
  {
    std::vector<uint8_t> done(roots_.size(), 0);
    std::vector<int32_t> chain;
    for (size_t k = 0; k < roots_.size(); ++k)
    {
      chain.clear();
      for (auto j = static_cast<int32_t>(k); j >= 0 && !done[j] && chain.size() <= roots_.size();
           j = roots_[j].parent)
        chain.push_back(j);
      for (auto it = chain.rbegin(); it != chain.rend(); ++it)
      {
        HierarchyRoot& r = roots_[*it];
        if (r.parent >= 0)
          r.level = roots_[r.parent].level + 1;
        done[*it] = 1;
      }
    }
  }

  const HierarchyRoot& root(int32_t k) const { return roots_[k]; }
  int32_t size() const { return static_cast<int32_t>(roots_.size()); }
  bool alive(int32_t k) const { return alive_[k] != 0; }

private:
  const RootSkeleton& s_;
  std::vector<HierarchyRoot> roots_;
  std::vector<uint8_t> alive_, edited_;
  std::vector<int32_t> regionOwner_;
};

} // namespace editing
} // namespace toporoot
