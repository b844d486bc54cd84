// Our strict reading of a TIFF file's structure (classic TIFF and BigTIFF)
// before ITK's TIFF reader sees it. That reader sizes every page by the
// first one: a second page without BitsPerSample (so 1 bit, by default)
// overflowed its scanline buffer. Each page must be a single-component
// image of 8, 16, 32 or 64 bits, with its strips or tiles inside the file,
// and every page must match the first.
#pragma once

#include <string>

namespace toporoot
{

/// "" when the TIFF may be handed to ITK, else one sentence naming the file and
/// the problem (pages counted from 1).
std::string checkTiffFile(const std::string& path);

} // namespace toporoot
