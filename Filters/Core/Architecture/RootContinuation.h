// Which child branch continues its parent's root at each junction of a
// root tree (thesis 3.4.3, first stage of the hierarchy labelling).
#pragma once

#include "RootSkeleton.h"

#include <cstdint>
#include <vector>

namespace toporoot
{

/// A branch of the tree hanging off the base set (stem region or primary
/// root): from its first point (on the base set or a junction) to its last
/// (a junction or a tip).
struct TreeBranch
{
  std::vector<int32_t> points;
  int parent = -1; // branch index, or -1 when it starts on the base set
  std::vector<int> children;
  double length = 0;
  /// For a branch starting on the base set: the points before its first
  /// one, nearest first (a nodal root's way in from the stem path through
  /// the stem region), so that a root whose first branch is short still has
  /// a direction to continue.
  std::vector<int32_t> leadIn;
};

enum class ContinuationRule
{
  /// The child that best continues the root's direction and thickness:
  /// least turning angle plus radius change (see chooseContinuations).
  Geometry,
  /// The thesis' rule (Fig. 3.6): the child of greatest depth (most
  /// junctions below it), ties by the farthest reach.
  Reach,
};

struct ContinuationParameters
{
  ContinuationRule rule = ContinuationRule::Geometry;
  /// Weight of the thinning max(0, ln(r_root / r_child)) (radii padded by
  /// half a point spacing) against the turning cost 1 - cos(angle) (0
  /// straight on, 1 at a right angle, 2 doubling back). 1: halving the
  /// radius weighs like turning 72 degrees.
  double radiusWeight = 1.0;
  /// Weight of how much less far a child reaches than the farthest-reaching
  /// one, ln((l_max + 4 s) / (l + 4 s)) for reaches l along the longest way
  /// below each (s the point spacing): the thesis' preference for long roots
  /// high in the hierarchy, as a soft term. It keeps a root that wiggles on
  /// course where a short side branch happens to run straighter, while a
  /// lateral that reaches beyond its parent's tip still turns and thins too
  /// much to win (a lateral three times as long as what is left of the parent
  /// weighs 0.3 ln 3 = 0.33 against a turn of 60-90 degrees and the thinning).
  double reachWeight = 0.3;
  /// Children whose costs differ by less than this are tied; ties go to the
  /// one reaching farthest (the longest path below it), then the first.
  double tieTolerance = 0.02;
};

/// For each branch (listed parents before children), the child that
/// continues its root, or -1 when it has none.
///
/// Geometry rule, decided from the stem outwards: at the junction J that ends
/// branch b, the root arriving there is the chain of branches already
/// continued into b. Its direction and radius are measured on the last
/// stretch of that chain before J (running back into its lead-in where the
/// chain is shorter), each child's on its first stretch after J (a child
/// that ends before its stretch does is replaced by its own children: the
/// voxel graph splits one branching into junctions a voxel or two apart;
/// a dead end is measured as far as it goes): both stretches start outside
/// J's ball (radius r(J): inside it the skeleton measures the parent, not
/// the child) and are 2 r(J) + 4 point spacings long; the direction is the
/// chord of the stretch, the radius its median. The child of least cost
/// 1 - cos(turn) + radiusWeight x thinning + reachWeight x reach deficit
/// continues the root. A tree's
/// junctions are independent, so the choice is also the one that minimises
/// the sum of the costs over the whole tree: the global consistency the
/// thesis (ch. 5) asks for, decided exactly.
std::vector<int> chooseContinuations(
  const RootSkeleton& s, const std::vector<TreeBranch>& branches, const ContinuationParameters& p);

} // namespace toporoot
