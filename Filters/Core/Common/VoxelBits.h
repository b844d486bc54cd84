// One bit per voxel of a grid: the fronts' "queued" marks, an eighth of a
// byte mask.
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
