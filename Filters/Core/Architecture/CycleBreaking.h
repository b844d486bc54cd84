// Cycle breaking on the skeleton by a minimum spanning tree (thesis 3.4.2,
// Fig. 3.5): the largest component, its junction-branch graph, arc weights
// w = w_angle + lambda w_dis (Eq. 3.2, 3.3), and detachment of the
// junction-branch pairs whose arcs the tree leaves out.
#pragma once

#include "RootCrossings.h"
#include "RootSkeleton.h"
#include "StemDetection.h"

#include <cstdint>
#include <vector>

namespace toporoot
{

struct CycleBreakingParameters
{
  /// Weight of the distance term. w_dis(j) = distance from junction j to the
  /// nearest stem-path point divided by the largest such distance over all
  /// junctions, so it runs from 0 at the stem to 1 at the farthest junction,
  /// and w_angle runs from 0 (another branch continues this one straight
  /// through j) to 2 (it doubles back). lambda = 1: detaching at the farthest
  /// junction weighs like a right-angle kink. 0 ignores the stem.
  double lambda = 1.0;
  StemParameters stem;
  /// No stem term (w_dis = 0) and no stem search: for taproot systems.
  bool taproot = false;
  /// Detaching makes new free ends, which the skeleton's pruning never saw:
  /// a detached branch hanging from a junction by its other end is removed
  /// when it is shorter than this many times its mean radius (a piece of a
  /// small loop, not a root; the skeleton's rule for bumps). 0 keeps them.
  double minimumAspectRatio = 5.0;
  /// Radii below this count as this in that rule (world units; 0: as
  /// measured): SkeletonParameters::resolution.
  double resolution = 0.0;
  /// Where two roots cross, one passes over the other (RootCrossings.h).
  bool passOverCrossings = true;
  CrossingParameters crossings;
};

struct CycleBreakingResult
{
  /// The tree: the input points (same ids; points of dropped components stay,
  /// on no polyline), then one copy per detached branch end; one polyline per
  /// branch of the kept component.
  RootSkeleton tree;
  std::vector<int32_t> sourcePoint; // per tree point: the input point it is (or copies)
  int64_t components = 0;           // of the input
  int64_t componentsDropped = 0;
  double lengthDropped = 0;         // world units
  double lengthKept = 0;
  int64_t cyclesBefore = 0;         // of the kept component
  int64_t junctions = 0, branches = 0;
  int64_t arcs = 0, arcsDetached = 0;
  int64_t detachedPiecesRemoved = 0; // short detached branches (minimumAspectRatio)
  int64_t crossingsPassedOver = 0;
  StemResult stem;                  // found on the kept component (empty in taproot mode)
};

/// Keeps the longest component, finds its stem (unless taproot), and breaks
/// every cycle: arcs (junction, branch end) in the minimum spanning tree of
/// the junction-branch graph stay, the others are detached (the branch end
/// gets a copy of the junction point), so no branch is broken in the middle.
/// Arcs along the stem path are never detached. The result is checked to be
/// a tree (one component, no cycle); throws std::logic_error otherwise, and
/// std::invalid_argument on bad input.
CycleBreakingResult breakCycles(const RootSkeleton& s, const CycleBreakingParameters& p);

} // namespace toporoot
