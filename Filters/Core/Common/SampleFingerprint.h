// A short name for an image's content, so that an edits file made on one
// sample is refused on another: equal for the same voxels read from any copy
// of the file, different (but for a 2^-64 chance) for other voxels, another
// size, spacing or voxel type.
#pragma once

#include <cstddef>
#include <string>

namespace toporoot
{

/// 16 hex digits: FNV-1a (64 bit) over the dimensions, the spacing, the
/// voxel type's name and the voxels' bytes, eight at a time.
std::string sampleFingerprint(const void* voxels, size_t bytes, const int dims[3], const double spacing[3],
  const std::string& voxelType);

} // namespace toporoot
