// Corrections by hand to a root hierarchy: mark a root nodal or lateral,
// attach it to another root, delete a spurious root, or join two pieces into
// one root. Roots are named by their tips (with a tolerance), not by ids, so
// that an edit made on one analysis applies again to a re-analysis of the
// same sample, where ids may have moved.
#pragma once

#include "RootHierarchy.h"

#include <cstdint>
#include <string>
#include <vector>

namespace toporoot
{

enum class EditAction
{
  MarkNodal,   // the root becomes a nodal root of the nearest stem
  MarkLateral, // a nodal root becomes a lateral of the nearest other root
  Attach,      // the root leaves its parent for another root
  Delete,      // the root and the laterals on it go
  Join,        // two pieces become one root
};

/// "mark_nodal", "mark_lateral", "attach", "delete", "join": the names of
/// the edits file.
std::string editActionName(EditAction action);
/// The action of a name; throws std::invalid_argument for any other name.
EditAction editActionFromName(const std::string& name);

struct HierarchyEdit
{
  EditAction action = EditAction::MarkNodal;
  Point3 tip{ 0, 0, 0 };   // the root edited, by its tip
  Point3 other{ 0, 0, 0 }; // Attach: the new parent's tip; Join: the other piece's tip
};

struct EditOutcome
{
  bool applied = false;
  std::string message; // what was done, or why the edit no longer applies
};

struct EditsResult
{
  HierarchyResult hierarchy;
  std::vector<EditOutcome> outcomes; // one per edit, in order
  std::vector<uint8_t> edited;       // per root of `hierarchy`: changed by an edit
  int applied = 0;
  double tolerance = 0; // the tolerance used, in world units
};

/// Applies `edits` in order, each to the result of those before it, and
/// recomputes levels (a stem 0, a root one more than its parent) and ids.
/// A root is the one whose tip (its last point) is nearest the edit's point
/// and within `tolerance` world units (0 or less: twice medianEdgeLength,
/// the skeleton's point spacing, about a voxel).
///
/// A root given a new parent (MarkNodal, MarkLateral, Attach) leaves its old
/// base point to the old parent and starts at the new parent's point nearest
/// its first own point, so a root still starts on its parent and its length
/// counts the way from it. Join: when one piece branches off the other, the
/// branch continues the root at the junction and the rest of it becomes a
/// lateral there (the fix for a junction continued the wrong way); otherwise
/// the piece nearer the stem (the lower level; else the one whose tip is
/// nearer the other) is continued by the other from its tip. Delete removes
/// the root's laterals with it.
///
/// An edit that cannot apply changes nothing and says why in its outcome:
/// no root's tip within the tolerance, or two (ambiguous), a stem (or a
/// taproot's primary root) to delete, move or join (joins would reshape the
/// stem path that whorls and the soil are measured along), no stem for a
/// nodal root (taproot mode), a parent that is the root's own lateral.
/// Throws std::invalid_argument for a hierarchy whose parents are not among
/// its roots or form a cycle.
EditsResult applyEdits(const RootSkeleton& s, const HierarchyResult& h, const std::vector<HierarchyEdit>& edits,
  double tolerance = 0);

} // namespace toporoot
