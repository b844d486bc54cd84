#include "ConnectedComponents.h"

#include <cstring>
#include <limits>
#include <stdexcept>

namespace toporoot
{

namespace
{
// Index of the first byte at or after x whose (byte != 0) equals `nonzero`,
// or n. Whole zero words are skipped eight bytes at a time: most of a root
// image is empty space, and most of its foreground rows are short runs.
inline int64_t scanTo(const uint8_t* row, int64_t x, int64_t n, bool nonzero)
{
  if (nonzero)
  {
    while (x + 8 <= n)
    {
      uint64_t word;
      std::memcpy(&word, row + x, 8);
      if (word != 0)
        break;
      x += 8;
    }
  }
  while (x < n && (row[x] != 0) != nonzero)
    ++x;
  return x;
}
} // namespace

ConnectedComponents::ConnectedComponents(const GridDims& dims, bool borderJoinsOutside)
  : Dims(dims)
  , HasOutside(borderJoinsOutside)
{
  if (dims.nx <= 0 || dims.ny <= 0 || dims.nz <= 0)
  {
    throw std::invalid_argument("grid " + dims.toString() + " has no voxels");
  }
  if (dims.nx > std::numeric_limits<int32_t>::max() - 1)
  {
    throw std::invalid_argument("grid rows are too long: " + dims.toString());
  }
}

ConnectedComponents::ConnectedComponents(const uint8_t* mask, const GridDims& dims,
  bool member, Connectivity adjacency, bool borderJoinsOutside)
  : ConnectedComponents(dims, borderJoinsOutside)
{
  this->extractRuns([mask, member](int64_t offset, int64_t x, int64_t n, bool inside) {
    return scanTo(mask + offset, x, n, inside == member);
  });
  this->label(adjacency);
}

ConnectedComponents ConnectedComponents::ofValue(const uint8_t* values, const GridDims& dims,
  uint8_t value, Connectivity adjacency, bool borderJoinsOutside)
{
  ConnectedComponents c(dims, borderJoinsOutside);
  c.extractRuns([values, value](int64_t offset, int64_t x, int64_t n, bool inside) {
    const uint8_t* row = values + offset;
    while (x < n && (row[x] == value) != inside)
      ++x;
    return x;
  });
  c.label(adjacency);
  return c;
}

void ConnectedComponents::label(Connectivity adjacency)
{
  const GridDims& dims = this->Dims;
  const bool borderJoinsOutside = this->HasOutside;
  if (this->Runs.size() >= std::numeric_limits<uint32_t>::max() - 1)
  {
    throw std::length_error("too many voxel runs for one labelling");
  }
  const uint32_t outside = static_cast<uint32_t>(this->Runs.size());
  this->Parent.resize(this->Runs.size() + 1);
  for (uint32_t i = 0; i < this->Parent.size(); ++i)
  {
    this->Parent[i] = i;
  }

  const int64_t ny = dims.ny, nz = dims.nz;
  const bool full = adjacency == Connectivity::TwentySix;
  // 26-adjacent runs in neighbouring rows may touch diagonally: allow 1 voxel of slack.
  const int slack = full ? 1 : 0;
  for (int64_t z = 0; z < nz; ++z)
  {
    for (int64_t y = 0; y < ny; ++y)
    {
      const int64_t row = y + ny * z;
      if (y > 0)
        this->joinRows(row, row - 1, slack);
      if (z > 0)
      {
        this->joinRows(row, row - ny, slack);
        if (full)
        {
          if (y > 0)
            this->joinRows(row, row - ny - 1, slack);
          if (y + 1 < ny)
            this->joinRows(row, row - ny + 1, slack);
        }
      }
      if (borderJoinsOutside)
      {
        const bool borderRow = y == 0 || z == 0 || y == ny - 1 || z == nz - 1;
        for (int64_t r = this->RowStart[row]; r < this->RowStart[row + 1]; ++r)
        {
          const Run& run = this->Runs[r];
          if (borderRow || run.x0 == 0 || run.x1 == dims.nx - 1)
            this->unite(static_cast<uint32_t>(r), outside);
        }
      }
    }
  }
  this->assignLabels();
}

// scan(rowOffset, x, nx, inside): first x' >= x where membership == inside.
template <typename Scan>
void ConnectedComponents::extractRuns(Scan&& scan)
{
  const int64_t nx = this->Dims.nx;
  const int64_t rows = this->Dims.ny * this->Dims.nz;
  this->RowStart.resize(rows + 1);
  for (int64_t row = 0; row < rows; ++row)
  {
    this->RowStart[row] = static_cast<int64_t>(this->Runs.size());
    int64_t x = 0;
    while (x < nx)
    {
      const int64_t start = scan(row * nx, x, nx, true);
      if (start >= nx)
        break;
      const int64_t end = scan(row * nx, start, nx, false);
      this->Runs.push_back({ static_cast<int32_t>(start), static_cast<int32_t>(end - 1) });
      x = end;
    }
  }
  this->RowStart[rows] = static_cast<int64_t>(this->Runs.size());
}

void ConnectedComponents::joinRows(int64_t row, int64_t otherRow, int overlapSlack)
{
  int64_t i = this->RowStart[row];
  const int64_t iEnd = this->RowStart[row + 1];
  int64_t j = this->RowStart[otherRow];
  const int64_t jEnd = this->RowStart[otherRow + 1];
  while (i < iEnd && j < jEnd)
  {
    const Run& a = this->Runs[i];
    const Run& b = this->Runs[j];
    if (a.x0 <= b.x1 + overlapSlack && b.x0 <= a.x1 + overlapSlack)
    {
      this->unite(static_cast<uint32_t>(i), static_cast<uint32_t>(j));
    }
    // Advance the run that ends first; the other may still meet the next one.
    if (a.x1 < b.x1)
      ++i;
    else
      ++j;
  }
}

uint32_t ConnectedComponents::find(uint32_t node)
{
  while (this->Parent[node] != node)
  {
    this->Parent[node] = this->Parent[this->Parent[node]];
    node = this->Parent[node];
  }
  return node;
}

void ConnectedComponents::unite(uint32_t a, uint32_t b)
{
  a = this->find(a);
  b = this->find(b);
  if (a == b)
    return;
  // The larger index points at the smaller: the outside node (last) never
  // becomes a root unless it is alone, and labels follow voxel order.
  if (a < b)
    this->Parent[b] = a;
  else
    this->Parent[a] = b;
}

void ConnectedComponents::assignLabels()
{
  const size_t runCount = this->Runs.size();
  const uint32_t outside = static_cast<uint32_t>(runCount);
  std::vector<int32_t> rootLabel(runCount + 1, -1);
  int32_t next = 0;
  if (this->HasOutside)
  {
    rootLabel[this->find(outside)] = next++;
  }
  this->RunLabel.resize(runCount);
  for (size_t r = 0; r < runCount; ++r)
  {
    const uint32_t root = this->find(static_cast<uint32_t>(r));
    if (rootLabel[root] < 0)
      rootLabel[root] = next++;
    this->RunLabel[r] = rootLabel[root];
  }
  this->Count = next;
}

std::vector<int32_t> ConnectedComponents::labels() const
{
  std::vector<int32_t> out(static_cast<size_t>(this->Dims.voxelCount()), -1);
  this->paintLabels(out.data(), 0);
  return out;
}

void ConnectedComponents::paintLabels(int32_t* out, int32_t offset) const
{
  const int64_t rows = this->Dims.ny * this->Dims.nz;
  for (int64_t row = 0; row < rows; ++row)
  {
    int32_t* line = out + row * this->Dims.nx;
    for (int64_t r = this->RowStart[row]; r < this->RowStart[row + 1]; ++r)
    {
      for (int32_t x = this->Runs[r].x0; x <= this->Runs[r].x1; ++x)
        line[x] = this->RunLabel[r] + offset;
    }
  }
}

void ConnectedComponents::paintLabels(SparseVoxelMap<int32_t>& out, int32_t offset) const
{
  const int64_t rows = this->Dims.ny * this->Dims.nz;
  for (int64_t row = 0; row < rows; ++row)
  {
    const int64_t y = row % this->Dims.ny, z = row / this->Dims.ny;
    for (int64_t r = this->RowStart[row]; r < this->RowStart[row + 1]; ++r)
      out.setRun(this->Runs[r].x0, this->Runs[r].x1, y, z, this->RunLabel[r] + offset);
  }
}

std::vector<int64_t> ConnectedComponents::sizes() const
{
  std::vector<int64_t> out(static_cast<size_t>(this->Count), 0);
  for (size_t r = 0; r < this->Runs.size(); ++r)
  {
    out[this->RunLabel[r]] += this->Runs[r].x1 - this->Runs[r].x0 + 1;
  }
  return out;
}

} // namespace toporoot
