// Per-voxel values kept only on the voxels of a mask.
#pragma once

#include "Grid.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace toporoot
{

/// A root scan's shape is about 1 % of its grid, but a float per voxel of the
/// grid is 4 bytes times all of it (265 MB for the CT crown). This stores one
/// float per voxel of the mask it was built on, found through a bit per grid
/// voxel and a running count per 64 voxels (a quarter of a byte per voxel in
/// all): the rank of voxel i is the count before its word plus the popcount
/// of the mask bits below i in the word. Voxels outside the mask read as 0.
/// The mask is read once, when building; it may change afterwards.
class MaskedValues
{
public:
  MaskedValues() = default;
  MaskedValues(const uint8_t* mask, const GridDims& dims);

  const GridDims& dims() const { return this->Dims; }
  /// Number of voxels in the mask.
  int64_t size() const { return static_cast<int64_t>(this->Values.size()); }
  bool contains(int64_t voxel) const
  {
    return (this->Bits[static_cast<size_t>(voxel >> 6)] >> (voxel & 63)) & 1u;
  }
  /// Position of a voxel of the mask among them (index order).
  int64_t rank(int64_t voxel) const
  {
    const size_t word = static_cast<size_t>(voxel >> 6);
    const uint64_t below = this->Bits[word] & ((uint64_t(1) << (voxel & 63)) - 1);
    return this->Before[word] + __builtin_popcountll(below);
  }
  /// The value of a voxel (0 outside the mask).
  float operator[](int64_t voxel) const
  {
    return this->contains(voxel) ? this->Values[static_cast<size_t>(this->rank(voxel))] : 0.0f;
  }
  /// Values of the mask's voxels, in index order.
  std::vector<float>& values() { return this->Values; }
  const std::vector<float>& values() const { return this->Values; }

private:
  GridDims Dims;
  std::vector<uint64_t> Bits;
  std::vector<int64_t> Before; // mask voxels in the words before
  std::vector<float> Values;
};

} // namespace toporoot
