#include "HugePages.h"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#if defined(__linux__) && defined(__GLIBC__)
#include <unistd.h>
#endif

namespace toporootcli
{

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
