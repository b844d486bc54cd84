// Turning a directory or a wildcard pattern into an ordered list of slice files.
#pragma once

#include <string>
#include <vector>

namespace toporoot
{

/// "slice2.png" < "slice10.png": digit runs compare as numbers, the rest as text.
bool naturalLess(const std::string& a, const std::string& b);

/// True when `name` matches `pattern` with '*' (any run) and '?' (one character).
bool wildcardMatch(const std::string& pattern, const std::string& name);

/// True when the pattern's file name part contains '*' or '?'.
bool isWildcardPattern(const std::string& path);

/// Lower-case extension with the dot (".png", ".nii.gz" for gzipped NIfTI), or "".
std::string fileExtension(const std::string& path);

/// Files of a directory (or matching a wildcard pattern in one directory) whose
/// extension is one of `extensions`, in natural order. Throws
/// std::runtime_error with a readable sentence when the directory is missing.
std::vector<std::string> listSeries(
  const std::string& directoryOrPattern, const std::vector<std::string>& extensions);

} // namespace toporoot
