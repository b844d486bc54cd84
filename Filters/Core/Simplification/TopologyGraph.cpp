#include "TopologyGraph.h"

#include "ConnectedComponents.h"
#include "Parallel.h"

#include <algorithm>
#include <array>
#include <mutex>
#include <stdexcept>

namespace toporoot
{

int64_t TopologyGraph::count(VoxelClass c) const
{
  return std::count(this->type.begin(), this->type.end(), c);
}

namespace
{
constexpr uint8_t kNeighbourhood = static_cast<uint8_t>(VoxelClass::Neighbourhood);

struct Ranks
{
  explicit Ranks(Connectivity c)
    : reversed(c == Connectivity::Six)
  {
  }
  int of(uint8_t voxelClass) const { return reversed ? kTopRank - voxelClass : voxelClass; }
  bool reversed;
};

// Nodes of a middle-ranked class (cut, bridge or fill), found by depth-first
// search over R-connected voxels of that class. `voxels` lists the voxels of
// the middle classes in index order; their node is -1 until labelled.
void labelByRConnectivity(const uint8_t* classes, const GridDims& d,
  const Ranks& ranks, uint8_t voxelClass, const std::vector<int64_t>& voxels,
  SparseVoxelMap<int32_t>& node, int32_t& nodes)
{
  const int rank = ranks.of(voxelClass);
  auto rankAt = [&](int64_t x, int64_t y, int64_t z) {
    return d.contains(x, y, z) ? ranks.of(classes[d.index(x, y, z)]) : ranks.of(kNeighbourhood);
  };
  std::vector<int64_t> stack;
  int32_t next = nodes;
  for (int64_t start : voxels)
  {
    if (classes[start] != voxelClass || node[start] >= 0)
      continue;
    node.set(start, next);
    stack.assign(1, start);
    while (!stack.empty())
    {
      const int64_t v = stack.back();
      stack.pop_back();
      const int64_t x = v % d.nx, y = (v / d.nx) % d.ny, z = v / (d.nx * d.ny);
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
          {
            const int n = (dx != 0) + (dy != 0) + (dz != 0);
            if (n == 0 || !d.contains(x + dx, y + dy, z + dz))
              continue;
            const int64_t u = d.index(x + dx, y + dy, z + dz);
            if (classes[u] != voxelClass || node.at(x + dx, y + dy, z + dz) >= 0)
              continue;
            // The shared edge or vertex must not lie in a voxel of higher rank:
            // check the other voxels of the 2x2 ring or 2x2x2 block.
            bool connected = true;
            for (int ox = 0; ox <= (dx != 0) && connected; ++ox)
              for (int oy = 0; oy <= (dy != 0) && connected; ++oy)
                for (int oz = 0; oz <= (dz != 0) && connected; ++oz)
                {
                  const int on = ox + oy + oz;
                  if (on == 0 || on == n)
                    continue; // v itself or u
                  if (rankAt(x + ox * dx, y + oy * dy, z + oz * dz) > rank)
                    connected = false;
                }
            if (!connected)
              continue;
            node.set(x + dx, y + dy, z + dz, next);
            stack.push_back(u);
          }
    }
    ++next;
  }
  nodes = next;
}

// Sorted, de-duplicated (a, b) pairs with a < b, packed in 64 bits.
class EdgeCollector
{
public:
  EdgeCollector()
    : Recent(kRecent, ~uint64_t(0))
  {
  }
  void add(int32_t a, int32_t b)
  {
    if (a > b)
      std::swap(a, b);
    const uint64_t pair = (static_cast<uint64_t>(a) << 32) | static_cast<uint32_t>(b);
    // Neighbouring cells report the same few pairs over and over (tens of
    // millions of reports for ~10^5 edges on a CT scan): a small table of
    // recent pairs drops most repeats before they are stored and sorted.
    uint64_t& recent = this->Recent[(pair * 0x9E3779B97F4A7C15ull) >> (64 - kRecentBits)];
    if (recent == pair)
      return;
    recent = pair;
    this->Pairs.push_back(pair);
    if (this->Pairs.size() >= this->Compacted + (1u << 22))
      this->compact();
  }
  std::vector<uint64_t>& finish()
  {
    this->compact();
    return this->Pairs;
  }

private:
  void compact()
  {
    std::sort(this->Pairs.begin(), this->Pairs.end());
    this->Pairs.erase(std::unique(this->Pairs.begin(), this->Pairs.end()), this->Pairs.end());
    this->Compacted = this->Pairs.size();
  }
  static constexpr int kRecentBits = 12;
  static constexpr size_t kRecent = size_t(1) << kRecentBits;
  std::vector<uint64_t> Recent;
  std::vector<uint64_t> Pairs;
  size_t Compacted = 0;
};
} // namespace

TopologyGraph buildTopologyGraph(const uint8_t* classes, const GridDims& d,
  Connectivity connectivity, const GeometricCost& cost, const ProgressRange& progress)
{
  const size_t voxels = static_cast<size_t>(d.voxelCount());
  const Ranks ranks(connectivity);
  TopologyGraph g;
  g.connectivity = connectivity;
  // Every voxel gets its node below (kernel and neighbourhood by runs, the
  // middle classes by search); -1 marks a middle voxel not reached yet.
  g.nodeOfVoxel = SparseVoxelMap<int32_t>(d, -1);
  std::vector<int64_t> middle, nonNeighbourhood;
  {
    const int64_t outside = std::count(classes, classes + voxels, kNeighbourhood);
    nonNeighbourhood.reserve(voxels - static_cast<size_t>(outside));
  }
  for (size_t i = 0; i < voxels; ++i)
  {
    const uint8_t c = classes[i];
    if (c == kNeighbourhood)
      continue;
    nonNeighbourhood.push_back(static_cast<int64_t>(i));
    if (c != static_cast<uint8_t>(VoxelClass::Kernel))
      middle.push_back(static_cast<int64_t>(i));
  }

  // Highest rank: 26-components; lowest rank: 6-components (a diagonal
  // contact there is always bridged through a face). The neighbourhood
  // reaching the border is one node with the world outside.
  const uint8_t kernelClass = static_cast<uint8_t>(VoxelClass::Kernel);
  int32_t nodes = 0;
  {
    const ConnectedComponents kernels = ConnectedComponents::ofValue(classes, d,
      kernelClass, ranks.reversed ? Connectivity::Six : Connectivity::TwentySix);
    kernels.paintLabels(g.nodeOfVoxel, nodes);
    g.type.insert(g.type.end(), kernels.count(), VoxelClass::Kernel);
    nodes += static_cast<int32_t>(kernels.count());
  }
  progress.update(0.15);
  for (VoxelClass c : { VoxelClass::Cut, VoxelClass::Bridge, VoxelClass::Fill })
  {
    const int32_t first = nodes;
    labelByRConnectivity(classes, d, ranks, static_cast<uint8_t>(c), middle, g.nodeOfVoxel, nodes);
    g.type.insert(g.type.end(), nodes - first, c);
  }
  progress.update(0.3);
  {
    const ConnectedComponents outside = ConnectedComponents::ofValue(classes, d,
      kNeighbourhood, ranks.reversed ? Connectivity::TwentySix : Connectivity::Six, true);
    g.outsideNode = nodes; // label 0 of a labelling with borderJoinsOutside
    // Blocks still unwritten hold neighbourhood voxels only (every other
    // voxel has its node by now): those of the outside component.
    g.nodeOfVoxel.setBackground(g.outsideNode);
    outside.paintLabels(g.nodeOfVoxel, nodes);
    g.type.insert(g.type.end(), outside.count(), VoxelClass::Neighbourhood);
    nodes += static_cast<int32_t>(outside.count());
  }
  progress.update(0.45);

  const size_t nodeCount = static_cast<size_t>(nodes);
  g.euler.assign(nodeCount, 0);
  g.cost.assign(nodeCount, 0.0);
  for (int64_t i : middle)
    g.cost[g.nodeOfVoxel[i]] += cost.at(i);
  progress.update(0.55);

  // One pass over the 2x2x2 blocks around lattice vertices that hold a
  // non-neighbourhood voxel (all-neighbourhood blocks belong to one node and
  // add nothing that the labelling needs). Block voxel (dx, dy, dz) is at bit
  // dx + 2 dy + 4 dz; the vertex owns its vertex cell, its +x, +y, +z edges,
  // the three faces between them and the cube (1, 1, 1).
  struct Cell
  {
    int sign;
    std::vector<int> voxels; // block positions containing the cell
  };
  std::vector<Cell> cells;
  {
    auto pos = [](int dx, int dy, int dz) { return dx + 2 * dy + 4 * dz; };
    Cell vertex{ +1, {} };
    for (int p = 0; p < 8; ++p)
      vertex.voxels.push_back(p);
    cells.push_back(vertex);
    for (int axis = 0; axis < 3; ++axis) // edges: the voxels on the + side of the axis
    {
      Cell e{ -1, {} };
      for (int p = 0; p < 8; ++p)
        if ((p >> axis) & 1)
          e.voxels.push_back(p);
      cells.push_back(e);
    }
    for (int a = 0; a < 3; ++a) // faces spanned by two axes
      for (int b = a + 1; b < 3; ++b)
      {
        Cell f{ +1, {} };
        for (int p = 0; p < 8; ++p)
          if (((p >> a) & 1) && ((p >> b) & 1))
            f.voxels.push_back(p);
        cells.push_back(f);
      }
    cells.push_back({ -1, { pos(1, 1, 1) } });
  }

  // The voxels in chunks, in parallel: each chunk sums its own Euler
  // characteristics (a count per node, so chunks are few: 4 per thread, for
  // progress) and collects its own edges, and joins the graph's as it ends.
  // The sums are integers and the edges are sorted and made unique, so the
  // graph does not depend on the chunks or the threads.
  const int64_t rankSign = ranks.reversed ? -1 : 1;
  const int64_t listed = static_cast<int64_t>(nonNeighbourhood.size());
  const int64_t chunks = std::max<int64_t>(1, std::min<int64_t>((listed + 65535) / 65536, 4 * workerCount()));
  std::vector<uint64_t> pairs;
  std::mutex gathering;
  parallelForEach(chunks, progress.sub(0.55, 0.95), [&](int64_t chunk, const ProgressRange&) {
    std::vector<int64_t> euler(nodeCount, 0);
    EdgeCollector edges;
    const size_t first = static_cast<size_t>(listed * chunk / chunks);
    const size_t last = static_cast<size_t>(listed * (chunk + 1) / chunks);
    for (size_t n = first; n < last; ++n)
    {
      const int64_t v = nonNeighbourhood[n];
      const int64_t x = v % d.nx, y = (v / d.nx) % d.ny, z = v / (d.nx * d.ny);
      for (int corner = 0; corner < 8; ++corner)
      {
        // Lattice vertex (i, j, k); v sits at block position 7 - corner.
        const int64_t i = x + (corner & 1), j = y + ((corner >> 1) & 1), k = z + ((corner >> 2) & 1);
        // The block is handled by its first non-neighbourhood voxel: skip it
        // as soon as one comes before v (most blocks of a solid region).
        bool earlier = false;
        for (int p = 0; p < 7 - corner && !earlier; ++p)
        {
          const int64_t xx = i - 1 + (p & 1), yy = j - 1 + ((p >> 1) & 1), zz = k - 1 + ((p >> 2) & 1);
          earlier = d.contains(xx, yy, zz) && classes[d.index(xx, yy, zz)] != kNeighbourhood;
        }
        if (earlier)
          continue;
        std::array<int32_t, 8> blockNode;
        std::array<int, 8> blockRank;
        int firstNonNeighbourhood = -1;
        for (int p = 0; p < 8; ++p)
        {
          const int64_t xx = i - 1 + (p & 1), yy = j - 1 + ((p >> 1) & 1), zz = k - 1 + ((p >> 2) & 1);
          if (d.contains(xx, yy, zz))
          {
            const int64_t u = d.index(xx, yy, zz);
            blockNode[p] = g.nodeOfVoxel.at(xx, yy, zz);
            blockRank[p] = ranks.of(classes[u]);
            if (firstNonNeighbourhood < 0 && classes[u] != kNeighbourhood)
              firstNonNeighbourhood = p;
          }
          else
          {
            blockNode[p] = g.outsideNode;
            blockRank[p] = ranks.of(kNeighbourhood);
          }
        }
        if (firstNonNeighbourhood != 7 - corner)
          continue; // another voxel of this block handles it
        for (const Cell& cell : cells)
        {
          int top = cell.voxels.front();
          for (int p : cell.voxels)
            if (blockRank[p] > blockRank[top])
              top = p;
          const int32_t owner = blockNode[top];
          euler[owner] += rankSign * cell.sign;
          for (int p : cell.voxels)
            if (blockNode[p] != owner)
              edges.add(owner, blockNode[p]);
        }
      }
    }
    const std::vector<uint64_t>& found = edges.finish();
    std::lock_guard<std::mutex> lock(gathering);
    for (size_t s = 0; s < nodeCount; ++s)
      g.euler[s] += euler[s];
    pairs.insert(pairs.end(), found.begin(), found.end());
  });
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());

  // Compressed adjacency, both directions.
  g.offsets.assign(nodeCount + 1, 0);
  for (uint64_t e : pairs)
  {
    ++g.offsets[(e >> 32) + 1];
    ++g.offsets[(e & 0xffffffffu) + 1];
  }
  for (size_t s = 0; s < nodeCount; ++s)
    g.offsets[s + 1] += g.offsets[s];
  g.adjacency.resize(pairs.size() * 2);
  std::vector<int64_t> fill(g.offsets.begin(), g.offsets.end() - 1);
  for (uint64_t e : pairs)
  {
    const int32_t a = static_cast<int32_t>(e >> 32), b = static_cast<int32_t>(e & 0xffffffffu);
    g.adjacency[fill[a]++] = b;
    g.adjacency[fill[b]++] = a;
  }
  progress.update(1.0);
  return g;
}

} // namespace toporoot
