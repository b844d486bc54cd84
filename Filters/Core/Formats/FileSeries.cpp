#include "FileSeries.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>

namespace fs = std::filesystem;

namespace toporoot
{

bool naturalLess(const std::string& a, const std::string& b)
{
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size())
  {
    const bool da = std::isdigit(static_cast<unsigned char>(a[i])) != 0;
    const bool db = std::isdigit(static_cast<unsigned char>(b[j])) != 0;
    if (da && db)
    {
      size_t ie = i, je = j;
      while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie])))
        ++ie;
      while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je])))
        ++je;
      // Compare numerically without overflow: skip leading zeros, then length, then digits.
      size_t ia = i, jb = j;
      while (ia + 1 < ie && a[ia] == '0')
        ++ia;
      while (jb + 1 < je && b[jb] == '0')
        ++jb;
      if (ie - ia != je - jb)
        return ie - ia < je - jb;
      const int c = a.compare(ia, ie - ia, b, jb, je - jb);
      if (c != 0)
        return c < 0;
      i = ie;
      j = je;
      continue;
    }
    if (a[i] != b[j])
      return a[i] < b[j];
    ++i;
    ++j;
  }
  if (a.size() - i != b.size() - j)
    return a.size() - i < b.size() - j;
  return a < b; // equal up to zero padding: fall back to plain order
}

bool wildcardMatch(const std::string& pattern, const std::string& name)
{
  // Iterative matcher with backtracking to the last '*'.
  size_t p = 0, n = 0, star = std::string::npos, mark = 0;
  while (n < name.size())
  {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == name[n]))
    {
      ++p;
      ++n;
    }
    else if (p < pattern.size() && pattern[p] == '*')
    {
      star = p++;
      mark = n;
    }
    else if (star != std::string::npos)
    {
      p = star + 1;
      n = ++mark;
    }
    else
    {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*')
    ++p;
  return p == pattern.size();
}

bool isWildcardPattern(const std::string& path)
{
  const std::string name = fs::path(path).filename().string();
  return name.find_first_of("*?") != std::string::npos;
}

std::string fileExtension(const std::string& path)
{
  std::string name = fs::path(path).filename().string();
  std::transform(name.begin(), name.end(), name.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const auto endsWith = [&](const std::string& s) {
    return name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0;
  };
  if (endsWith(".nii.gz"))
    return ".nii.gz";
  const size_t dot = name.rfind('.');
  return dot == std::string::npos || dot == 0 ? std::string() : name.substr(dot);
}

std::vector<std::string> listSeries(
  const std::string& directoryOrPattern, const std::vector<std::string>& extensions)
{
  fs::path directory = directoryOrPattern;
  std::string pattern = "*";
  if (isWildcardPattern(directoryOrPattern))
  {
    pattern = directory.filename().string();
    directory = directory.parent_path();
    if (directory.empty())
      directory = ".";
  }
  std::error_code ec;
  if (!fs::is_directory(directory, ec))
  {
    throw std::runtime_error("Directory '" + directory.string() + "' does not exist.");
  }
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(directory, ec))
  {
    if (!entry.is_regular_file(ec))
      continue;
    const std::string name = entry.path().filename().string();
    const std::string ext = fileExtension(name);
    if (std::find(extensions.begin(), extensions.end(), ext) == extensions.end())
      continue;
    if (wildcardMatch(pattern, name))
      files.push_back(name);
  }
  if (ec)
  {
    throw std::runtime_error("Cannot list directory '" + directory.string() + "': " + ec.message());
  }
  std::sort(files.begin(), files.end(), naturalLess);
  for (auto& f : files)
    f = (directory / f).string();
  return files;
}

} // namespace toporoot
