#include "SampleFingerprint.h"

#include <cstdint>
#include <cstdio>
#include <cstring>

namespace toporoot
{

namespace
{
constexpr uint64_t kOffset = 14695981039346656037ull; // FNV's offset basis, as the start

// MurmurHash3's 64-bit finaliser: a bijection in which every input bit
// reaches every output bit. (A multiply alone only carries a bit upwards:
// two flips of the top bits of two words cancelled.)
uint64_t avalanche(uint64_t k)
{
  k ^= k >> 33;
  k *= 0xff51afd7ed558ccdull;
  k ^= k >> 33;
  k *= 0xc4ceb9fe1a85ec53ull;
  k ^= k >> 33;
  return k;
}

// Each word is folded in through the bijection, so two inputs of one length
// that differ in a single word always differ in the hash.
uint64_t mix(uint64_t h, const void* data, size_t bytes)
{
  const auto* p = static_cast<const unsigned char*>(data);
  size_t i = 0;
  for (; i + 8 <= bytes; i += 8)
  {
    uint64_t word;
    std::memcpy(&word, p + i, 8);
    h = avalanche(h ^ word);
  }
  uint64_t tail = 0;
  if (bytes > i)
    std::memcpy(&tail, p + i, bytes - i);
  return avalanche(h ^ tail ^ (static_cast<uint64_t>(bytes) << 56));
}

std::string hex(uint64_t h)
{
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}
} // namespace

std::string sampleFingerprint(const void* voxels, size_t bytes, const int dims[3], const double spacing[3],
  const std::string& voxelType)
{
  uint64_t h = kOffset;
  const int64_t size[3] = { dims[0], dims[1], dims[2] };
  h = mix(h, size, sizeof size);
  h = mix(h, spacing, 3 * sizeof(double));
  h = mix(h, voxelType.data(), voxelType.size());
  h = mix(h, voxels, bytes);
  return hex(h);
}

std::string contentFingerprint(const void* bytes, size_t size)
{
  return hex(mix(kOffset, bytes, size));
}

} // namespace toporoot
