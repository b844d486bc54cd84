// The skeleton and hierarchy inputs of `toporoot hierarchy`: a .vtp skeleton
// (our VTK XML check, then VTK's reader and the validation of
// vtkRootCycleBreaking), a .ply of the original TopoRoot, or an RSML file
// (our RSML reader), each through the whole architecture stage and every
// writer. The first byte picks the format. What is written must stay in
// proportion to what was read (a nested RSML once grew with the square of
// its depth).
#include "FuzzCommandLine.h"
#include "FuzzFile.h"

#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  if (size == 0)
    return 0;
  static const char* kExtensions[] = { ".vtp", ".ply", ".rsml" };
  const std::string ext = kExtensions[data[0] % 3];
  const std::string input = fuzzFile("skeleton" + ext, data + 1, size - 1);
  const std::string out = fuzzOutputFolder(fuzzFolder() + "/out");
  const FuzzCommandResult r = fuzzCommandLine({ "hierarchy", input, "--out", out + "/tree.vtp", "--traits",
    out + "/traits.csv", "--roots", out + "/roots.csv", "--system", out + "/system.csv", "--rsml",
    out + "/roots.rsml", "--format", "csv", "--no-progress" },
      data, size);
  if (r.status == 0)
  {
    uintmax_t written = 0;
    for (const auto& entry : std::filesystem::directory_iterator(out))
      written += std::filesystem::file_size(entry.path());
    if (written > 200 * size + (1 << 20))
      __builtin_trap();
  }
  return 0;
}
