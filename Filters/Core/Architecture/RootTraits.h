// Traits of a root hierarchy (thesis 3.4.4): per root, per hierarchy level
// and for the whole root system. World units and degrees.
#pragma once

#include "Grid.h"
#include "RootHierarchy.h"
#include "RootSkeleton.h"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace toporoot
{

struct TraitParameters
{
  /// The emergence and midpoint angles are measured at these fractions of the
  /// root's length (the tip angle at its tip), so they mean the same at any
  /// resolution and for roots of any length.
  double emergenceFraction = 0.1;
  double midpointFraction = 0.5;
};

/// One root, from its base (where it leaves its parent's surface: on its
/// polyline for a base on the parent's axis, the polyline's first point
/// otherwise) to its tip. Angles are between the growth direction and the
/// chord from the base to its point at emergenceFraction / midpointFraction
/// of the polyline from there / its tip: 0 = growing straight down (along the growth direction),
/// 90 = horizontal, 180 = straight up. The emergence point is at least two
/// parent radii and four point spacings from the base (the junction's region,
/// where a skeleton leaves its parent square to it). A stem's angles are NaN:
/// it has no parent, and the growth direction is its own axis.
struct RootTraitRow
{
  int32_t id = -1, parent = -1, level = 0;
  /// From where the root leaves its parent's surface to its tip: the
  /// polyline's length plus the distance, along the line of its first part,
  /// from its base back to the parent's surface (the parent's radius around
  /// its axis) - negative for a base on the parent's axis (a skeleton
  /// junction), positive for a nodal root starting at the edge of the stem
  /// region - so that a skeleton and an exact model measure the same root.
  double length = 0;
  /// The polyline's length from the base over the chord from base to tip (1 = straight).
  double tortuosity = 0;
  double radius = 0;     // mean over the root's own points (its base is on the parent), by length
  double emergenceAngle = 0, midpointAngle = 0, tipAngle = 0;
  int32_t children = 0;  // roots whose parent it is
  Point3 base{ 0, 0, 0 }, tip{ 0, 0, 0 };
};

/// A group of roots: "stem", each level by its name (levelName: "nodal",
/// "lateral 1", ...), "laterals" (levels >= 2), "all roots" (levels >= 1).
/// Averages are over the group's roots (NaN for an empty group, and for the
/// stem's angles, which have no meaning).
struct LevelTraitRow
{
  std::string group;
  int32_t level = -1; // the level, or -1 for "laterals" and "all roots"
  int64_t count = 0;
  double totalLength = 0, averageLength = 0, averageRadius = 0, averageTortuosity = 0;
  double averageEmergenceAngle = 0, averageMidpointAngle = 0, averageTipAngle = 0, averageChildren = 0;
};

struct GlobalTraits
{
  double stemLength = 0, stemRadius = 0; // summed over stems; mean radius along them
  double totalLength = 0;                // of all roots (levels >= 1)
  int64_t rootCount = 0;
  double averageLength = 0;
  double depth = 0;            // extent of the skeleton along the growth direction
  double width = 0;            // largest distance between two points across it
  double convexHullVolume = 0; // of the skeleton points
  /// Of the segmentation, when given; NaN (an empty cell) otherwise.
  double volume = std::numeric_limits<double>::quiet_NaN(), surfaceArea = std::numeric_limits<double>::quiet_NaN();
  Point3 growth{ 0, 0, 1 };
};

struct TraitsResult
{
  std::vector<RootTraitRow> roots; // in hierarchy order, stems included
  std::vector<LevelTraitRow> levels;
  GlobalTraits global;
};

/// The highest root level the traits take (std::invalid_argument beyond).
constexpr int32_t kMaxRootLevel = 1000;

TraitsResult computeRootTraits(const RootSkeleton& s, const HierarchyResult& h, const TraitParameters& p = {});

/// Volume (voxel count x voxel volume) and surface area of a binary
/// segmentation. The area counts the exposed voxel faces and multiplies by
/// 2/3: a staircase surface has on average 3/2 the area of the smooth surface
/// it digitises, averaged over orientations (measured on balls of radius 8,
/// 12 and 20 voxels: -2.0, -2.5 and +0.0 %; the volume -1.7, -1.2, -0.3 %).
void measureSegmentation(const uint8_t* mask, const GridDims& d, const double spacing[3], GlobalTraits& out);

} // namespace toporoot
