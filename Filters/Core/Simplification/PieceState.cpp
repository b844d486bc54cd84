#include "PieceState.h"

namespace toporoot
{

PieceState::PieceState(const Piece& p, std::vector<uint8_t> labels)
  : P(p)
  , L(std::move(labels))
{
  this->Vertices = p.vertexCount();
  std::vector<std::vector<int>> adjacency(this->Vertices);
  auto link = [&](int a, int b) {
    adjacency[a].push_back(b);
    adjacency[b].push_back(a);
  };
  for (const auto& [a, b] : p.freeEdges)
    link(a, b);
  for (const auto& [a, g] : p.oneEdges)
    link(a, g);
  for (const auto& [a, g] : p.zeroEdges)
    link(a, g);
  this->Offsets.assign(this->Vertices + 1, 0);
  for (int v = 0; v < this->Vertices; ++v)
    this->Offsets[v + 1] = this->Offsets[v] + static_cast<int>(adjacency[v].size());
  this->Adjacency.reserve(this->Offsets.back());
  for (const auto& list : adjacency)
    this->Adjacency.insert(this->Adjacency.end(), list.begin(), list.end());
  this->Seen.assign(2 * static_cast<size_t>(this->Vertices) + 2, -1);
  this->rebuild();
}

bool PieceState::flipIsProper(int v) const
{
  if (!this->L[v])
  {
    for (int h : this->P.higher[v]) // going to 1: higher neighbours must be 1
      if (!this->L[h])
        return false;
    return true;
  }
  for (int w : this->P.lower[v]) // going to 0: lower neighbours must be 0
    if (this->L[w])
      return false;
  return true;
}

Energy PieceState::flipDelta(int v) const
{
  const uint8_t from = this->L[v], to = !from;
  bool hasSameNeighbour = false;
  int distinct = 0;
  if (++this->Stamp == 0) // wrapped around: forget every mark
  {
    std::fill(this->Seen.begin(), this->Seen.end(), -1);
    this->Stamp = 1;
  }
  for (int e = this->Offsets[v]; e < this->Offsets[v + 1]; ++e)
  {
    const int w = this->Adjacency[e];
    if (this->label(w) == from)
    {
      hasSameNeighbour = true;
      continue;
    }
    const int c = this->Component[w];
    if (this->Seen[c] != this->Stamp)
    {
      this->Seen[c] = this->Stamp;
      ++distinct;
    }
  }
  const int leaving = hasSameNeighbour ? this->Blocks.blocks[v] - 1 : -1;
  const int joining = 1 - distinct;
  Energy d;
  d.topology = 2 * (leaving + joining) - (to ? this->P.euler[v] : -this->P.euler[v]);
  const bool changedAfter = to != this->P.original[v];
  d.geometry = changedAfter ? this->P.cost[v] : -this->P.cost[v];
  return d;
}

void PieceState::set(const std::vector<uint8_t>& labels)
{
  this->L = labels;
  this->rebuild();
}

void PieceState::flip(int v)
{
  this->L[v] = !this->L[v];
  this->rebuild();
}

void PieceState::rebuild()
{
  // Components and blocks of G1 and G0 at once: the edges whose ends have
  // the same label.
  this->Blocks.compute(this->Vertices, this->Offsets.data(), this->Adjacency.data(),
    [this](int32_t a, int32_t b) { return this->label(a) == this->label(b); });
  this->Component.assign(this->Vertices, -1);
  std::vector<int>& idOf = this->IdOfComponent;
  idOf.assign(this->Blocks.components, -1);
  int counts[2] = { 0, 0 };
  for (int v = 0; v < this->Vertices; ++v)
  {
    int& id = idOf[this->Blocks.component[v]];
    if (id < 0)
    {
      const uint8_t x = this->label(v);
      id = 2 * counts[x]++ + x;
    }
    this->Component[v] = id;
  }
  Energy e;
  e.topology = 2 * static_cast<int64_t>(this->Blocks.components);
  for (int i = 0; i < this->P.size(); ++i)
  {
    if (this->L[i])
      e.topology -= this->P.euler[i];
    if (this->L[i] != this->P.original[i])
      e.geometry += this->P.cost[i];
  }
  this->Current = e;
}

} // namespace toporoot
