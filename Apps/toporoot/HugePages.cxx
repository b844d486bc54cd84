#include "HugePages.h"

#include <cstdlib>
#include <cstring>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

#if defined(__linux__) && defined(__GLIBC__)
#include <sys/stat.h>
#include <unistd.h>
#endif

namespace toporootcli
{

#if defined(__linux__) && defined(__GLIBC__) && (__GLIBC__ > 2 || __GLIBC_MINOR__ >= 35)
namespace
{
// True when /proc/self/exe is the file this code was loaded from. It is not
// when a launcher runs the program (valgrind's tool, `ld.so toporoot ...`):
// exec'ing /proc/self/exe would then start the launcher with our arguments.
// The file is that of the mapping holding this function (/proc/self/maps;
// dladdr names the main program "").
bool runningOurOwnBinary()
{
  const auto here = reinterpret_cast<uintptr_t>(&runningOurOwnBinary);
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line))
  {
    // start-end perms offset dev inode path
    std::istringstream fields(line);
    std::string range, perms, offset, device, inode, path;
    fields >> range >> perms >> offset >> device >> inode;
    std::getline(fields >> std::ws, path);
    const size_t dash = range.find('-');
    if (dash == std::string::npos || path.empty() || path[0] != '/')
      continue;
    const uintptr_t start = std::stoull(range.substr(0, dash), nullptr, 16);
    const uintptr_t end = std::stoull(range.substr(dash + 1), nullptr, 16);
    if (here < start || here >= end)
      continue;
    struct stat self, ours;
    return stat("/proc/self/exe", &self) == 0 && stat(path.c_str(), &ours) == 0 &&
      self.st_dev == ours.st_dev && self.st_ino == ours.st_ino;
  }
  return false;
}
} // namespace
#endif

void restartWithHugePages(char** argv)
{
#if defined(__linux__) && defined(__GLIBC__) && (__GLIBC__ > 2 || __GLIBC_MINOR__ >= 35)
  const char* optOut = std::getenv("TOPOROOT_HUGE_PAGES");
  if (optOut && std::strcmp(optOut, "0") == 0)
    return;
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (tunables && std::strstr(tunables, "glibc.malloc.hugetlb"))
    return; // set by the user, or by the first run of this function
  // "always [madvise] never": glibc's madvise helps unless the mode is never.
  std::ifstream mode("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string setting;
  if (!std::getline(mode, setting) || setting.find("[never]") != std::string::npos)
    return;
  if (!runningOurOwnBinary())
    return;
  std::string value = "glibc.malloc.hugetlb=1";
  if (tunables && *tunables)
    value = std::string(tunables) + ":" + value;
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0)
    return;
  execv("/proc/self/exe", argv);
  // Only reached when exec failed: keep the normal pages.
#else
  (void)argv;
#endif
}

} // namespace toporootcli
