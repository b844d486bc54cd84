// Connected components and biconnected blocks of a graph (iterative Tarjan),
// shared by the decomposition into pieces and the local search's flip
// evaluation.
#pragma once

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace toporoot
{

/// Works on the subgraph of a graph in compressed rows (neighbours of v are
/// adjacency[offsets[v] .. offsets[v + 1])) made of the edges {v, w} for
/// which keep(v, w) holds; keep must be symmetric. Reusable: the scratch
/// space stays allocated between calls.
class BlockDecomposition
{
public:
  using Edge = std::pair<int32_t, int32_t>;

  /// Component of each vertex, numbered in order of their smallest vertex.
  std::vector<int32_t> component;
  int32_t components = 0;
  /// Number of blocks each vertex belongs to: 0 for an isolated vertex, 1
  /// inside a block, more at an articulation vertex (removing v splits its
  /// component into blocks[v] parts).
  std::vector<int32_t> blocks;

  /// Calls onBlock(first, last) with the edges of every block.
  template <typename Offset, typename Keep, typename OnBlock>
  void compute(int32_t vertices, const Offset* offsets, const int32_t* adjacency, Keep&& keep,
    OnBlock&& onBlock)
  {
    this->run<true>(vertices, offsets, adjacency, keep, onBlock);
  }

  /// Components and block counts only (no edge lists: the local search's hot path).
  template <typename Offset, typename Keep>
  void compute(int32_t vertices, const Offset* offsets, const int32_t* adjacency, Keep&& keep)
  {
    this->run<false>(vertices, offsets, adjacency, keep, [](const Edge*, const Edge*) {});
  }

private:
  template <bool ListEdges, typename Offset, typename Keep, typename OnBlock>
  void run(int32_t vertices, const Offset* offsets, const int32_t* adjacency, Keep&& keep, OnBlock&& onBlock)
  {
    this->component.assign(vertices, -1);
    this->blocks.assign(vertices, 0);
    this->components = 0;
    this->Discovery.assign(vertices, -1);
    this->Low.assign(vertices, 0);
    this->Parent.assign(vertices, -1);
    this->Cursor.assign(vertices, 0);
    if (ListEdges)
      this->Stamp.assign(vertices, -1);
    this->Edges.clear();
    int32_t time = 0, blockId = 0;
    for (int32_t root = 0; root < vertices; ++root)
    {
      if (this->Discovery[root] >= 0)
        continue;
      const int32_t id = this->components++;
      this->Discovery[root] = this->Low[root] = time++;
      this->component[root] = id;
      this->Cursor[root] = static_cast<int64_t>(offsets[root]);
      this->Calls.assign(1, root);
      while (!this->Calls.empty())
      {
        const int32_t v = this->Calls.back();
        if (this->Cursor[v] < static_cast<int64_t>(offsets[v + 1]))
        {
          const int32_t w = adjacency[this->Cursor[v]++];
          if (!keep(v, w))
            continue;
          if (this->Discovery[w] < 0)
          {
            this->Parent[w] = v;
            this->Discovery[w] = this->Low[w] = time++;
            this->component[w] = id;
            this->Cursor[w] = static_cast<int64_t>(offsets[w]);
            if (ListEdges)
              this->Edges.push_back({ v, w });
            this->Calls.push_back(w);
          }
          else if (w != this->Parent[v] && this->Discovery[w] < this->Discovery[v])
          {
            if (ListEdges)
              this->Edges.push_back({ v, w });
            this->Low[v] = std::min(this->Low[v], this->Discovery[w]);
          }
          continue;
        }
        this->Calls.pop_back();
        const int32_t p = this->Parent[v];
        if (p < 0)
          continue;
        this->Low[p] = std::min(this->Low[p], this->Low[v]);
        if (this->Low[v] < this->Discovery[p])
          continue;
        if (!ListEdges)
        {
          // Counting, not listing: a block closes at the tree edge (p, v), so
          // p is in one more; every vertex with a parent is also in the block
          // of its parent edge (added below).
          ++this->blocks[p];
          continue;
        }
        // A block: the edges pushed since the tree edge (p, v), that one included.
        size_t first = this->Edges.size();
        while (this->Edges[first - 1] != Edge{ p, v })
          --first;
        --first;
        for (size_t e = first; e < this->Edges.size(); ++e)
          for (int32_t x : { this->Edges[e].first, this->Edges[e].second })
            if (this->Stamp[x] != blockId)
            {
              this->Stamp[x] = blockId;
              ++this->blocks[x];
            }
        ++blockId;
        onBlock(this->Edges.data() + first, this->Edges.data() + this->Edges.size());
        this->Edges.resize(first);
      }
    }
    if (!ListEdges)
      for (int32_t v = 0; v < vertices; ++v)
        if (this->Parent[v] >= 0)
          ++this->blocks[v];
  }

  std::vector<int32_t> Discovery, Low, Parent, Calls, Stamp;
  std::vector<int64_t> Cursor;
  std::vector<Edge> Edges;
};

} // namespace toporoot
