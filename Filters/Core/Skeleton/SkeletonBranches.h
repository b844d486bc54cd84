// Branches of a skeleton's point graph: maximal chains between nodes (points
// of degree other than 2), the thesis' "sequence of skeleton edges between
// two junctions or between a junction and an end vertex".
#pragma once

#include "PointGraph.h"

#include <cstdint>
#include <vector>

namespace toporoot
{

/// The branches of the points with `allowed` nonzero (all when empty), each
/// from one node to another (equal for a loop). A ring without any node gets
/// its smallest point as the node. Deterministic: in order of their first node.
std::vector<std::vector<int32_t>> splitIntoBranches(const PointGraph& g, const std::vector<uint8_t>& allowed);

} // namespace toporoot
