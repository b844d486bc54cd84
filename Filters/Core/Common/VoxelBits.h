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
    return of(mask.data(), static_cast<int64_t>(mask.size()));
  }
  static VoxelBits of(const uint8_t* mask, int64_t voxels)
  {
    VoxelBits bits(voxels);
    for (int64_t i = 0; i < voxels; ++i)
      if (mask[i])
        bits.Words[static_cast<size_t>(i >> 6)] |= uint64_t(1) << (i & 63);
    return bits;
  }
  /// Calls f(i) for every set voxel, in increasing order; empty words are
  /// skipped 64 voxels at a time (a root crown sets a few per cent).
  template <typename F>
  void forEachSet(F&& f) const
  {
    for (size_t w = 0; w < this->Words.size(); ++w)
      for (uint64_t word = this->Words[w]; word != 0; word &= word - 1)
        f(static_cast<int64_t>(w * 64 + static_cast<size_t>(__builtin_ctzll(word))));
  }
  bool test(int64_t i) const { return (this->Words[static_cast<size_t>(i >> 6)] >> (i & 63)) & 1u; }
  /// Whether any voxel is set (stops at the first word that holds one).
  bool any() const
  {
    for (uint64_t word : this->Words)
      if (word != 0)
        return true;
    return false;
  }
  /// How many voxels are set.
  int64_t count() const
  {
    int64_t n = 0;
    for (uint64_t word : this->Words)
      n += __builtin_popcountll(word);
    return n;
  }
  /// Voxels i, i + 1 and i + 2 as bits 0, 1 and 2 (a row of a 3 x 3 x 3
  /// neighbourhood in one or two word reads); i + 2 must be in the grid.
  uint32_t threeFrom(int64_t i) const
  {
    const size_t w = static_cast<size_t>(i >> 6);
    const int offset = static_cast<int>(i & 63);
    uint64_t bits = this->Words[w] >> offset;
    if (offset > 61)
      bits |= this->Words[w + 1] << (64 - offset);
    return static_cast<uint32_t>(bits & 7u);
  }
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
