#include "PieceDecomposition.h"

#include "BlockDecomposition.h"

#include <algorithm>

namespace toporoot
{
namespace
{
class Decomposition
{
public:
  Decomposition(const TopologyGraph& g, SolverMode mode)
    : G(g)
  {
    const int32_t n = g.nodeCount();
    this->Free.resize(n);
    this->Label.resize(n);
    for (int32_t s = 0; s < n; ++s)
    {
      this->Free[s] = isFreeClass(g.type[s], mode);
      this->Label[s] = TopologyGraph::originalLabel(g.type[s]);
    }
    this->FixedSets.reset(n);
    this->FreeSets.reset(n);
    for (int32_t s = 0; s < n; ++s)
      for (int64_t e = g.offsets[s]; e < g.offsets[s + 1]; ++e)
      {
        const int32_t t = g.adjacency[e];
        if (this->Free[s] && this->Free[t])
          this->FreeSets.unite(s, t);
        // Fixed nodes of one label joined by an edge are always connected.
        if (!this->Free[s] && !this->Free[t] && this->Label[t] == this->Label[s])
          this->FixedSets.unite(s, t);
      }
    for (bool changed = true; changed;)
    {
      changed = false;
      for (uint8_t label : { uint8_t(1), uint8_t(0) })
        changed = this->mergeBlocks(label) || changed;
    }
  }

  std::vector<Piece> pieces()
  {
    const int32_t n = this->G.nodeCount();
    std::vector<int32_t> pieceOf(n, -1), rootToPiece(n, -1), localOf(n, -1);
    std::vector<int> sizes;
    for (int32_t s = 0; s < n; ++s)
    {
      if (!this->Free[s])
        continue;
      const int32_t root = this->FreeSets.find(s);
      if (rootToPiece[root] < 0)
      {
        rootToPiece[root] = static_cast<int32_t>(sizes.size());
        sizes.push_back(0);
      }
      pieceOf[s] = rootToPiece[root];
      localOf[s] = sizes[pieceOf[s]]++;
    }
    std::vector<PieceBuilder> builders;
    builders.reserve(sizes.size());
    for (int size : sizes)
      builders.emplace_back(size);
    for (int32_t s = 0; s < n; ++s)
      if (pieceOf[s] >= 0)
        builders[pieceOf[s]].setNode(localOf[s], s, TopologyGraph::originalLabel(this->G.type[s]),
          static_cast<uint8_t>(this->G.type[s]), this->G.euler[s], this->G.cost[s]);
    for (int32_t s = 0; s < n; ++s)
    {
      if (pieceOf[s] < 0)
        continue;
      PieceBuilder& b = builders[pieceOf[s]];
      for (int64_t e = this->G.offsets[s]; e < this->G.offsets[s + 1]; ++e)
      {
        const int32_t t = this->G.adjacency[e];
        if (this->Free[t])
          b.linkFree(localOf[s], localOf[t]);
        else
          b.linkFixed(localOf[s], this->FixedSets.find(t), this->Label[t]);
      }
    }
    std::vector<Piece> out;
    out.reserve(builders.size());
    for (PieceBuilder& b : builders)
      out.push_back(b.build());
    return out;
  }

private:
  // One round of merging for `label`; returns whether any groups merged.
  bool mergeBlocks(uint8_t label)
  {
    const int32_t n = this->G.nodeCount();
    // Vertices: free-group roots and fixed-group roots, renumbered densely.
    std::vector<int32_t> vertexOf(n, -1);
    std::vector<int32_t> nodeOfVertex;
    std::vector<uint8_t> isFreeVertex;
    auto vertex = [&](int32_t root, bool free) {
      if (vertexOf[root] < 0)
      {
        vertexOf[root] = static_cast<int32_t>(nodeOfVertex.size());
        nodeOfVertex.push_back(root);
        isFreeVertex.push_back(free);
      }
      return vertexOf[root];
    };
    std::vector<std::pair<int32_t, int32_t>> edges;
    for (int32_t s = 0; s < n; ++s)
    {
      if (!this->Free[s])
        continue;
      const int32_t a = vertex(this->FreeSets.find(s), true);
      for (int64_t e = this->G.offsets[s]; e < this->G.offsets[s + 1]; ++e)
      {
        const int32_t t = this->G.adjacency[e];
        if (!this->Free[t] && this->Label[t] == label)
          edges.push_back({ a, vertex(this->FixedSets.find(t), false) });
      }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    const int32_t vertices = static_cast<int32_t>(nodeOfVertex.size());
    std::vector<int64_t> offsets(vertices + 1, 0);
    for (const auto& [a, b] : edges)
    {
      ++offsets[a + 1];
      ++offsets[b + 1];
    }
    for (int32_t v = 0; v < vertices; ++v)
      offsets[v + 1] += offsets[v];
    std::vector<int32_t> adjacency(edges.size() * 2);
    {
      std::vector<int64_t> fill(offsets.begin(), offsets.end() - 1);
      for (const auto& [a, b] : edges)
      {
        adjacency[fill[a]++] = b;
        adjacency[fill[b]++] = a;
      }
    }
    bool merged = false;
    BlockDecomposition blocks;
    blocks.compute(vertices, offsets.data(), adjacency.data(), [](int32_t, int32_t) { return true; },
      [&](const BlockDecomposition::Edge* first, const BlockDecomposition::Edge* last) {
        int32_t firstFree = -1;
        for (const BlockDecomposition::Edge* e = last; e != first;)
        {
          --e;
          for (int32_t x : { e->first, e->second })
            if (isFreeVertex[x])
            {
              if (firstFree < 0)
                firstFree = nodeOfVertex[x];
              else
                merged = this->FreeSets.unite(firstFree, nodeOfVertex[x]) || merged;
            }
        }
      });
    return merged;
  }

  const TopologyGraph& G;
  std::vector<uint8_t> Free;
  std::vector<uint8_t> Label;
  UnionFind FixedSets;
  UnionFind FreeSets;
};
} // namespace

std::vector<Piece> decomposeIntoPieces(const TopologyGraph& g, SolverMode mode)
{
  return Decomposition(g, mode).pieces();
}

} // namespace toporoot
