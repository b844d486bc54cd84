#include "BettiNumbers.h"

#include "Parallel.h"

#include "ConnectedComponents.h"

#include <array>
#include <future>

namespace toporoot
{

std::string BettiNumbers::toString() const
{
  return "b0=" + std::to_string(b0) + " b1=" + std::to_string(b1) +
    " b2=" + std::to_string(b2) + " chi=" + std::to_string(euler);
}

namespace
{
// Each lattice vertex (i, j, k), i in [0, nx], owns the cells of the complex
// that start there; which of them exist depends only on the 2x2x2 voxels
// (i-1+dx, j-1+dy, k-1+dz), dx, dy, dz in {0, 1}, packed as bit dx + 2dy + 4dz.
// Summing the signed counts of owned cells over all vertices gives chi.
constexpr int bit(int dx, int dy, int dz)
{
  return 1 << (dx + 2 * dy + 4 * dz);
}

// Closed cubes: a cell exists when any voxel containing it is in the shape.
// The vertex owns itself, its +x/+y/+z edges, the three faces spanned by two of
// them, and the cube spanned by all three (voxel (i, j, k)).
constexpr int closedCubesContribution(int config)
{
  auto any = [config](int m) { return (config & m) != 0 ? 1 : 0; };
  const int hx = bit(1, 0, 0) | bit(1, 1, 0) | bit(1, 0, 1) | bit(1, 1, 1);
  const int hy = bit(0, 1, 0) | bit(1, 1, 0) | bit(0, 1, 1) | bit(1, 1, 1);
  const int hz = bit(0, 0, 1) | bit(1, 0, 1) | bit(0, 1, 1) | bit(1, 1, 1);
  const int vertex = any(0xff);
  const int edges = any(hx) + any(hy) + any(hz);
  const int faces = any(hx & hy) + any(hx & hz) + any(hy & hz);
  const int cube = any(hx & hy & hz);
  return vertex - edges + faces - cube;
}

// Complex on voxel centres: a cell exists when all its corner voxels are in the
// shape. Each cell is owned by the vertex whose block has it at the low corner
// (voxel (i-1, j-1, k-1)).
constexpr int centreComplexContribution(int config)
{
  auto all = [config](int m) { return (config & m) == m ? 1 : 0; };
  const int o = bit(0, 0, 0);
  const int x = bit(1, 0, 0), y = bit(0, 1, 0), z = bit(0, 0, 1);
  const int vertex = all(o);
  const int edges = all(o | x) + all(o | y) + all(o | z);
  const int squares = all(o | x | y | bit(1, 1, 0)) + all(o | x | z | bit(1, 0, 1)) +
    all(o | y | z | bit(0, 1, 1));
  const int cube = all(0xff);
  return vertex - edges + squares - cube;
}

template <int (*Contribution)(int)>
constexpr std::array<int8_t, 256> makeTable()
{
  std::array<int8_t, 256> t{};
  for (int c = 0; c < 256; ++c)
    t[c] = static_cast<int8_t>(Contribution(c));
  return t;
}

constexpr std::array<int8_t, 256> kClosedCubesTable = makeTable<closedCubesContribution>();
constexpr std::array<int8_t, 256> kCentreComplexTable = makeTable<centreComplexContribution>();

// Sum of vertex contributions over the vertex plane k (vertices (*, *, k)).
int64_t eulerOfVertexPlane(
  const uint8_t* mask, const GridDims& d, int64_t k, const std::array<int8_t, 256>& table)
{
  int64_t sum = 0;
  const int64_t nx = d.nx;
  for (int64_t j = 0; j <= d.ny; ++j)
  {
    // Rows (dy, dz) of the block; absent rows (outside the grid) are background.
    const uint8_t* rows[2][2];
    bool anyRow = false;
    for (int dz = 0; dz < 2; ++dz)
    {
      for (int dy = 0; dy < 2; ++dy)
      {
        const int64_t y = j - 1 + dy, z = k - 1 + dz;
        const bool inside = y >= 0 && y < d.ny && z >= 0 && z < d.nz;
        rows[dy][dz] = inside ? mask + d.index(0, y, z) : nullptr;
        anyRow = anyRow || inside;
      }
    }
    if (!anyRow)
      continue;
    auto column = [&](int64_t x) -> int {
      if (x < 0 || x >= nx)
        return 0;
      int c = 0;
      for (int dz = 0; dz < 2; ++dz)
        for (int dy = 0; dy < 2; ++dy)
          if (rows[dy][dz] && rows[dy][dz][x] != 0)
            c |= bit(0, dy, dz);
      return c;
    };
    int previous = 0; // column x = i - 1
    for (int64_t i = 0; i <= nx; ++i)
    {
      const int current = column(i);
      const int config = previous | (current << 1);
      sum += table[config];
      previous = current;
    }
  }
  return sum;
}
} // namespace

int64_t eulerCharacteristic(const uint8_t* mask, const GridDims& dims, Connectivity c)
{
  const auto& table =
    c == Connectivity::TwentySix ? kClosedCubesTable : kCentreComplexTable;
  int64_t chi = 0;
  for (int64_t k = 0; k <= dims.nz; ++k)
    chi += eulerOfVertexPlane(mask, dims, k, table);
  return chi;
}

BettiNumbers computeBettiNumbers(
  const uint8_t* mask, const GridDims& dims, Connectivity c, ProgressSink* progress)
{
  const ProgressRange range(progress, 0.0, 1.0);
  range.update(0.0);
  // The background labelling is the largest job; run it beside the others.
  auto background = std::async(workerCount() > 1 ? std::launch::async : std::launch::deferred, [&] {
    return ConnectedComponents(mask, dims, false, dualConnectivity(c), true).count();
  });
  BettiNumbers b;
  b.euler = eulerCharacteristic(mask, dims, c);
  range.update(0.3);
  b.b0 = ConnectedComponents(mask, dims, true, c, false).count();
  range.update(0.6);
  b.b2 = background.get() - 1; // all but the outer background
  b.b1 = b.b0 + b.b2 - b.euler;
  range.update(1.0);
  return b;
}

} // namespace toporoot
