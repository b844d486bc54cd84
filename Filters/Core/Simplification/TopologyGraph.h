// The graph of kernel, cut, fill and neighbourhood nodes (thesis 2.5).
#pragma once

#include "GeometricCost.h"
#include "Grid.h"
#include "Progress.h"
#include "SimplificationCandidates.h"
#include "SparseVoxelMap.h"
#include "VoxelArray.h"

#include <cstdint>
#include <vector>

namespace toporoot
{

/// Nodes are the R-connected components of the voxels of each class; two
/// nodes are adjacent when some of their voxels are R-connected. Ranks are
/// kernel > cut > bridge > fill > neighbourhood for a 26-connected shape and
/// the reverse for a 6-connected one; two voxels are R-connected when they share a
/// face, edge or vertex that no voxel of higher rank than both contains.
///
/// Every cell of the cubical complex belongs to the highest-ranked voxels that
/// contain it; `euler` sums those cells per node with signs (thesis App. A.1).
/// For a 26-connected shape euler(s) = chi(omega_s); for a 6-connected one
/// euler(s) = -chi(omega_s) of the complement's complex. Either way, for a
/// proper labelling L (for adjacent nodes of classes a < b: L(a) = 1 implies
/// L(b) = 1), chi(result) = sum of euler over nodes labelled 1,
/// b0(result) = b0(G_1) and b2(result) = b0(G_0) - 1.
struct TopologyGraph
{
  Connectivity connectivity = Connectivity::TwentySix;
  std::vector<VoxelClass> type;
  std::vector<int64_t> euler;
  std::vector<double> cost; // geometric cost of changing the node's label
  // Adjacency in compressed rows: neighbours of s are adjacency[offsets[s] .. offsets[s+1]).
  std::vector<int64_t> offsets;
  std::vector<int32_t> adjacency;
  // Node of every voxel; voxels of blocks without a kernel, cut or fill voxel
  // (most of a scan) read the outside node without storing it.
  SparseVoxelMap<int32_t> nodeOfVoxel;
  int32_t outsideNode = -1; // the neighbourhood node of the world beyond the grid

  int32_t nodeCount() const { return static_cast<int32_t>(this->type.size()); }
  int64_t edgeCount() const { return static_cast<int64_t>(this->adjacency.size()) / 2; }
  int64_t count(VoxelClass c) const;
  /// The label of a node in the unmodified shape (kernel and cut 1).
  static uint8_t originalLabel(VoxelClass c)
  {
    return c == VoxelClass::Kernel || c == VoxelClass::Cut ? 1 : 0;
  }
};

/// `classes`: a VoxelClass per voxel of the grid.
TopologyGraph buildTopologyGraph(const uint8_t* classes, const GridDims& dims,
  Connectivity connectivity, const GeometricCost& cost, const ProgressRange& progress);

} // namespace toporoot
