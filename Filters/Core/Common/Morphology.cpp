#include "Morphology.h"

#include "DistanceTransform.h"

namespace toporoot
{

std::vector<uint8_t> erodeBall(const uint8_t* shape, const GridDims& dims, const double spacing[3], double r)
{
  // In the erosion iff the nearest background voxel is farther than r.
  const std::vector<float> d2 = squaredDistanceTransform(shape, dims, spacing, false, true);
  std::vector<uint8_t> out(d2.size());
  const double r2 = r * r;
  for (size_t i = 0; i < d2.size(); ++i)
    out[i] = d2[i] > r2 ? 1 : 0;
  return out;
}

std::vector<uint8_t> dilateBall(const uint8_t* shape, const GridDims& dims, const double spacing[3], double r)
{
  const std::vector<float> d2 = squaredDistanceTransform(shape, dims, spacing, true, false);
  std::vector<uint8_t> out(d2.size());
  const double r2 = r * r;
  for (size_t i = 0; i < d2.size(); ++i)
    out[i] = d2[i] <= r2 ? 1 : 0;
  return out;
}

std::vector<uint8_t> openBall(const uint8_t* shape, const GridDims& dims, const double spacing[3], double r)
{
  const std::vector<uint8_t> eroded = erodeBall(shape, dims, spacing, r);
  return dilateBall(eroded.data(), dims, spacing, r);
}

std::vector<uint8_t> closeBall(const uint8_t* shape, const GridDims& dims, const double spacing[3], double r)
{
  const std::vector<uint8_t> dilated = dilateBall(shape, dims, spacing, r);
  return erodeBall(dilated.data(), dims, spacing, r);
}

} // namespace toporoot
