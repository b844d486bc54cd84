#include "SimplificationCandidates.h"

#include "ConnectedComponents.h"
#include "Morphology.h"
#include "Parallel.h"

#include <algorithm>
#include <stdexcept>

namespace toporoot
{
namespace
{
// Grids from 2^22 to 2^29 voxels make their two fronts side by side (an extra
// byte per voxel, at most 512 MB); larger ones one after the other, to keep
// the peak down, and smaller ones too (a thread would not pay).
constexpr int64_t kConcurrentFrontsFrom = int64_t(1) << 22;
constexpr int64_t kConcurrentFrontsTo = int64_t(1) << 29;

// The shape as a byte mask (nested shapes) or as bits (the simplification's:
// an eighth of the memory while the candidates are made).
struct ShapeBytes
{
  const std::vector<uint8_t>& mask;
  bool operator[](int64_t i) const { return this->mask[static_cast<size_t>(i)] != 0; }
  size_t size() const { return this->mask.size(); }
  FrontRegion inside() const { return FrontRegion(this->mask.data()); }
  FrontRegion outside() const { return FrontRegion::outside(this->mask.data()); }
};
struct ShapeBits
{
  const VoxelBits& bits;
  size_t voxels;
  bool operator[](int64_t i) const { return this->bits.test(i); }
  size_t size() const { return this->voxels; }
  FrontRegion inside() const { return FrontRegion::of(this->bits); }
  FrontRegion outside() const { return FrontRegion::outside(this->bits); }
};

// Voxels of the neighbourhood outside any component that holds shape voxels are dropped.
template <typename Mask, typename Shape>
void keepComponentsWithShape(
  Mask& neighbourhood, const Shape& shape, const GridDims& dims, Connectivity connectivity)
{
  const ConnectedComponents components(neighbourhood.data(), dims, true, connectivity);
  std::vector<uint8_t> useful(static_cast<size_t>(components.count()), 0);
  components.forEachRun([&](int64_t first, int64_t last, int32_t label) {
    for (int64_t i = first; i <= last && !useful[label]; ++i)
      useful[label] = shape[i] != 0;
  });
  components.forEachRun([&](int64_t first, int64_t last, int32_t label) {
    if (!useful[label])
      std::fill(neighbourhood.data() + first, neighbourhood.data() + last + 1, uint8_t(0));
  });
}

// Fill components (26-connected) that touch no shape voxel become neighbourhood.
template <typename Mask>
int64_t discardDetachedFills(Mask& classes, const GridDims& d)
{
  const uint8_t fill = static_cast<uint8_t>(VoxelClass::Fill);
  const ConnectedComponents components =
    ConnectedComponents::ofValue(classes.data(), d, fill, Connectivity::TwentySix);
  std::vector<uint8_t> touches(static_cast<size_t>(components.count()), 0);
  auto isShape = [&](int64_t i) {
    return classes[i] == static_cast<uint8_t>(VoxelClass::Cut) ||
      classes[i] == static_cast<uint8_t>(VoxelClass::Kernel);
  };
  // A run touches the shape when a voxel of the 3x3 rows around it, one voxel
  // beyond its ends, is shape.
  components.forEachRun([&](int64_t first, int64_t last, int32_t label) {
    if (touches[label])
      return;
    const int64_t x0 = first % d.nx, x1 = last % d.nx, y = (first / d.nx) % d.ny,
                  z = first / (d.nx * d.ny);
    for (int dz = -1; dz <= 1 && !touches[label]; ++dz)
      for (int dy = -1; dy <= 1 && !touches[label]; ++dy)
      {
        if (!d.contains(0, y + dy, z + dz))
          continue;
        const int64_t row = d.index(0, y + dy, z + dz);
        for (int64_t x = std::max<int64_t>(0, x0 - 1); x <= std::min(d.nx - 1, x1 + 1); ++x)
          if (isShape(row + x))
          {
            touches[label] = 1;
            break;
          }
      }
  });
  int64_t discarded = 0;
  components.forEachRun([&](int64_t first, int64_t last, int32_t label) {
    if (touches[label])
      return;
    std::fill(classes.data() + first, classes.data() + last + 1,
      static_cast<uint8_t>(VoxelClass::Neighbourhood));
    discarded += last - first + 1;
  });
  return discarded;
}

template <typename Mask>
void countClasses(const Mask& classes, CandidateStatistics& s)
{
  s.kernelVoxels = s.cutVoxels = s.fillVoxels = 0;
  for (size_t i = 0; i < classes.size(); ++i)
  {
    const uint8_t c = classes[i];
    s.kernelVoxels += c == static_cast<uint8_t>(VoxelClass::Kernel);
    s.cutVoxels += c == static_cast<uint8_t>(VoxelClass::Cut);
    s.fillVoxels += c == static_cast<uint8_t>(VoxelClass::Fill);
  }
}

template <typename Shape>
std::vector<uint8_t> inflate(ScalarField key, const GridDims& dims, const Shape& shape,
  std::vector<uint8_t> seed, Connectivity connectivity, const ProgressRange& progress,
  CandidateStatistics* statistics)
{
  const size_t n = static_cast<size_t>(dims.voxelCount());
  if (shape.size() != n || seed.size() != n)
    throw std::invalid_argument("candidate masks must cover the grid");
  int64_t seedVoxels = 0;
  for (size_t i = 0; i < n; ++i)
  {
    seed[i] = seed[i] && shape[i];
    seedVoxels += seed[i];
  }
  const FrontStatistics growth =
    propagateFront(seed, shape.inside(), key, dims, connectivity, FrontDirection::Grow, progress);
  if (statistics)
  {
    statistics->kernelSeedVoxels = seedVoxels;
    statistics->growth = growth;
  }
  return seed;
}

template <typename Mask, typename Shape>
Mask deflate(ScalarField key, const GridDims& dims, const Shape& shape, Mask neighbourhood,
  Connectivity connectivity, const ProgressRange& progress, CandidateStatistics* statistics)
{
  const size_t n = static_cast<size_t>(dims.voxelCount());
  if (shape.size() != n || neighbourhood.size() != n)
    throw std::invalid_argument("candidate masks must cover the grid");
  for (size_t i = 0; i < n; ++i)
    neighbourhood[i] = neighbourhood[i] || shape[i];
  keepComponentsWithShape(neighbourhood, shape, dims, connectivity);
  // What may go: neighbourhood voxels outside the shape (the front only
  // removes voxels of the mask, so the region is the shape's complement).
  const FrontStatistics shrinking = propagateFront(neighbourhood, shape.outside(), key, dims,
    connectivity, FrontDirection::Shrink, progress);
  if (statistics)
    statistics->shrinking = shrinking;
  return neighbourhood;
}

// The kernel as bytes or bits, like the shape.
template <typename Mask, typename Shape, typename Kernel>
void classifyInto(Mask& classes, const Shape& shape, const Kernel& kernel, const Mask& neighbourhood,
  const GridDims& dims, CandidateStatistics* statistics)
{
  const size_t n = static_cast<size_t>(dims.voxelCount());
  int64_t shapeVoxels = 0;
  for (size_t i = 0; i < n; ++i)
  {
    VoxelClass c = VoxelClass::Neighbourhood;
    if (kernel[i] && shape[i])
      c = VoxelClass::Kernel;
    else if (shape[i])
      c = VoxelClass::Cut;
    else if (neighbourhood[i])
      c = VoxelClass::Fill;
    classes[i] = static_cast<uint8_t>(c);
    shapeVoxels += shape[i] != 0;
  }
  const int64_t discarded = discardDetachedFills(classes, dims);
  if (statistics)
  {
    statistics->shapeVoxels = shapeVoxels;
    statistics->discardedFillVoxels = discarded;
    countClasses(classes, *statistics);
  }
}

} // namespace

std::vector<uint8_t> inflateKernel(ScalarField key, const GridDims& dims,
  const std::vector<uint8_t>& shape, std::vector<uint8_t> seed, Connectivity connectivity,
  const ProgressRange& progress, CandidateStatistics* statistics)
{
  return inflate(key, dims, ShapeBytes{ shape }, std::move(seed), connectivity, progress, statistics);
}

std::vector<uint8_t> deflateNeighbourhood(ScalarField key, const GridDims& dims,
  const std::vector<uint8_t>& shape, std::vector<uint8_t> neighbourhood, Connectivity connectivity,
  const ProgressRange& progress, CandidateStatistics* statistics)
{
  return deflate(
    key, dims, ShapeBytes{ shape }, std::move(neighbourhood), connectivity, progress, statistics);
}

std::vector<uint8_t> classifyCandidates(const std::vector<uint8_t>& shape,
  std::vector<uint8_t> kernel, const std::vector<uint8_t>& neighbourhood, const GridDims& dims,
  CandidateStatistics* statistics)
{
  // Each voxel's class goes where its kernel byte was (read just before).
  classifyInto(kernel, ShapeBytes{ shape }, ShapeBytes{ kernel }, neighbourhood, dims, statistics);
  return kernel;
}

std::vector<uint8_t> inflationDeflationCandidates(ScalarField key, const GridDims& dims,
  const std::vector<uint8_t>& shape, std::vector<uint8_t> kernel,
  std::vector<uint8_t> neighbourhood, Connectivity connectivity, const ProgressRange& progress,
  CandidateStatistics* statistics)
{
  const VoxelArray<uint8_t> classes = inflationDeflationCandidates(key, dims, VoxelBits::of(shape),
    std::move(kernel),
    [&]() {
      VoxelArray<uint8_t> mask = VoxelArray<uint8_t>::uninitialised(neighbourhood.size());
      std::copy(neighbourhood.begin(), neighbourhood.end(), mask.data());
      std::vector<uint8_t>().swap(neighbourhood);
      return mask;
    },
    connectivity, progress, statistics);
  return std::vector<uint8_t>(classes.data(), classes.data() + classes.size());
}

VoxelArray<uint8_t> inflationDeflationCandidates(ScalarField key, const GridDims& dims,
  const VoxelBits& shapeBits, std::vector<uint8_t> kernel,
  const std::function<VoxelArray<uint8_t>()>& makeNeighbourhood, Connectivity connectivity,
  const ProgressRange& progress, CandidateStatistics* statistics)
{
  const ShapeBits shape{ shapeBits, static_cast<size_t>(dims.voxelCount()) };
  CandidateStatistics stats;
  VoxelArray<uint8_t> classes;
  if (workerCount() >= 2 && dims.voxelCount() >= kConcurrentFrontsFrom &&
    dims.voxelCount() <= kConcurrentFrontsTo)
  {
    // The two fronts are independent: side by side, each on a thread, the
    // two byte masks held together (at most 512 MB more on grids this size).
    CandidateStatistics shrinking;
    parallelForEach(2, progress.sub(0.02, 0.9), [&](int64_t front, const ProgressRange& own) {
      if (front == 0)
        kernel = inflate(key, dims, shape, std::move(kernel), connectivity, own, &stats);
      else
        classes = deflate(key, dims, shape, makeNeighbourhood(), connectivity, own, &shrinking);
    });
    stats.shrinking = shrinking.shrinking;
    progress.update(0.9);
    classifyInto(classes, shape, ShapeBytes{ kernel }, classes, dims, &stats);
  }
  else
  {
    // At most one byte mask at a time: the kernel is kept in bits while the
    // neighbourhood shrinks, and the classes take the neighbourhood's bytes.
    kernel = inflate(key, dims, shape, std::move(kernel), connectivity, progress.sub(0.02, 0.4), &stats);
    const VoxelBits kernelBits = VoxelBits::of(kernel);
    std::vector<uint8_t>().swap(kernel);
    progress.update(0.4);
    classes = deflate(key, dims, shape, makeNeighbourhood(), connectivity, progress.sub(0.45, 0.9), &stats);
    progress.update(0.9);
    classifyInto(classes, shape, ShapeBits{ kernelBits, shape.voxels }, classes, dims, &stats);
  }
  progress.update(1.0);
  if (statistics)
    *statistics = stats;
  return classes;
}

std::vector<uint8_t> morphologicalCandidates(const std::vector<uint8_t>& shape,
  const GridDims& dims, const double spacing[3], double radius, const ProgressRange& progress,
  CandidateStatistics* statistics)
{
  if (!(radius > 0))
    throw std::invalid_argument("the morphological radius must be positive");
  const size_t n = static_cast<size_t>(dims.voxelCount());
  CandidateStatistics stats;
  const std::vector<uint8_t> opened = openBall(shape.data(), dims, spacing, radius);
  progress.update(0.45);
  const std::vector<uint8_t> closed = closeBall(shape.data(), dims, spacing, radius);
  progress.update(0.9);
  std::vector<uint8_t> classes(n);
  for (size_t i = 0; i < n; ++i)
  {
    VoxelClass c = VoxelClass::Neighbourhood;
    if (shape[i])
      c = opened[i] ? VoxelClass::Kernel : VoxelClass::Cut;
    else if (closed[i])
      c = VoxelClass::Fill;
    classes[i] = static_cast<uint8_t>(c);
    stats.shapeVoxels += shape[i] != 0;
  }
  stats.kernelSeedVoxels = 0;
  stats.discardedFillVoxels = discardDetachedFills(classes, dims);
  countClasses(classes, stats);
  progress.update(1.0);
  if (statistics)
    *statistics = stats;
  return classes;
}

} // namespace toporoot
