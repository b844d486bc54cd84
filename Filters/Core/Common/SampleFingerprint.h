// A short name for an image's content, so that an edits file made on one
// sample is refused on another: equal for the same voxels read from any copy
// of the file, different for other voxels (always for one changed word of
// eight bytes; otherwise but for a chance of about 2^-64), another size,
// spacing or voxel type. Not cryptographic: it guards against mistakes.
#pragma once

#include <cstddef>
#include <string>

namespace toporoot
{

/// 16 hex digits: a 64-bit hash over the dimensions, the spacing, the voxel
/// type's name and the voxels' bytes, eight at a time, each word folded in
/// through MurmurHash3's finaliser.
std::string sampleFingerprint(const void* voxels, size_t bytes, const int dims[3], const double spacing[3],
  const std::string& voxelType);

/// The same hash of any bytes (a file's content).
std::string contentFingerprint(const void* bytes, size_t size);

} // namespace toporoot
