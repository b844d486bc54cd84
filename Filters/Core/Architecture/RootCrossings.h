// Where two roots cross, one passes over the other (cycle breaking, before
// the minimum spanning tree of thesis 3.4.2).
//
// Two roots that cross in the image fuse there: the skeleton gets a junction
// (or two, a voxel or so apart) with four arms in two straight pairs, and a
// cycle through both roots. Every arm of such a junction has a straight
// partner, so the spanning tree's angle weights keep all four and break the
// cycle elsewhere, often where one of the roots leaves the stem: the root
// then hangs from the other and takes its level. No single detachment keeps
// both roots whole; letting one pair of arms pass over the junction does.
#pragma once

#include "RootSkeleton.h"

#include <cstdint>
#include <vector>

namespace toporoot
{

struct CrossingParameters
{
  /// A pair of arms is straight when it turns by at most this much (degrees).
  double maximumTurn = 35;
  /// and when the thicker arm's radius is at most this many times the thinner's.
  double maximumRadiusRatio = 2.0;
  /// Two roots that run side by side fuse over a stretch: a branch between
  /// two junctions where two arms merge into it (leaving within
  /// maximumSpread degrees of each other), at most fusedLength times the
  /// junctions' radius long, joins them into one crossing.
  double maximumSpread = 50;
  double fusedLength = 12;
};

struct CrossingResult
{
  /// The branches of the allowed points, as polylines; an arm passing over
  /// a crossing ends at a copy of a junction point of it, appended to the
  /// points, which both arms of its pair share.
  RootSkeleton skeleton;
  std::vector<int32_t> sourcePoint; // per point: the input point it is (or copies)
  int64_t crossings = 0;
};

/// Finds the crossings among the points with `allowed` nonzero and lets one
/// pair pass over each: a junction cluster (junctions joined by branches no
/// longer than their radii, or by a fused stretch) with exactly four arms
/// that pair up into two
/// straight pairs (each measured on a stretch outside the cluster's ball:
/// SkeletonStretch.h), of alike radii within each pair, none of its points
/// `fixed` (the stem region). The thinner pair passes over, on copies of the
/// cluster's points between its two arms (one shared copy where the arms
/// meet within the junctions' radii); branches inside the cluster left with
/// a free end are dropped. A crossing is passed over
/// only when that keeps the allowed points connected (two laterals leaving
/// a root at one point, on opposite sides, are no crossing).
CrossingResult passOverCrossings(const RootSkeleton& s, const std::vector<uint8_t>& allowed,
  const std::vector<uint8_t>& fixed, const CrossingParameters& p);

} // namespace toporoot
