// Tips of the curve skeleton brought out to where the shape ends.
#pragma once

#include "Grid.h"
#include "MaskedValues.h"
#include "SkeletonGraph.h"

#include <cstdint>

namespace toporoot
{
namespace skeleton
{

/// Thinning can leave a root's end short of where the shape ends: one-by-one
/// deletion ate a root two voxels thick along its axis (all its voxels one
/// voxel from the background; measured on a maize phantom: nodal root tips
/// 0.3-0.8 cm short at 0.04 cm voxels, 8 to 20 voxels, which also made
/// short laterals look like spurs to the pruning), and the directional
/// passes that replaced it still leave a tip a few voxels short and stop a
/// radius short of a flat cut, as a medial axis does. So, before the
/// pruning, each end node is moved out along its branch's direction (its
/// chord over the last 3 voxels, or over a radius r for a root thicker than
/// 2.5 voxels; r the largest radius there) to where the shape ends: the
/// farthest shape voxel reached from the end voxel through shape voxels no
/// deeper than 1.2 r + h (the root's own tube, not a thicker root it points
/// into) within a cylinder of radius max(1.5 r, r + h) around that line, at
/// most 40 voxels ahead, less r (a tube's centreline ends a radius inside
/// its rounded tip). A thick root's end may be a cut (the stem of an
/// excavated crown): there the symmetric thinning stops a radius short of
/// the face, as a medial axis does, and the end goes to the face, at most
/// r + 3 voxels ahead. The shape's width 1.5 voxels below its farthest
/// point tells a cut (as wide as the root) from a rounded end (sqrt(3 r h)):
/// a thick end at least half way to a cut's width goes out in proportion, a
/// rounder one stays. Ends reaching out less than a voxel stay. The end's
/// old position becomes a sample of the branch, with samples every voxel
/// out to the new one (radius r). `shape` holds the shape's voxels (the
/// distance map built on it). Returns the number of ends moved.
int64_t extendTips(SkeletonGraph& g, const MaskedValues& shape, const GridDims& dims, const double spacing[3],
  const double origin[3]);

} // namespace skeleton
} // namespace toporoot
