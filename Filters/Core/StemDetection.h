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
  /// are), and runs through points at least lowerFraction x R_max thick
  /// (that is how far it extends). Defaults 0.2 and 0.9.
  double lowerFraction = 0.2;
  double upperFraction = 0.9;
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
};

/// Stems of the points with `allowed` nonzero (all when empty). In each thick
/// part (the component, among points at least lowerFraction x R_max thick, of
/// a point at least upperFraction x R_max thick; the one of the thickest point
/// unless multipleTillers) the stem path is the longest geodesic: the
/// shortest path between the ends of a double sweep, a non-branching
/// sequence of skeleton edges. Throws std::invalid_argument when there is no
/// elongated thick part (a stem path shorter than 2 R_max), naming taproot
/// mode as the way out.
StemResult detectStems(const RootSkeleton& s, const PointGraph& g, const std::vector<uint8_t>& allowed,
  const StemParameters& p);

/// Whether the parameters are usable; throws std::invalid_argument otherwise.
void validateStemParameters(const StemParameters& p);

} // namespace toporoot
