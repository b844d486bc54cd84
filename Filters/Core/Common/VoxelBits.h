// One bit per voxel of a grid, an eighth of a byte mask: the fronts'
// "queued" marks, the simplification's shape while its candidates are made.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace toporoot
{

class VoxelBits
{
public:
  explicit VoxelBits(int64_t voxels)
    : Words(static_cast<size_t>((voxels + 63) / 64), 0)
  {
  }
  /// The voxels where `mask` is nonzero.
  static VoxelBits of(const std::vector<uint8_t>& mask)
  {
    VoxelBits bits(static_cast<int64_t>(mask.size()));
    for (size_t i = 0; i < mask.size(); ++i)
      if (mask[i])
        bits.Words[i >> 6] |= uint64_t(1) << (i & 63);
    return bits;
  }
  bool test(int64_t i) const { return (this->Words[static_cast<size_t>(i >> 6)] >> (i & 63)) & 1u; }
  void set(int64_t i, bool on)
  {
    const uint64_t bit = uint64_t(1) << (i & 63);
    uint64_t& word = this->Words[static_cast<size_t>(i >> 6)];
    word = on ? (word | bit) : (word & ~bit);
  }

private:
  std::vector<uint64_t> Words;
};

} // namespace toporoot
