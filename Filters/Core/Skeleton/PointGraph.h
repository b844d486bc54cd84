// The graph of a skeleton's points: an edge between consecutive points of a
// polyline, each edge once, weighted by its length.
#pragma once

#include "RootSkeleton.h"

#include <cstdint>
#include <vector>

namespace toporoot
{

class PointGraph
{
public:
  explicit PointGraph(const RootSkeleton& s);

  int32_t pointCount() const { return static_cast<int32_t>(this->Offsets.size()) - 1; }
  int degree(int32_t p) const { return static_cast<int>(this->Offsets[p + 1] - this->Offsets[p]); }
  template <typename Visit>
  void forEachNeighbour(int32_t p, Visit&& visit) const
  {
    for (int64_t e = this->Offsets[p]; e < this->Offsets[p + 1]; ++e)
      visit(this->Neighbours[e], this->Lengths[e]);
  }
  int64_t edgeCount() const { return static_cast<int64_t>(this->Neighbours.size()) / 2; }

  /// Component of every point (-1 for points on no polyline), numbered by size,
  /// largest first (ties: smallest point id first).
  std::vector<int32_t> components(int32_t& count) const;

  /// Components and independent cycles (edges - points + components) of
  /// the points on some polyline: a tree has 1 and 0.
  struct Topology
  {
    int32_t components = 0;
    int64_t cycles = 0;
  };
  Topology topology() const;

  /// Geodesic distances from `sources` (each at 0) over points where `allowed`
  /// is nonzero (all when empty); unreached points get +infinity. `previous`
  /// receives each reached point's predecessor (-1 at the sources).
  std::vector<double> distancesFrom(const std::vector<int32_t>& sources,
    const std::vector<uint8_t>& allowed, std::vector<int32_t>* previous = nullptr) const;

private:
  std::vector<int64_t> Offsets;
  std::vector<int32_t> Neighbours;
  std::vector<double> Lengths;
};

} // namespace toporoot
