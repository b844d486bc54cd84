#include "SampleFingerprint.h"

#include <cstdint>
#include <cstdio>
#include <cstring>

namespace toporoot
{

namespace
{
constexpr uint64_t kOffset = 14695981039346656037ull;
constexpr uint64_t kPrime = 1099511628211ull;

uint64_t mix(uint64_t h, const void* data, size_t bytes)
{
  const auto* p = static_cast<const unsigned char*>(data);
  size_t i = 0;
  for (; i + 8 <= bytes; i += 8)
  {
    uint64_t word;
    std::memcpy(&word, p + i, 8);
    h = (h ^ word) * kPrime;
  }
  for (; i < bytes; ++i)
    h = (h ^ p[i]) * kPrime;
  return h;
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
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

} // namespace toporoot
