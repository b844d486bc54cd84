// The image inputs of the command line, through vtkImageStackReader and the
// ITK, VTK and libpng readers behind our header checks: `toporoot betti` on
// one file, or on a folder of two PNG slices, and `toporoot nested` on a
// nesting-index image. The first byte picks the format (the order of
// fuzz_image_headers, so its seeds serve here too) and, in its high bit,
// the command.
#include "FuzzCommandLine.h"
#include "FuzzFile.h"

#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  if (size == 0)
    return 0;
  static const char* kExtensions[] = { ".mha", ".mhd", ".nii", ".nrrd", ".nhdr", ".png", ".hdr", ".vti",
    ".vtp", ".vtk", ".nii.gz", ".tif", "stack" };
  constexpr unsigned kFormats = sizeof(kExtensions) / sizeof(kExtensions[0]);
  const std::string ext = kExtensions[(data[0] & 0x7f) % kFormats];
  const bool nested = (data[0] & 0x80) != 0;
  ++data;
  --size;
  std::string input;
  if (ext == "stack")
  {
    // Two slices: the first half and the second.
    std::filesystem::remove_all(fuzzFolder() + "/stack");
    fuzzFile("stack/0000.png", data, size / 2);
    fuzzFile("stack/0001.png", data + size / 2, size - size / 2);
    input = fuzzFolder() + "/stack";
  }
  else
  {
    // A detached header may name "data.raw" beside it: the first half is one.
    fuzzFile("data.raw", data, size / 2);
    input = fuzzFile("image" + ext, data, size);
  }
  const std::string out = fuzzOutputFolder(fuzzFolder() + "/out");
  if (nested)
    fuzzCommandLine({ "nested", input, "--out", out + "/nest.vti", "--table", out + "/shapes.csv",
      "--time-limit", "2", "--no-progress" },
      data, size);
  else
    fuzzCommandLine({ "betti", input, "--threshold", "1", "--no-progress" },
      data, size);
  return 0;
}
