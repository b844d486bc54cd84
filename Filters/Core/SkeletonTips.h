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

/// Distance-ordered thinning erodes a root two voxels thick from its tip:
/// all its voxels have the same distance to the background, and once the
/// tip voxel goes its neighbour along the axis is the next tip (measured on
/// a maize phantom: nodal root tips 0.3-0.8 cm short at 0.04 cm voxels, 8
/// to 20 voxels, which also made short laterals look like spurs to the
/// pruning). Each end node of a root at most 2.5 voxels thick (r: the
/// largest radius over its last 3 voxels) is moved out along its branch's
/// direction (its chord over those voxels) to where the shape ends: the
/// farthest shape voxel reached from the end voxel through shape voxels
/// within a cylinder of radius max(1.5 r, r + h) around that line, at most
/// 40 voxels ahead, less r (a tube's centreline ends a radius inside its
/// rounded tip). Ends reaching out less than a voxel stay. The end's
/// old position becomes a sample of the branch, with samples every voxel
/// out to the new one (radius r). `shape` holds the shape's voxels (the
/// distance map built on it). Returns the number of ends moved.
int64_t extendTips(SkeletonGraph& g, const MaskedValues& shape, const GridDims& dims, const double spacing[3],
  const double origin[3]);

/// A thick root's free end (the stem's cut top, a rounded end) makes the
/// skeleton run on into its cap, often curling: samples whose balls lie
/// inside the ball of a sample p before them, |q - p| + r(q) <= r(p) +
/// max(2h, 0.15 r(p)) (a rough surface and voxel-centre distances run
/// over), add length no centreline has (a tube's centreline ends where its
/// cap begins). Each end node goes back to the innermost such p at least 3
/// voxels thick (a thin root's cap is a voxel). Returns the ends moved.
int64_t trimCaps(SkeletonGraph& g, double voxelSize);

} // namespace skeleton
} // namespace toporoot
