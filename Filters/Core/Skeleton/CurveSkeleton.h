// Curve skeleton with thickness of a binary shape (thesis 3.4.2, first half).
//
// Distance-ordered homotopic thinning: boundary voxels are deleted in order of
// increasing distance to the background, only when they are simple points and
// not curve end points, so what remains is a one-voxel-thin set of curves in
// the middle of the shape with exactly the shape's topology (for shapes
// without cavities; a cavity leaves a closed surface around it). The voxels
// become a graph of ends, junctions (clusters of adjacent junction voxels
// collapsed to one) and branches; ends are brought out to where the shape
// ends (thinning eats into thin tips); end branches that are short for the
// radius where they attach are pruned (never changing the topology), and
// branch points may be smoothed with ends and junctions fixed.
#pragma once

#include "Grid.h"
#include "MaskedValues.h"
#include "VoxelBits.h"
#include "ScalarField.h"
#include "Progress.h"

#include <array>
#include <cstdint>
#include <vector>

namespace toporoot
{

struct SkeletonParameters
{
  Connectivity connectivity = Connectivity::TwentySix;
  /// An end branch is pruned when it reaches less than pruneRatio times the
  /// radius R of its junction beyond the junction's ball (or less than
  /// minimumLength, or less than noiseVoxels voxels): reach = max over its points p of |p - junction| + r(p),
  /// protrusion = reach - R. A spur grown from a bump of the surface
  /// protrudes by about the bump height, a real branch by about its length.
  /// Default 0.75: the smallest ratio that left no spurious branch on tubes
  /// of radius 5 with random +-1 voxel bumps (20 tubes each of bump sizes 2
  /// and 3 voxels: 0.5 left 3 spurs, 0.75 none); it prunes side branches
  /// shorter than about 1.75 R - r_branch. Not for branches at least half as
  /// thick as the thickest point: the stem's own end below its lowest whorl
  /// (a phantom stem lost its last 0.7 cm to it).
  double pruneRatio = 0.75;
  double minimumLength = 0.0; // world units
  /// End branches protruding less than this many voxels (mean spacing) are
  /// pruned whatever the radius: segmentation noise makes one- and
  /// two-voxel hairs on the surface, which become spurs of about that
  /// protrusion. Default 3: on a noisy synthetic root (the demo, 51 roots) 0
  /// left 337 branches and +21 % length, 2 left 187 and +10 %, 3 left 107
  /// and +2.3 %.
  double noiseVoxels = 3.0;
  /// The smallest detail the scan resolves, in world units; 0 (the
  /// default) means the voxel size. A scan resampled finer than it was taken,
  /// or taken with voxels smaller than its scanner resolves, holds no detail
  /// below this: its surface noise is as coarse as this (noiseVoxels counts
  /// in units of max(voxel size, resolution)), and a radius below it is not
  /// measured, so the aspect rule takes max(radius, resolution). With the
  /// voxel size (or less) nothing changes: the skeleton's radii are at least
  /// a voxel. The crown at 4x per axis (resampled from 1x) keeps 772 roots
  /// by default against 414 at 1x; given the 1x voxel it keeps (see
  /// docs/benchmarks.md, Scale).
  double resolution = 0.0;
  /// End branches protruding less than this many times their own mean
  /// radius are pruned: a bump of a noisy surface is about as tall as it is
  /// wide, a root is many times longer than thick. Relative to the local
  /// radius, so it means the same at any voxel size. Branches at least half
  /// as thick as the thickest point of the skeleton (the stem's free end)
  /// are spared. Default 5 (measured on the accuracy protocol,
  /// Benchmarks/accuracy.py; docs/accuracy.md).
  double minimumAspectRatio = 5.0;
  /// Passes of (1, 2, 1)/4 smoothing of branch points (ends and junctions
  /// fixed). Voxel staircases make raw lengths 5-15 % too long; measured on
  /// tubes along (1, .4, .2), (1, 1, 0), (1, .7, .35) and a helix, the length
  /// error is +14/+5/+10/+10 % with 0 passes, +1.2/+3.3/+0.1/-0.6 % with 2
  /// (the default) and -3 % on the helix with 10 (smoothing shrinks curves).
  int smoothingIterations = 2;
};

enum class SkeletonPointType : uint8_t
{
  Branch = 0,   // inside a branch
  End = 1,      // a branch end of degree 1 (or an isolated point)
  Junction = 2, // where three or more branches meet (or a cycle's anchor)
};

struct Skeleton
{
  std::vector<std::array<double, 3>> points; // world coordinates
  std::vector<float> radius;                  // world units
  std::vector<SkeletonPointType> type;
  /// Point ids of each branch, from one node point to another; node points
  /// are shared by all the branches that meet there.
  std::vector<std::vector<int32_t>> branches;
  std::vector<double> branchLength;
  std::vector<int32_t> isolatedPoints; // components made of a single point

  int64_t junctions = 0, ends = 0, components = 0, cycles = 0;
  int64_t skeletonVoxels = 0, prunedBranches = 0;
  int64_t tipsExtended = 0; // ends brought out to where the shape ends (SkeletonTips.h)
  double totalLength = 0;
};

/// Thins `mask` (nonzero = shape) in place to one-voxel-thin curves.
/// `distance2` (squared distance to the background) orders the deletions.
void thinToCurves(std::vector<uint8_t>& mask, ScalarField distance2,
  const GridDims& dims, Connectivity connectivity, const ProgressRange& progress);
/// The same with the distances stored on the shape's voxels only.
void thinToCurves(std::vector<uint8_t>& mask, const MaskedValues& distance2,
  const GridDims& dims, Connectivity connectivity, const ProgressRange& progress);
/// The same on a bit mask (what the pipeline uses: an eighth of the bytes).
void thinToCurves(VoxelBits& mask, const MaskedValues& distance2,
  const GridDims& dims, Connectivity connectivity, const ProgressRange& progress);

/// The whole pipeline: distance transform, thinning, graph, pruning, smoothing.
/// Radius = distance from the voxel centre to the nearest background voxel
/// centre (the border counts as background).
/// Throws std::invalid_argument for an empty mask, Aborted on request.
/// `mask` is read, never written: the thinning works on a bit copy (an
/// eighth of a byte per voxel).
Skeleton computeCurveSkeleton(const uint8_t* mask, const GridDims& dims, const double spacing[3],
  const double origin[3], const SkeletonParameters& parameters, ProgressSink* progress);
/// The same, freeing `mask` when done.
Skeleton computeCurveSkeleton(std::vector<uint8_t>&& mask, const GridDims& dims,
  const double spacing[3], const double origin[3], const SkeletonParameters& parameters,
  ProgressSink* progress);

} // namespace toporoot
