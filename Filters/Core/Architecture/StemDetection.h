// The stem of a root crown on its skeleton (thesis 3.4.2-3.4.3, after [14]):
// the stem path and the stem region around it.
#pragma once

#include "PointGraph.h"
#include "RootSkeleton.h"

#include <cstdint>
#include <vector>

namespace toporoot
{

struct StemParameters
{
  /// Thickness thresholds relative to the thickest skeleton point, R_max:
  /// a stem must reach upperFraction x R_max somewhere (that is where stems
  /// are), and the search for its path starts among the points at least
  /// lowerFraction x R_max thick. Defaults 0.2 and 0.9. Where the path found
  /// there runs on into thinner roots, the threshold rises above them and
  /// the stem ends where its radius profile drops (detectStems).
  double lowerFraction = 0.2;
  double upperFraction = 0.9;
  /// End the stem where its radius profile drops (the default), or keep the
  /// whole longest path through points at least lowerFraction x R_max thick
  /// (the thesis' [14], as the original tool does: it runs on into nodal
  /// roots of more than that radius).
  bool profileEnd = true;
  /// Stem region: skeleton points within regionFactor x r(q) of a point q of
  /// the stem path (thesis: 1.6, chosen so that every nodal root's junction
  /// falls inside), and connected to the path through such points.
  double regionFactor = 1.6;
  /// One stem per thick part (tillers, e.g. sorghum) instead of the thickest one only.
  bool multipleTillers = false;
};

struct StemResult
{
  /// Each stem path from its top (its end farther from the skeleton's
  /// centroid: the free end) to its bottom (towards the root mass).
  std::vector<std::vector<int32_t>> paths;
  std::vector<int32_t> stemOf; // per point: the stem whose region holds it, or -1
  double maxRadius = 0;
  /// The thickness threshold the first stem's path was found at, and how
  /// many times it was raised above roots the path ran into.
  double threshold = 0;
  int raised = 0;
};

/// Stems of the points with `allowed` nonzero (all when empty). In each thick
/// part (the component, among points at least t thick, of a point at least
/// upperFraction x R_max thick; the one of the thickest point unless
/// multipleTillers) the stem path is the longest geodesic: the shortest path
/// between the ends of a double sweep, a non-branching sequence of skeleton
/// edges, oriented from its free end (farther from the skeleton's centroid)
/// to the roots, through the thickest point (where the stem is: the longest
/// geodesic of the thick part may run between two nodal roots past the
/// stem's base). t starts at lowerFraction x R_max; where the path's log
/// radius is better told as a thick middle with thin ends (a change point;
/// a thin end at least two stem radii long, the middle at least 2.5 times
/// thicker) the path has run on into roots, and t rises just above them
/// (1.05 x the 90th percentile of their radii) until it does not.
/// The path found last ends where its profile drops; where a raised t cut
/// off a thinner free end (the shoot above a crown), the stem goes on from
/// its top through the first t's thick part outside its own tube (the
/// region where roots leave it), as far as that reaches. Throws std::invalid_argument when
/// no thick part stands out (over 90 % of the skeleton's length at least t
/// thick) or it is not elongated (a stem path shorter than 2 R_max), naming
/// taproot mode as the way out.
StemResult detectStems(const RootSkeleton& s, const PointGraph& g, const std::vector<uint8_t>& allowed,
  const StemParameters& p);

/// The stem regions of given stem paths (each from its top to its bottom):
/// the points within regionFactor x r(q) of a path point q, connected to the
/// path through such points.
StemResult stemsFromPaths(const RootSkeleton& s, const PointGraph& g, const std::vector<uint8_t>& allowed,
  std::vector<std::vector<int32_t>> paths, const StemParameters& p);

/// Where a path's radius profile drops towards its back (for the stem,
/// oriented top first: where it has run on into thinner roots): the best
/// split of the path's log radius into a thick middle and thin ends. An end
/// has run on into roots when it is at least twice the middle's median
/// radius long and the middle at least 2.5 times thicker than it (`runsOn`:
/// either end; `drop`: the back, the only one cut, since a free end may
/// narrow: the shoot above a crown). The stem
/// is [begin = 0, end]: `end` is the split (with a drop) or the path's end,
/// taken back to where the radius is still 0.8 of the middle's (a rounded
/// lower end's cap is not stem; without a drop, over at most 1.5 radii: a
/// longer narrowing is the stem's own).
struct RadiusChangePoint
{
  size_t begin = 0, end = 0;
  bool drop = false;    // the back ran on into roots: the stem ends at `end`
  bool runsOn = false;  // either end did (the threshold should rise above it)
  double innerLow = 0;  // 25th percentile of the middle's radii
  double outerHigh = 0; // 90th percentile of the radii of the ends that ran on
};
RadiusChangePoint radiusChangePoint(const RootSkeleton& s, const std::vector<int32_t>& path);

/// Whether the parameters are usable; throws std::invalid_argument otherwise.
void validateStemParameters(const StemParameters& p);

} // namespace toporoot
