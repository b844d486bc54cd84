#include "TopologyPreservingFront.h"

#include "SimplePoint.h"
#include "VoxelBits.h"

#include <queue>
#include <stdexcept>

namespace toporoot
{
namespace
{
struct Entry
{
  float key;
  int64_t index;
};

// Orders the queue so that top() is the voxel to try next.
struct GrowOrder // highest key first, then lowest index
{
  bool operator()(const Entry& a, const Entry& b) const
  {
    return a.key < b.key || (a.key == b.key && a.index > b.index);
  }
};
struct ShrinkOrder // lowest key first, then lowest index
{
  bool operator()(const Entry& a, const Entry& b) const
  {
    return a.key > b.key || (a.key == b.key && a.index > b.index);
  }
};

template <typename Order, typename Key>
FrontStatistics run(uint8_t* mask, const FrontRegion& region, const Key& key,
  const GridDims& d, Connectivity connectivity, bool grow, const ProgressRange& progress,
  const std::function<bool(int64_t)>& keep)
{
  FrontStatistics stats;
  const int64_t n = d.voxelCount();
  // A voxel can change when it is in the region and on the side of the mask
  // that the front moves into.
  // The side of the mask first: it is a byte read, and it rules out most voxels when shrinking.
  auto eligible = [&](int64_t i) { return (mask[i] != 0) != grow && region.contains(i); };
  // One bit per voxel (the front's only full-grid temporary besides the queue).
  VoxelBits queued(n);
  std::priority_queue<Entry, std::vector<Entry>, Order> queue;

  // Initial front: eligible voxels touching the other side (or the border,
  // which is background).
  for (int64_t z = 0; z < d.nz; ++z)
    for (int64_t y = 0; y < d.ny; ++y)
      for (int64_t x = 0; x < d.nx; ++x)
      {
        const int64_t i = d.index(x, y, z);
        if (!eligible(i))
          continue;
        bool touches = !grow && d.onBorder(x, y, z);
        d.forEachNeighbour26(x, y, z, [&](int64_t j) { touches = touches || ((mask[j] != 0) == grow); });
        if (touches)
        {
          queued.set(i, true);
          queue.push({ key[i], i });
        }
      }

  const int64_t initial = static_cast<int64_t>(queue.size()) + 1;
  int64_t pops = 0;
  while (!queue.empty())
  {
    const Entry e = queue.top();
    queue.pop();
    queued.set(e.index, false);
    if ((++pops & 0xffff) == 0)
      progress.update(std::min(0.99, static_cast<double>(pops) / (4.0 * initial)));
    if (!eligible(e.index))
      continue;
    const int64_t x = e.index % d.nx;
    const int64_t y = (e.index / d.nx) % d.ny;
    const int64_t z = e.index / (d.nx * d.ny);
    if (keep && keep(e.index))
      continue;
    ++stats.simpleTests;
    if (!isSimplePoint(neighbourhoodCode(mask, d, x, y, z), connectivity))
      continue;
    mask[e.index] = grow ? 1 : 0;
    ++stats.changed;
    d.forEachNeighbour26(x, y, z, [&](int64_t j) {
      if (!queued.test(j) && eligible(j))
      {
        queued.set(j, true);
        queue.push({ key[j], j });
      }
    });
  }
  progress.update(1.0);
  return stats;
}
template <typename Key>
FrontStatistics propagate(uint8_t* mask, const FrontRegion& region, const Key& key,
  const GridDims& dims, Connectivity connectivity, FrontDirection direction,
  const ProgressRange& progress, const std::function<bool(int64_t)>& keep)
{
  if (direction == FrontDirection::Grow)
    return run<GrowOrder>(mask, region, key, dims, connectivity, true, progress, keep);
  return run<ShrinkOrder>(mask, region, key, dims, connectivity, false, progress, keep);
}
// A mask of either container (std::vector, VoxelArray), checked to cover the grid.
template <typename Mask, typename Key>
FrontStatistics propagate(Mask& mask, const FrontRegion& region, const Key& key,
  const GridDims& dims, Connectivity connectivity, FrontDirection direction,
  const ProgressRange& progress, const std::function<bool(int64_t)>& keep)
{
  if (mask.size() != static_cast<size_t>(dims.voxelCount()))
    throw std::invalid_argument("propagateFront: the mask must cover the grid");
  return propagate(mask.data(), region, key, dims, connectivity, direction, progress, keep);
}
} // namespace

FrontStatistics propagateFront(std::vector<uint8_t>& mask, const FrontRegion& region, ScalarField key,
  const GridDims& dims, Connectivity connectivity, FrontDirection direction,
  const ProgressRange& progress, const std::function<bool(int64_t)>& keep)
{
  return propagate(mask, region, key, dims, connectivity, direction, progress, keep);
}

FrontStatistics propagateFront(VoxelArray<uint8_t>& mask, const FrontRegion& region, ScalarField key,
  const GridDims& dims, Connectivity connectivity, FrontDirection direction,
  const ProgressRange& progress, const std::function<bool(int64_t)>& keep)
{
  return propagate(mask, region, key, dims, connectivity, direction, progress, keep);
}

FrontStatistics propagateFront(std::vector<uint8_t>& mask, const FrontRegion& region,
  const MaskedValues& key, const GridDims& dims, Connectivity connectivity,
  FrontDirection direction, const ProgressRange& progress, const std::function<bool(int64_t)>& keep)
{
  return propagate(mask, region, key, dims, connectivity, direction, progress, keep);
}

} // namespace toporoot
