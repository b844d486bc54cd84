// toporoot-bench: speed and memory of the core algorithms, one JSON line each.
//   toporoot-bench [--data DIR] [--only SUBSTRING]
#include "Measurement.h"

#include "BettiNumbers.h"
#include "SimplePoint.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkImageStackReader.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <cstring>
#include <filesystem>
#include <functional>
#include <iostream>
#include <random>
#include <string>
#include <vector>

using namespace toporoot;
using toporootbench::Measurement;

namespace
{
struct Options
{
  std::string dataDir = TOPOROOT_DEFAULT_DATA_DIR;
  std::string only;
};

struct LoadedMask
{
  GridDims dims;
  std::vector<uint8_t> mask;
  std::string name;
};

bool wanted(const Options& o, const std::string& name)
{
  return o.only.empty() || name.find(o.only) != std::string::npos;
}

// The CT root crown thresholded at `threshold`, or nothing without the data.
bool loadCtMask(const Options& o, double threshold, LoadedMask& out)
{
  const std::string path = o.dataDir + "/ct-maize-root-crown";
  if (!std::filesystem::is_directory(path))
  {
    std::cerr << "toporoot-bench: " << path << " not found; skipping CT benchmarks\n";
    return false;
  }
  Measurement m("read/png-stack", "ct-maize-root-crown", 0);
  vtkNew<vtkImageStackReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int d[3];
  image->GetDimensions(d);
  out.dims = { d[0], d[1], d[2] };
  out.name = "ct-maize-root-crown";
  vtkDataArray* values = image->GetPointData()->GetScalars();
  out.mask.resize(out.dims.voxelCount());
  for (int64_t i = 0; i < out.dims.voxelCount(); ++i)
    out.mask[i] = values->GetComponent(i, 0) >= threshold ? 1 : 0;
  m.set("files", reader->GetNumberOfFiles());
  m.finish();
  return true;
}

std::vector<NeighbourhoodCode> randomCodes(size_t count)
{
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> density(0.05, 0.95);
  std::vector<NeighbourhoodCode> codes(count);
  for (auto& code : codes)
  {
    std::bernoulli_distribution bit(density(rng));
    code = 0;
    for (int b = 0; b < 27; ++b)
      code |= (bit(rng) ? 1u : 0u) << b;
  }
  return codes;
}

// Codes of the voxels a thinning or inflation actually tests: shape voxels
// with a background neighbour, and background voxels next to the shape.
std::vector<NeighbourhoodCode> boundaryCodes(const LoadedMask& m)
{
  std::vector<NeighbourhoodCode> codes;
  const GridDims& d = m.dims;
  for (int64_t z = 1; z + 1 < d.nz; ++z)
    for (int64_t y = 1; y + 1 < d.ny; ++y)
      for (int64_t x = 1; x + 1 < d.nx; ++x)
      {
        const NeighbourhoodCode c = interiorNeighbourhoodCode(m.mask.data(), d, d.index(x, y, z));
        if (c != 0 && c != neighbourhood::kAll)
          codes.push_back(c);
      }
  return codes;
}

void simplePointRate(const std::string& name, const std::string& input,
  const std::vector<NeighbourhoodCode>& codes, Connectivity c)
{
  // Repeat until at least half a second has passed, for a stable rate.
  Measurement m(name, input, 0);
  int64_t tests = 0, simple = 0;
  do
  {
    for (NeighbourhoodCode code : codes)
      simple += isSimplePoint(code, c);
    tests += static_cast<int64_t>(codes.size());
  } while (m.seconds() < 0.5);
  const double seconds = m.seconds();
  m.set("connectivity", static_cast<int>(c));
  m.set("distinct_neighbourhoods", static_cast<double>(codes.size()));
  m.set("tests", static_cast<double>(tests));
  m.set("simple_fraction", static_cast<double>(simple) / tests);
  m.set("tests_per_second", tests / seconds);
  m.finish();
}

void bettiOf(const LoadedMask& mask, Connectivity c)
{
  Measurement m("betti", mask.name + " (threshold 15)", mask.dims.voxelCount());
  const BettiNumbers b = computeBettiNumbers(mask.mask.data(), mask.dims, c);
  m.set("connectivity", static_cast<int>(c));
  m.set("b0", b.b0);
  m.set("b1", b.b1);
  m.set("b2", b.b2);
  m.set("euler", b.euler);
  m.finish();
}
} // namespace

int main(int argc, char** argv)
{
  Options o;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--data") && i + 1 < argc)
      o.dataDir = argv[++i];
    else if (!std::strcmp(argv[i], "--only") && i + 1 < argc)
      o.only = argv[++i];
    else
    {
      std::cerr << "usage: toporoot-bench [--data DIR] [--only SUBSTRING]\n";
      return 2;
    }
  }

  if (wanted(o, "simple-point"))
  {
    const auto codes = randomCodes(1 << 20);
    for (Connectivity c : { Connectivity::TwentySix, Connectivity::Six })
      simplePointRate("simple-point/random", "2^20 random neighbourhoods", codes, c);
  }
  LoadedMask ct;
  const bool needCt = wanted(o, "betti") || wanted(o, "simple-point");
  if (needCt && loadCtMask(o, 15, ct))
  {
    if (wanted(o, "simple-point"))
    {
      const auto codes = boundaryCodes(ct);
      for (Connectivity c : { Connectivity::TwentySix, Connectivity::Six })
        simplePointRate("simple-point/ct-boundary", "ct-maize-root-crown boundary voxels", codes, c);
    }
    if (wanted(o, "betti"))
      for (Connectivity c : { Connectivity::TwentySix, Connectivity::Six })
        bettiOf(ct, c);
  }
  return 0;
}
