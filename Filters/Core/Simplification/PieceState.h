// The state of the local search on one piece: the current labelling, the
// components of G1 and G0 and the block count of every vertex, so that the
// energy change of flipping one node is known in O(degree).
#pragma once

#include "BlockDecomposition.h"
#include "LabellingProblem.h"

#include <cstdint>
#include <vector>

namespace toporoot
{

/// Vertices are the piece's free nodes and fixed groups (local ids). Removing
/// a vertex v from its graph splits its component into blocks(v) parts (or
/// deletes it when v is isolated); adding v to the other graph merges the
/// distinct components among its neighbours there. flipDelta is exact for
/// any degree. Applying a flip (or any new labelling) recomputes components
/// and blocks from scratch, in O(size of the piece).
class PieceState
{
public:
  PieceState(const Piece& p, std::vector<uint8_t> labels);

  const std::vector<uint8_t>& labels() const { return this->L; }
  const Energy& energy() const { return this->Current; }
  int vertexCount() const { return this->Vertices; }
  /// Component of vertex v in the graph of its label: 2 k + label for the
  /// k-th component of that label, in order of their smallest vertex.
  int component(int v) const { return this->Component[v]; }
  template <typename Visit>
  void forEachNeighbour(int v, Visit&& visit) const
  {
    for (int e = this->Offsets[v]; e < this->Offsets[v + 1]; ++e)
      visit(this->Adjacency[e]);
  }

  uint8_t label(int v) const
  {
    const int n = this->P.size();
    return v < n ? this->L[v] : (v < n + this->P.fixedOnes ? 1 : 0);
  }

  /// Whether flipping free node v keeps the labelling proper (assuming it is).
  bool flipIsProper(int v) const;
  /// The change of energy if free node v were flipped.
  Energy flipDelta(int v) const;

  void set(const std::vector<uint8_t>& labels);
  void flip(int v);

private:
  void rebuild();

  const Piece& P;
  std::vector<uint8_t> L;
  int Vertices = 0;
  std::vector<int> Offsets, Adjacency;
  BlockDecomposition Blocks;
  std::vector<int> Component, IdOfComponent;
  mutable std::vector<int> Seen; // per component id: the last flipDelta call that met it
  mutable int Stamp = 0;
  Energy Current;
};

} // namespace toporoot
