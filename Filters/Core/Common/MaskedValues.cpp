#include "MaskedValues.h"

namespace toporoot
{

MaskedValues::MaskedValues(const uint8_t* mask, const GridDims& dims)
  : Dims(dims)
{
  const int64_t n = dims.voxelCount();
  const size_t words = static_cast<size_t>((n + 63) / 64);
  this->Bits.assign(words, 0);
  this->Before.assign(words, 0);
  int64_t count = 0;
  for (size_t w = 0; w < words; ++w)
  {
    this->Before[w] = count;
    const int64_t first = static_cast<int64_t>(w) * 64;
    const int64_t last = std::min<int64_t>(first + 64, n);
    uint64_t bits = 0;
    for (int64_t i = first; i < last; ++i)
      bits |= static_cast<uint64_t>(mask[i] != 0) << (i - first);
    this->Bits[w] = bits;
    count += __builtin_popcountll(bits);
  }
  this->Values.assign(static_cast<size_t>(count), 0.0f);
}

} // namespace toporoot
