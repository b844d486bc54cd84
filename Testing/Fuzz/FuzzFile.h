// Fuzz targets of path-based readers: the input bytes written to a file in
// this process's own folder (/tmp/toporoot-fuzz-PID/name), read back by the
// API. A header that names "data.raw" finds the one written beside it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

inline const std::string& fuzzFolder()
{
  static const std::string folder = [] {
    const std::string f = "/tmp/toporoot-fuzz-" + std::to_string(getpid());
    std::filesystem::create_directories(f);
    return f;
  }();
  return folder;
}

/// Writes `size` bytes to <fuzzFolder>/<name> (a relative path; its folders are made).
inline std::string fuzzFile(const std::string& name, const uint8_t* data, size_t size)
{
  const std::filesystem::path path = std::filesystem::path(fuzzFolder()) / name;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary | std::ios::trunc)
    .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path.string();
}
