#include "HollowStemFill.h"

#include "ConnectedComponents.h"
#include "TopologyPreservingFront.h"
#include "VoxelBits.h"

#include <stdexcept>
#include <string>

namespace toporoot
{

HollowFillResult findHollowFill(ScalarField intensity, const GridDims& d,
  double neighbourhoodThreshold, double shapeThreshold, Connectivity connectivity,
  const ProgressRange& progress)
{
  if (!(neighbourhoodThreshold <= shapeThreshold))
    throw std::invalid_argument("hollow filling needs N <= S (got N = " +
      std::to_string(neighbourhoodThreshold) + ", S = " + std::to_string(shapeThreshold) + ")");
  const size_t n = static_cast<size_t>(d.voxelCount());
  std::vector<uint8_t> low(n);
  // Compared as float, like every value the algorithms read (ScalarField).
  intensity.visit([&](const auto* values) {
    for (size_t i = 0; i < n; ++i)
      low[i] = static_cast<float>(values[i]) >= neighbourhoodThreshold;
  });
  // Only voxels below S erode (read off the scan: no mask of its own).
  propagateFront(low, FrontRegion::below(intensity, shapeThreshold), intensity, d, connectivity,
    FrontDirection::Shrink, progress.sub(0.0, 0.8));

  // Cavities: background components (dual connectivity) away from the border.
  const ConnectedComponents background(
    low.data(), d, false, dualConnectivity(connectivity), true);
  progress.update(0.9);
  HollowFillResult r;
  r.voids = background.count() - 1;
  if (r.voids == 0)
    return r;
  // Voxels of the cavities (labels > 0: label 0 is the background reaching
  // the border), a bit each rather than a full-grid label image.
  VoxelBits cavity(static_cast<int64_t>(n));
  background.forEachRun([&](int64_t first, int64_t last, int32_t label) {
    if (label > 0)
      for (int64_t i = first; i <= last; ++i)
        cavity.set(i, true);
  });
  for (int64_t z = 0; z < d.nz; ++z)
    for (int64_t y = 0; y < d.ny; ++y)
      for (int64_t x = 0; x < d.nx; ++x)
      {
        const int64_t i = d.index(x, y, z);
        if (cavity.test(i))
        {
          r.voxels.push_back(i);
          continue;
        }
        if (!low[i] || intensity[i] >= shapeThreshold)
          continue;
        bool lid = false;
        d.forEachNeighbour26(x, y, z, [&](int64_t j) { lid = lid || cavity.test(j); });
        if (lid)
          r.voxels.push_back(i);
      }
  progress.update(1.0);
  return r;
}

} // namespace toporoot
