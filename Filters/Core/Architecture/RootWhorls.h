// Whorls: the groups of nodal roots that leave the stem at one node (thesis
// 1.1, 3.6 and 5: "clustering the nodal roots branches along the stem path").
//
// Each nodal root is placed twice along its stem's path (arc length from the
// stem's top):
// - its node: the line of its first stem radius outside the stem region,
//   followed back to the stem's axis, where the root starts in the plant.
//   Roots of one node leave it at different angles, and so at different
//   heights on the stem's surface (up to 0.7 stem radii apart on the
//   protocol's crowns, more than the 0.6 between whorls); their nodes agree
//   to 0.1 stem radii. Whorls are clustered on nodes.
// - its emergence: where it leaves the stem's surface (RootTraitRow::base),
//   projected on the path. That is what one sees on a crown, and what a
//   whorl's height reports (the mean of its roots').
// Whorls are the modes of the nodes' density along the path (a Gaussian
// kernel of `bandwidthFactor` stem radii), two modes one whorl unless the
// valley between them falls below `valleyRatio` of the lower peak. Whorls
// need not be evenly spaced, and a whorl may hold one root. (Single linkage
// on gaps merged whorls through the one or two outlying nodes of a wide
// whorl: on a protocol crown the nodes of one whorl spread over 0.5 stem
// radii, 0.6 from the next.)
#pragma once

#include "RootHierarchy.h"
#include "RootSkeleton.h"
#include "RootTraits.h"

#include <cstdint>
#include <limits>
#include <vector>

namespace toporoot
{

/// How the nodes along a stem are grouped into whorls.
enum class WhorlClustering
{
  /// Modes of the nodes' density, a kernel of bandwidthFactor stem radii.
  Modes,
  /// A Gaussian mixture of one shared width: the number of whorls and their
  /// spread from the nodes (BIC), no width given.
  Mixture,
};

struct WhorlParameters
{
  WhorlClustering clustering = WhorlClustering::Modes;
  /// Modes: the kernel's width, in stem radii (the stem path's median radius).
  double bandwidthFactor = 0.1;
  /// Modes: modes whose valley keeps this fraction of the lower peak are one whorl.
  double valleyRatio = 0.6;
  /// Mixture: the least spread of a whorl's nodes, in stem radii (and a skeleton step at least).
  double minimumSpreadFactor = 0.02;
};

struct Whorl
{
  int32_t number = 0; // 1 = the top whorl of its stem's, counted over all stems in order
  int32_t stem = 0;   // the stem's root id
  /// Mean of its roots' emergence points (on the stem's surface).
  Point3 centroid{ 0, 0, 0 };
  /// Mean emergence height along the stem path, from the stem's top.
  double height = 0;
  /// Mean node height (where its roots' lines reach the stem's axis), and
  /// the point of the stem path there: the whorl's place on the stem (what
  /// is above or below the soil).
  double nodeHeight = 0;
  Point3 node{ 0, 0, 0 };
  int32_t nodalRoots = 0;
  double meanEmergenceAngle = std::numeric_limits<double>::quiet_NaN();
  /// Height of the next whorl down the same stem minus this one's; NaN for a stem's last.
  double distanceToNext = std::numeric_limits<double>::quiet_NaN();
};

struct WhorlResult
{
  std::vector<Whorl> whorls; // by stem, then top to bottom
  /// Per root (in hierarchy order): its whorl's number, -1 for a root that
  /// is not nodal.
  std::vector<int32_t> whorlOf;
  /// Per root: emergence and node heights along its stem (NaN when not nodal).
  std::vector<double> emergenceHeight, nodeHeight;
};

/// Whorls of the nodal roots (level 1, parent a stem). `traits` are those of
/// computeRootTraits on the same hierarchy (their bases and emergence
/// angles). No stem (taproot mode), or a stem without radius: no whorls. Throws std::invalid_argument
/// when the traits do not belong to the hierarchy.
WhorlResult computeWhorls(const RootSkeleton& s, const HierarchyResult& h, const std::vector<RootTraitRow>& traits,
  const WhorlParameters& p = {});

/// The whorls of a given assignment (`whorlOf` per root: a whorl number
/// from 1 on, or -1), described as computeWhorls describes its own: for a
/// ground truth that knows its whorls. Whorls are renumbered top to bottom.
WhorlResult describeWhorls(const RootSkeleton& s, const HierarchyResult& h, const std::vector<RootTraitRow>& traits,
  const std::vector<int32_t>& whorlOf);

} // namespace toporoot
