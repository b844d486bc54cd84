#include "HierarchyEdits.h"

#include "EditableHierarchy.h"

#include "SkeletonStretch.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>

namespace toporoot
{

std::string editActionName(EditAction action)
{
  switch (action)
  {
    case EditAction::MarkNodal:
      return "mark_nodal";
    case EditAction::MarkLateral:
      return "mark_lateral";
    case EditAction::Attach:
      return "attach";
    case EditAction::Delete:
      return "delete";
    case EditAction::Join:
      return "join";
  }
  return "unknown";
}

EditAction editActionFromName(const std::string& name)
{
  for (EditAction a :
    { EditAction::MarkNodal, EditAction::MarkLateral, EditAction::Attach, EditAction::Delete, EditAction::Join })
    if (editActionName(a) == name)
      return a;
  throw std::invalid_argument("'" + name +
    "' is not an edit; the edits are mark_nodal, mark_lateral, attach, delete and join");
}

namespace
{
using editing::EditableHierarchy;
using editing::numberText;
using editing::pointText;

EditOutcome refused(const std::string& why)
{
  return { false, why };
}

EditOutcome applyOne(EditableHierarchy& work, const HierarchyEdit& edit, double tolerance)
{
  std::string why;
  const int32_t k = work.rootAt(edit.tip, tolerance, why);
  if (k < 0)
    return refused(why);
  const std::string who = work.describe(k);
  const bool base = work.isBase(k);
  const char* baseName = work.root(k).level == 0 ? "a stem" : "the primary root";
  switch (edit.action)
  {
    case EditAction::MarkNodal:
    {
      if (base)
        return refused(who + " is " + baseName + ", not a root to mark nodal");
      if (work.root(k).level == 1)
        return { true, who + " was nodal already" };
      const Point3& own = work.pointOf(work.firstOwnPoint(k));
      const int32_t stem =
        work.nearestRoot(own, [&](int32_t j) { return work.isBase(j) && work.root(j).level == 0; });
      if (stem < 0)
        return refused("there is no stem (a taproot system) for " + who + " to be a nodal root of");
      work.reattach(k, stem);
      return { true, who + " is now a nodal root" };
    }
    case EditAction::MarkLateral:
    {
      if (base)
        return refused(who + " is " + baseName + ", not a root to mark lateral");
      if (work.root(k).level >= 2)
        return { true, who + " was a lateral already" };
      const int32_t parent = work.nearestRoot(work.pointOf(work.firstOwnPoint(k)),
        [&](int32_t j) { return !work.isBase(j) && !work.isWithin(j, k); });
      if (parent < 0)
        return refused("there is no other root for " + who + " to be a lateral of");
      work.reattach(k, parent);
      return { true, who + " is now a lateral of " + work.describe(parent) };
    }
    case EditAction::Attach:
    {
      if (base)
        return refused(who + " is " + baseName + " and cannot be attached to another root");
      const int32_t parent = work.rootAt(edit.other, tolerance, why);
      if (parent < 0)
        return refused("the new parent of " + who + ": " + why);
      if (work.isWithin(parent, k))
        return refused(work.describe(parent) + " is " + who + " or one of its laterals, so cannot be its parent");
      if (work.root(k).parent == parent)
        return { true, who + " was on " + work.describe(parent) + " already" };
      work.reattach(k, parent);
      return { true, who + " is now attached to " + work.describe(parent) };
    }
    case EditAction::Delete:
    {
      if (base)
        return refused(who + " is " + baseName + " and cannot be deleted");
      const int32_t removed = work.removeWithin(k);
      return { true, who + " was deleted" +
          (removed > 1 ? " with the " + std::to_string(removed - 1) + " laterals on it" : std::string()) };
    }
    case EditAction::Join:
    {
      const int32_t other = work.rootAt(edit.other, tolerance, why);
      if (other < 0)
        return refused("the piece to join to " + who + ": " + why);
      if (other == k)
        return refused("both pieces of the join are " + who);
      const std::string whom = work.describe(other);
      // A stem (or a taproot's primary root) is what the hierarchy, the
      // whorls and the soil plane are measured along: joins do not move it.
      if (base || work.isBase(other))
        return refused((base ? who : whom) + " is " + (base ? baseName : (work.root(other).level == 0
          ? "a stem" : "the primary root")) + ", which a join would reshape; change the stem parameters instead");
      if (work.root(other).parent == k)
        work.joinBranch(k, other);
      else if (work.root(k).parent == other)
        work.joinBranch(other, k);
      else
      {
        // The piece nearer the stem is continued by the other.
        int32_t proximal = k, distal = other;
        const int32_t lk = work.root(k).level, lo = work.root(other).level;
        // Of two pieces on one level, the one whose tip is nearer an end of the other.
        const auto gap = [&](int32_t from, int32_t to) {
          const Point3& tip = work.tipOf(from);
          return std::min(distance(tip, work.pointOf(work.firstOwnPoint(to))), distance(tip, work.tipOf(to)));
        };
        if (lo < lk || (lo == lk && gap(other, k) < gap(k, other)))
          std::swap(proximal, distal);
        work.joinPieces(proximal, distal);
      }
      return { true, who + " and " + whom + " are now one root" };
    }
  }
  return refused("unknown edit");
}
} // namespace

EditsResult applyEdits(
  const RootSkeleton& s, const HierarchyResult& h, const std::vector<HierarchyEdit>& edits, double tolerance)
{
  EditsResult result;
  result.tolerance = tolerance > 0 ? tolerance : 2 * medianEdgeLength(s);
  if (!(result.tolerance > 0))
    result.tolerance = 1e-9;
  EditableHierarchy work(s, h);
  for (const HierarchyEdit& edit : edits)
  {
    EditOutcome outcome = applyOne(work, edit, result.tolerance);
    work.relevel();
    outcome.message = editActionName(edit.action) + ": " + outcome.message;
    result.applied += outcome.applied ? 1 : 0;
    result.outcomes.push_back(std::move(outcome));
  }
  work.relevel(); // also when there were no edits: levels follow the parents
  work.finish(h, result);
  return result;
}

} // namespace toporoot
