// Filling the hollow interior of thick roots (thesis 3.4.1).
#pragma once

#include "Grid.h"
#include "ScalarField.h"
#include "Progress.h"

#include <cstdint>
#include <vector>

namespace toporoot
{

struct HollowFillResult
{
  std::vector<int64_t> voxels; // voxels to raise to S, in increasing index
  int64_t voids = 0;           // cavities of {I >= N} that were filled
};

/// The stem of a root is often a shell at threshold S whose hollow inside is
/// closed off at the lower threshold N. {I >= N} is eroded towards {I >= S} by
/// removing simple voxels not in {I >= S}, lowest intensity first (its
/// topology, hence its cavities, are kept); the voxels of the cavities of the
/// result, and the eroded-onto voxels outside {I >= S} that are 26-adjacent to
/// them (the lids that close them), are returned: raising them to S fills the
/// hollows. Throws std::invalid_argument unless N <= S.
HollowFillResult findHollowFill(ScalarField intensity, const GridDims& dims,
  double neighbourhoodThreshold, double shapeThreshold, Connectivity connectivity,
  const ProgressRange& progress);

} // namespace toporoot
