// Candidate cuts and fills for topological simplification (thesis 2.4, 2.7.2).
#pragma once

#include "Grid.h"
#include "ScalarField.h"
#include "Progress.h"
#include "TopologyPreservingFront.h"
#include "VoxelArray.h"
#include "VoxelBits.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace toporoot
{

/// What each voxel is for the labelling problem. The numeric order is the
/// rank order of a 26-connected shape (thesis 2.5); a 6-connected shape uses
/// the reverse order. Bridge is our refinement: the cheapest path through a
/// fill between two components, ranked above the rest of its fill so that it
/// can be added alone (see simplifyTopology).
enum class VoxelClass : uint8_t
{
  Neighbourhood = 0, // always background
  Fill = 1,          // background now, may be filled in
  Bridge = 2,        // background now, may be filled in; part of a former fill
  Cut = 3,           // shape now, may be cut away
  Kernel = 4         // always shape
};
constexpr int kTopRank = 4;

/// Background in the unmodified shape, may change.
inline bool isFillLike(VoxelClass c)
{
  return c == VoxelClass::Fill || c == VoxelClass::Bridge;
}

struct CandidateStatistics
{
  int64_t shapeVoxels = 0;
  int64_t kernelSeedVoxels = 0;
  int64_t kernelVoxels = 0;      // after growth
  int64_t cutVoxels = 0;
  int64_t fillVoxels = 0;
  int64_t discardedFillVoxels = 0; // fill voxels that touch no shape voxel
  FrontStatistics growth;
  FrontStatistics shrinking;
};

/// Inflation/deflation candidates. The kernel seed (intersected with the
/// shape) grows inside the shape, adding simple voxels in decreasing order of
/// `key` until none can be added; the rest of the shape is cut candidates.
/// The neighbourhood (united with the shape) shrinks towards the shape,
/// removing simple voxels of neighbourhood minus shape in increasing order of
/// `key`; what remains outside the shape is fill candidates. Components of the
/// neighbourhood without shape voxels, and fill voxels not 26-adjacent to the
/// shape, can never help and become plain neighbourhood.
std::vector<uint8_t> inflationDeflationCandidates(ScalarField key, const GridDims& dims,
  const std::vector<uint8_t>& shape, std::vector<uint8_t> kernelSeed,
  std::vector<uint8_t> neighbourhood, Connectivity connectivity, const ProgressRange& progress,
  CandidateStatistics* statistics = nullptr);
/// The same with the shape in bits, and the neighbourhood made by
/// `makeNeighbourhood` once the kernel has grown (and is kept in bits): at most
/// one full-grid byte mask is held at a time, which becomes the classes (in a
/// buffer that can be handed over, as the label later).
VoxelArray<uint8_t> inflationDeflationCandidates(ScalarField key, const GridDims& dims,
  const VoxelBits& shape, std::vector<uint8_t> kernelSeed,
  const std::function<VoxelArray<uint8_t>()>& makeNeighbourhood, Connectivity connectivity,
  const ProgressRange& progress, CandidateStatistics* statistics = nullptr);

/// The two halves of inflationDeflationCandidates, for the nested shapes
/// (thesis 4.4.3), whose per-shape kernels grow from the previous shape's and
/// whose neighbourhoods shrink from the next shape's. inflateKernel: the seed
/// (intersected with the shape) after growth. deflateNeighbourhood: the
/// neighbourhood (united with the shape, components without shape voxels
/// dropped) after shrinking. classifyCandidates: the classes (kernel, cut,
/// fill, neighbourhood), fill voxels that touch no shape voxel dropped.
std::vector<uint8_t> inflateKernel(ScalarField key, const GridDims& dims,
  const std::vector<uint8_t>& shape, std::vector<uint8_t> seed, Connectivity connectivity,
  const ProgressRange& progress, CandidateStatistics* statistics = nullptr);
std::vector<uint8_t> deflateNeighbourhood(ScalarField key, const GridDims& dims,
  const std::vector<uint8_t>& shape, std::vector<uint8_t> neighbourhood, Connectivity connectivity,
  const ProgressRange& progress, CandidateStatistics* statistics = nullptr);
std::vector<uint8_t> classifyCandidates(const std::vector<uint8_t>& shape,
  std::vector<uint8_t> kernel, const std::vector<uint8_t>& neighbourhood,
  const GridDims& dims, CandidateStatistics* statistics = nullptr);

/// Morphological candidates (thesis 2.7.2): cuts = shape minus its opening,
/// fills = closing minus shape, with a ball of radius r (world units).
std::vector<uint8_t> morphologicalCandidates(const std::vector<uint8_t>& shape,
  const GridDims& dims, const double spacing[3], double radius, const ProgressRange& progress,
  CandidateStatistics* statistics = nullptr);

} // namespace toporoot
