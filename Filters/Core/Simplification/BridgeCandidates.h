// Bridge candidates: the cheapest voxel paths through rejected fills between
// components of a labelling's result (our refinement of the thesis' fills;
// see SimplificationParameters::bridgeRounds).
#pragma once

#include "GeometricCost.h"
#include "Grid.h"
#include "TopologyGraph.h"

#include <cstdint>
#include <vector>

namespace toporoot
{

/// For every fill node labelled 0 whose shape neighbours lie in two or more
/// components of the result, the cheapest path of its voxels (Dijkstra on
/// voxel costs, `c`-adjacency) from a voxel touching the component of its
/// first shape neighbour to one touching another component becomes Bridge
/// voxels in `classes`. Returns the number of voxels reclassified; the fills
/// that were considered are marked in `considered` (per node of g).
int64_t carveBridges(const TopologyGraph& g, const std::vector<uint8_t>& labels,
  uint8_t* classes, const GridDims& d, Connectivity c, const GeometricCost& cost,
  std::vector<uint8_t>& considered);

} // namespace toporoot
