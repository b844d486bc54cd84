// The branching hierarchy of a cycle-free root skeleton (thesis 3.4.3,
// Fig. 3.6): stem region at level 0, then a bottom-up association of every
// parent branch with its deepest child and a top-down level assignment.
#pragma once

#include "RootContinuation.h"
#include "RootSkeleton.h"
#include "StemDetection.h"

#include <cstdint>
#include <string>
#include <vector>

namespace toporoot
{

struct HierarchyParameters
{
  StemParameters stem;
  /// Taproot systems (dicots): no stem; the primary root, continued from the
  /// top (the end nearest the thickest point) as any root is continued, is
  /// level 1 and its laterals level 2, 3, ... as for maize (the level
  /// numbers keep their meaning: 1 main root, 2 first-order lateral).
  bool taproot = false;
  /// The stem paths, each from its top to its bottom, when already found
  /// (by cycle breaking, on the skeleton before its cycles were broken);
  /// empty: detected here.
  std::vector<std::vector<int32_t>> stemPaths;
  /// The direction of growth (need not be unit), or all zero: taken from the
  /// stem path, from its free end towards the root mass (in taproot mode
  /// along the primary root, from the top to its tip).
  Point3 growth{ 0, 0, 0 };
  /// Which child continues a root at a junction.
  ContinuationParameters continuation;
};

struct HierarchyRoot
{
  int32_t id = -1;
  int32_t parent = -1; // -1 for stems (and the primary root in taproot mode)
  int32_t level = 0;
  std::vector<int32_t> points; // from its base (on the parent) to its tip
};

struct HierarchyResult
{
  std::vector<int32_t> level;  // per point: 0 stem region, 1 nodal, 2 first-order lateral, ...; -1 on no polyline
  std::vector<int32_t> rootId; // per point: the root it belongs to (a base point belongs to the parent)
  /// Stems first (ids 0 .. stems - 1, their stem paths, top to bottom), then
  /// the other roots in order of level, then of base position along the parent.
  std::vector<HierarchyRoot> roots;
  int32_t stems = 0;
  /// Parts of the stem region off the stem path, as polylines (level 0).
  std::vector<std::vector<int32_t>> stemRegion;
  Point3 growth{ 0, 0, 1 }; // unit
  bool growthFromSkeleton = true;
  int32_t levels = 0; // highest level
  /// The thickness threshold the stem path was found at, and how many times
  /// it was raised above roots the path ran into (StemResult; 0 when the
  /// paths were given).
  double stemThreshold = 0;
  int stemThresholdRaised = 0;
};

/// The name of a level, the same in every table, legend and file: "stem" (0),
/// "nodal" (1: nodal roots, or a taproot's primary root), "lateral 1" (2:
/// first-order laterals), "lateral 2" (3), ...; "unassigned" below 0.
std::string levelName(int32_t level);

/// Gives the roots ids in the hierarchy's order: stems (ids 0 .. stems - 1)
/// first, then by level, by the parent's new id, and by the base's position
/// along the growth direction; parents and the per-point rootId follow.
/// Every root's parent must be a root of `r` (or -1). Returns the new id of
/// each root by its old position.
std::vector<int32_t> renumberRoots(const RootSkeleton& s, HierarchyResult& r);

/// Throws std::invalid_argument when `tree` is not a tree (one component, no
/// cycle: break cycles first) or has no stem (outside taproot mode).
HierarchyResult computeHierarchy(const RootSkeleton& tree, const HierarchyParameters& p);

} // namespace toporoot
