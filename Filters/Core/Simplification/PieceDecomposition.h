// The exact decomposition of the labelling problem into independent pieces
// (../shared/notes/topological-labelling.md, Fact 1).
#pragma once

#include "LabellingProblem.h"

#include <vector>

namespace toporoot
{

/// Splits the free nodes of `g` (for `mode`) into pieces whose energies add
/// up to the energy of the whole graph plus a constant:
/// - free nodes that are adjacent belong together (properness and
///   connectivity couple them);
/// - groups of free nodes that lie in one biconnected block of the bipartite
///   graph (free groups) x (fixed groups of one label) are merged, for each
///   label, until nothing changes: they lie on a common cycle through fixed
///   nodes, so one may connect two fixed groups the other would otherwise
///   have to;
/// - groups attached to the rest only through single fixed groups, in a
///   tree-like way, stay apart (their contributions to b0(G1) and b0(G0)
///   add up to a constant).
/// Pieces are numbered in order of their smallest graph node.
std::vector<Piece> decomposeIntoPieces(const TopologyGraph& g, SolverMode mode);

} // namespace toporoot
