// The samples of a batch: what a folder or list file holds, and shards of them.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace toporootcli
{

struct Sample
{
  std::string name;
  std::string path;
};

/// The samples of a folder (each sub-folder of slices and each 3D image file;
/// .raw/.zraw beside .mhd are data, not samples) or of a list file (one path
/// per line, relative to the list's folder; '#' starts a comment). Sorted by
/// name, which must be unique: the order of every table. RunError otherwise.
std::vector<Sample> findSamples(const std::string& input);

/// Where a sample's corrections by hand are kept: <name>.edits.json in the
/// folder that holds the sample (whether or not the file exists).
std::string editsFileOf(const Sample& sample);

/// "i/n" with 1 <= i <= n (UsageError otherwise).
std::pair<int, int> parseShard(const std::string& text);

} // namespace toporootcli
