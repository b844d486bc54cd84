#include "BatchSamples.h"

#include "StrictNumbers.h"

#include "CommandLine.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace toporootcli
{
namespace
{
namespace fs = std::filesystem;

bool isImageFile(const fs::path& p)
{
  std::string name = p.filename().string();
  for (char& c : name)
    c = static_cast<char>(std::tolower(c));
  for (const char* ext : { ".mha", ".mhd", ".nrrd", ".nhdr", ".nii", ".nii.gz", ".vti", ".tif", ".tiff" })
  {
    const std::string e = ext;
    if (name.size() > e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0)
      return true;
  }
  return false;
}

std::string sampleName(const fs::path& p)
{
  std::string name = p.filename().string();
  if (name.empty())
    name = p.parent_path().filename().string();
  for (const char* ext : { ".nii.gz", ".mha", ".mhd", ".nrrd", ".nhdr", ".nii", ".vti", ".tiff", ".tif" })
  {
    const std::string e = ext;
    if (name.size() > e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0)
      return name.substr(0, name.size() - e.size());
  }
  return name;
}
} // namespace

std::vector<Sample> findSamples(const std::string& input)
{
  std::vector<Sample> samples;
  std::error_code ec;
  if (fs::is_directory(input, ec))
  {
    for (const auto& entry : fs::directory_iterator(input, ec))
    {
      const std::string file = entry.path().filename().string();
      if (file.empty() || file[0] == '.')
        continue;
      if (entry.is_directory() || (entry.is_regular_file() && isImageFile(entry.path())))
        samples.push_back({ sampleName(entry.path()), entry.path().string() });
    }
    if (ec)
      throw RunError("cannot list the folder '" + input + "': " + ec.message() + ".");
  }
  else if (fs::is_regular_file(input, ec))
  {
    std::ifstream list(input);
    if (!list)
      throw RunError("cannot read the list '" + input + "'.");
    const fs::path base = fs::path(input).parent_path();
    std::string line;
    while (std::getline(list, line))
    {
      const size_t hash = line.find('#');
      if (hash != std::string::npos)
        line.erase(hash);
      line.erase(0, line.find_first_not_of(" \t\r"));
      line.erase(line.find_last_not_of(" \t\r") + 1);
      if (line.empty())
        continue;
      const fs::path p = fs::path(line).is_absolute() ? fs::path(line) : base / line;
      samples.push_back({ sampleName(p), p.string() });
    }
  }
  else
    throw RunError("'" + input + "' is neither a folder of samples nor a list file.");
  std::sort(samples.begin(), samples.end(), [](const Sample& a, const Sample& b) { return a.name < b.name; });
  for (size_t i = 1; i < samples.size(); ++i)
    if (samples[i].name == samples[i - 1].name)
      throw RunError("two samples are named '" + samples[i].name + "' ('" + samples[i - 1].path + "' and '" +
        samples[i].path + "'); sample names must be unique.");
  if (samples.empty())
    throw RunError("'" + input + "' holds no samples (sub-folders of slices or 3D image files).");
  return samples;
}

std::pair<int, int> parseShard(const std::string& text)
{
  const size_t slash = text.find('/');
  int64_t i = 0, n = 0;
  const bool read = slash != std::string::npos && toporoot::parseInteger(text.substr(0, slash), i) &&
    toporoot::parseInteger(text.substr(slash + 1), n);
  if (!read || n < 1 || n > 1000000 || i < 1 || i > n)
    throw UsageError("--shard must be i/n with 1 <= i <= n (e.g. 3/8), not '" + text + "'.");
  return { static_cast<int>(i), static_cast<int>(n) };
}

std::string editsFileOf(const Sample& sample)
{
  fs::path p(sample.path);
  if (!p.has_filename()) // a folder of slices given with a trailing '/'
    p = p.parent_path();
  return (p.parent_path() / (sample.name + ".edits.json")).string();
}

} // namespace toporootcli
