// The graph of a thinned voxel set: ends, junctions (clusters of adjacent
// junction voxels collapsed to one node) and the branches between them, as
// the curve skeleton prunes and exports it.
#pragma once

#include "Grid.h"
#include "MaskedValues.h"
#include "VoxelBits.h"
#include "RootSkeleton.h"

#include <array>
#include <cstdint>
#include <vector>

namespace toporoot
{
namespace skeleton
{

struct Sample
{
  std::array<double, 3> position;
  float radius;
};

struct Node
{
  Sample sample;
  bool junction = false;
  std::vector<int> branches; // incident branch ids (a loop appears twice)
  bool alive = true;         // false once pruned away or merged into a branch
};

/// A polyline from node a to node b through `interior`. A loop (a == b) goes
/// around its cycle in order: from the node to a voxel of the cycle, along
/// every voxel of it, and back to the node.
struct Branch
{
  int a = -1, b = -1;
  std::vector<Sample> interior; // from a to b, node samples excluded
  bool alive = true;
};

double lengthOf(const Branch& b, const std::vector<Node>& nodes);

class SkeletonGraph
{
public:
  std::vector<Node> nodes;
  std::vector<Branch> branches;

  int degree(int n) const { return static_cast<int>(this->nodes[n].branches.size()); }
  void detach(int branch);
  /// A junction left with two branches (not a loop on itself) is no
  /// junction: the two become one branch through it.
  void mergeThrough(int n);
};

/// The graph of `skeleton` (nonzero = voxel) under `connectivity`; radius of
/// a sample = sqrt(distance2) at its voxel; positions in world coordinates.
/// Junction nodes sit at the centroid of their cluster, with its largest
/// radius. Every cycle of the voxel set is a cycle of the graph: cycles
/// through a cluster and back become loops closed along the cluster, and
/// holes inside a cluster (b1 of its voxels) become loops around them.
SkeletonGraph buildSkeletonGraph(const VoxelBits& skeleton,
  const MaskedValues& distance2, const GridDims& dims, const double spacing[3],
  const double origin[3], Connectivity connectivity);

} // namespace skeleton
} // namespace toporoot
