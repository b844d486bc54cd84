// A value per voxel of a grid where most voxels share one value: the grid is
// cut into 4x4x4 blocks, and only blocks that were written hold their values.
// The simplification's node map is one (the background node covers about 98 %
// of a root scan): 0.1 to 0.25 bytes per voxel instead of 4.
#pragma once

#include "Grid.h"
#include "VoxelArray.h"

#include <cstdint>
#include <algorithm>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

namespace toporoot
{

template <typename T>
class SparseVoxelMap
{
public:
  SparseVoxelMap() = default;
  /// Every voxel `background` until written.
  SparseVoxelMap(const GridDims& dims, T background)
    : Dims(dims)
    , Bx((dims.nx + kEdge - 1) / kEdge)
    , By((dims.ny + kEdge - 1) / kEdge)
    , Bz((dims.nz + kEdge - 1) / kEdge)
    , Background(background)
    , Slots(static_cast<size_t>(Bx * By * Bz), kUnstored)
  {
  }

  const GridDims& dims() const { return this->Dims; }
  int64_t size() const { return this->Dims.voxelCount(); }

  T at(int64_t x, int64_t y, int64_t z) const
  {
    const int32_t slot = this->Slots[this->blockOf(x, y, z)];
    return slot == kUnstored ? this->Background : this->blockValues(slot)[offsetIn(x, y, z)];
  }
  T operator[](int64_t index) const
  {
    const auto c = this->Dims.coordinates(index);
    return this->at(c[0], c[1], c[2]);
  }

  /// Writing the background into a block never written stores nothing.
  void set(int64_t x, int64_t y, int64_t z, T value)
  {
    int32_t& slot = this->Slots[this->blockOf(x, y, z)];
    if (slot == kUnstored)
    {
      if (value == this->Background)
        return;
      slot = this->store();
    }
    this->blockValues(slot)[offsetIn(x, y, z)] = value;
  }
  void set(int64_t index, T value)
  {
    const auto c = this->Dims.coordinates(index);
    this->set(c[0], c[1], c[2], value);
  }
  /// Voxels x0..x1 of row (y, z).
  void setRun(int64_t x0, int64_t x1, int64_t y, int64_t z, T value)
  {
    for (int64_t x = x0; x <= x1; ++x)
      this->set(x, y, z, value);
  }

  /// The value of the voxels of blocks never written (those of stored blocks
  /// keep theirs).
  void setBackground(T value) { this->Background = value; }
  T background() const { return this->Background; }

  /// visit(index, value) for every voxel, in index order.
  template <typename Visit>
  void forEachVoxel(Visit&& visit) const
  {
    for (int64_t z = 0; z < this->Dims.nz; ++z)
      for (int64_t y = 0; y < this->Dims.ny; ++y)
      {
        int64_t index = this->Dims.index(0, y, z);
        for (int64_t bx = 0; bx < this->Bx; ++bx)
        {
          const int32_t slot = this->Slots[this->blockOf(bx * kEdge, y, z)];
          const int64_t end = std::min<int64_t>(this->Dims.nx, (bx + 1) * kEdge);
          const T* row = slot == kUnstored ? nullptr : this->blockValues(slot) + offsetIn(0, y, z);
          for (int64_t x = bx * kEdge; x < end; ++x, ++index)
            visit(index, row ? row[x - bx * kEdge] : this->Background);
        }
      }
  }

  /// All values in a plain array (for a caller that wants them per voxel).
  VoxelArray<T> dense() const
  {
    VoxelArray<T> out = VoxelArray<T>::uninitialised(static_cast<size_t>(this->size()));
    this->forEachVoxel([&](int64_t i, T v) { out[static_cast<size_t>(i)] = v; });
    return out;
  }

  int64_t storedBlocks() const { return this->Stored; }
  /// Memory held, in bytes.
  size_t bytes() const
  {
    return this->Slots.capacity() * sizeof(int32_t) + this->Chunks.size() * kChunkBlocks * kBlock * sizeof(T);
  }

private:
  static constexpr int64_t kEdge = 4; // a block is kEdge^3 voxels
  static constexpr size_t kBlock = kEdge * kEdge * kEdge;
  static constexpr int32_t kUnstored = -1;
  // Stored blocks live in chunks of 4096 (256 KiB of int32): no buffer is
  // ever copied to grow, and at most one chunk is part empty.
  static constexpr int kChunkBits = 12;
  static constexpr size_t kChunkBlocks = size_t(1) << kChunkBits;

  size_t blockOf(int64_t x, int64_t y, int64_t z) const
  {
    return static_cast<size_t>((x >> 2) + this->Bx * ((y >> 2) + this->By * (z >> 2)));
  }
  static size_t offsetIn(int64_t x, int64_t y, int64_t z)
  {
    return static_cast<size_t>((x & 3) | ((y & 3) << 2) | ((z & 3) << 4));
  }
  T* blockValues(int32_t slot) const
  {
    return this->Chunks[static_cast<size_t>(slot) >> kChunkBits].get() +
      (static_cast<size_t>(slot) & (kChunkBlocks - 1)) * kBlock;
  }
  int32_t store()
  {
    if (this->Stored == std::numeric_limits<int32_t>::max())
      throw std::length_error("too many stored blocks in a sparse voxel map");
    const int32_t slot = this->Stored++;
    if ((static_cast<size_t>(slot) & (kChunkBlocks - 1)) == 0)
      this->Chunks.emplace_back(new T[kChunkBlocks * kBlock]);
    T* values = this->blockValues(slot);
    std::fill(values, values + kBlock, this->Background);
    return slot;
  }

  GridDims Dims;
  int64_t Bx = 0, By = 0, Bz = 0;
  T Background{};
  std::vector<int32_t> Slots;
  std::vector<std::unique_ptr<T[]>> Chunks;
  int32_t Stored = 0;
};

} // namespace toporoot
