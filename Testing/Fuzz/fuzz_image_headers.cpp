// Our own header checks of MetaImage, NIfTI, NRRD, PNG, TIFF, VTK XML and legacy VTK files
// (the first byte picks the format), which stand before the ITK, VTK and libpng
// readers: they must return a sentence or "", never crash, hang or allocate
// by a declared size.
#include "VolumeFileChecks.h"

#include "FuzzFile.h"

#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  if (size == 0)
    return 0;
  static const char* kExtensions[] = { ".mha", ".mhd", ".nii", ".nrrd", ".nhdr", ".png", ".hdr", ".vti", ".vtp", ".vtk",
    ".nii.gz", ".tif" };
  const std::string ext = kExtensions[data[0] % (sizeof(kExtensions) / sizeof(kExtensions[0]))];
  // A detached header may name "data.raw" beside it: the next bytes are one.
  fuzzFile("data.raw", data + 1, (size - 1) / 2);
  const std::string path = fuzzFile("image" + ext, data + 1, size - 1);
  const std::string problem = toporoot::checkImageFile(path);
  for (char c : problem)
    if (static_cast<unsigned char>(c) < 0x20)
      __builtin_trap(); // a sentence, not raw bytes of the file
  return 0;
}
