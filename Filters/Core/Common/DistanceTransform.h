// Exact Euclidean distance transform (Felzenszwalb & Huttenlocher's separable
// lower envelope of parabolas), with anisotropic spacing.
#pragma once

#include "Grid.h"
#include "MaskedValues.h"

#include <cstdint>
#include <vector>

namespace toporoot
{

/// For every voxel, the squared world distance to the nearest voxel whose
/// membership (mask nonzero) equals `target`; 0 on such voxels. With
/// `outsideIsTarget`, everything beyond the grid counts as a target voxel
/// (use it for "distance to the background" when the border is background).
/// Voxels with no target anywhere get +infinity.
std::vector<float> squaredDistanceTransform(const uint8_t* mask, const GridDims& dims,
  const double spacing[3], bool target, bool outsideIsTarget);

/// The squared world distance from each voxel of the mask to the nearest
/// voxel outside it (beyond the grid too when `outsideIsBackground`), stored
/// for the mask's voxels only: the same numbers as
/// squaredDistanceTransform(mask, dims, spacing, false, outsideIsBackground)
/// there, at a quarter of a byte per grid voxel plus 4 per mask voxel.
MaskedValues squaredDistanceInside(
  const uint8_t* mask, const GridDims& dims, const double spacing[3], bool outsideIsBackground);

} // namespace toporoot
