// toporoot-bench: speed and memory of the core algorithms, one JSON line each.
//   toporoot-bench [--data DIR] [--only SUBSTRING]
#include "Measurement.h"

#include "BettiNumbers.h"
#include "CurveSkeleton.h"
#include "DistanceTransform.h"
#include "Parallel.h"
#include "RootRasterizer.h"
#include "SyntheticRootSystem.h"
#include "Histogram.h"
#include "HollowStemFill.h"
#include "RootPhantom.h"
#include "SimplePoint.h"
#include "TopologicalSimplification.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkImageStackReader.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <algorithm>
#include <chrono>
#include <cmath>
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

struct LoadedImage
{
  std::string name;
  GridDims dims;
  double spacing[3] = { 1, 1, 1 };
  std::vector<float> values;
};

bool wanted(const Options& o, const std::string& name)
{
  return o.only.empty() || name.find(o.only) != std::string::npos;
}

// A data set of ../shared/data as float intensities, or nothing without it.
bool loadImage(const Options& o, const std::string& relative, LoadedImage& out)
{
  const std::string path = o.dataDir + "/" + relative;
  if (!std::filesystem::exists(path))
  {
    std::cerr << "toporoot-bench: " << path << " not found; skipping its benchmarks\n";
    return false;
  }
  out.name = std::filesystem::path(relative).filename().string();
  Measurement m("read", out.name, 0);
  vtkNew<vtkImageStackReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int d[3];
  image->GetDimensions(d);
  out.dims = { d[0], d[1], d[2] };
  image->GetSpacing(out.spacing);
  vtkDataArray* values = image->GetPointData()->GetScalars();
  if (!values)
    return false;
  out.values.resize(out.dims.voxelCount());
  for (int64_t i = 0; i < out.dims.voxelCount(); ++i)
    out.values[i] = static_cast<float>(values->GetComponent(i, 0));
  m.set("files", reader->GetNumberOfFiles());
  m.finish();
  return true;
}

LoadedMask thresholded(const LoadedImage& image, double threshold)
{
  LoadedMask out;
  out.dims = image.dims;
  out.name = image.name;
  out.mask.resize(image.values.size());
  for (size_t i = 0; i < image.values.size(); ++i)
    out.mask[i] = image.values[i] >= threshold ? 1 : 0;
  return out;
}

// One simplification run: thresholds (NaN = automatic), mode; one JSON line.
void simplification(
  const LoadedImage& image, double n, double s, double k, SolverMode mode, int bridgeRounds = 2)
{
  SimplificationParameters p;
  p.bridgeRounds = bridgeRounds;
  p.shapeThreshold = s;
  const Histogram histogram(image.values.data(), image.dims.voxelCount());
  const bool autoN = std::isnan(n), autoK = std::isnan(k);
  p.neighbourhoodThreshold = autoN ? autoNeighbourhoodThreshold(histogram, s) : n;
  p.kernelThreshold = autoK ? autoKernelThreshold(histogram, s) : k;
  p.solver.mode = mode;
  Measurement m("simplify/" + std::string(solverModeName(mode)) + (bridgeRounds ? "" : " (no bridges)"),
    image.name, image.dims.voxelCount());
  const SimplificationResult r =
    simplifyTopology(image.values.data(), image.dims, image.spacing, p, nullptr, nullptr, nullptr);
  m.set("N", p.neighbourhoodThreshold);
  m.set("S", p.shapeThreshold);
  m.set("K", p.kernelThreshold);
  m.set("thresholds", std::string(autoN || autoK ? "auto" : "manual"));
  m.set("betti_before", std::to_string(r.before.b0) + "/" + std::to_string(r.before.b1) + "/" +
      std::to_string(r.before.b2));
  m.set("betti_after", std::to_string(r.after.b0) + "/" + std::to_string(r.after.b1) + "/" +
      std::to_string(r.after.b2));
  m.set("total_after", static_cast<double>(r.after.total()));
  m.set("geometric_cost", r.geometricCost);
  m.set("cut_voxels", static_cast<double>(r.candidates.cutVoxels));
  m.set("fill_voxels", static_cast<double>(r.candidates.fillVoxels));
  m.set("cut_nodes", static_cast<double>(r.cutNodes));
  m.set("fill_nodes", static_cast<double>(r.fillNodes));
  m.set("kernel_nodes", static_cast<double>(r.kernelNodes));
  m.set("pieces", static_cast<double>(r.solver.pieces));
  m.set("largest_piece", static_cast<double>(r.solver.largestPiece));
  m.set("free_exact", static_cast<double>(r.solver.exactFreeNodes));
  m.set("free_heuristic", static_cast<double>(r.solver.heuristicFreeNodes));
  m.set("seconds_candidates", r.seconds.candidates);
  m.set("seconds_graph", r.seconds.graph);
  m.set("seconds_solve", r.seconds.solve);
  m.set("seconds_betti", r.seconds.betti);
  m.set("bridge_voxels", static_cast<double>(r.bridgeVoxels));
  m.finish();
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

// What a caller pays: reading the 27-voxel neighbourhood out of the mask
// and testing it, over the voxels a thinning would test.
void simplePointRateFromMask(const LoadedMask& mask, Connectivity c)
{
  std::vector<int64_t> positions;
  const GridDims& d = mask.dims;
  for (int64_t z = 1; z + 1 < d.nz; ++z)
    for (int64_t y = 1; y + 1 < d.ny; ++y)
      for (int64_t x = 1; x + 1 < d.nx; ++x)
      {
        const NeighbourhoodCode code = interiorNeighbourhoodCode(mask.mask.data(), d, d.index(x, y, z));
        if (code != 0 && code != neighbourhood::kAll)
          positions.push_back(d.index(x, y, z));
      }
  Measurement m("simple-point/ct-boundary-from-mask", "ct-maize-root-crown boundary voxels", 0);
  int64_t tests = 0, simple = 0;
  do
  {
    for (int64_t i : positions)
      simple += isSimplePoint(interiorNeighbourhoodCode(mask.mask.data(), d, i), c);
    tests += static_cast<int64_t>(positions.size());
  } while (m.seconds() < 0.5);
  const double seconds = m.seconds();
  m.set("connectivity", static_cast<int>(c));
  m.set("tests", static_cast<double>(tests));
  m.set("simple_fraction", static_cast<double>(simple) / tests);
  m.set("tests_per_second", tests / seconds);
  m.set("includes", std::string("neighbourhood extraction from the mask"));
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
void skeletonOf(const std::string& input, const std::vector<uint8_t>& mask, const GridDims& dims,
  const double spacing[3], double groundTruthLength)
{
  const double origin[3] = { 0, 0, 0 };
  Measurement m("skeleton", input, dims.voxelCount());
  const Skeleton s = computeCurveSkeleton(mask.data(), dims, spacing, origin, SkeletonParameters{}, nullptr);
  m.set("branches", static_cast<double>(s.branches.size()));
  m.set("junctions", static_cast<double>(s.junctions));
  m.set("ends", static_cast<double>(s.ends));
  m.set("components", static_cast<double>(s.components));
  m.set("cycles", static_cast<double>(s.cycles));
  m.set("skeleton_voxels", static_cast<double>(s.skeletonVoxels));
  m.set("total_length", s.totalLength);
  if (groundTruthLength > 0)
  {
    m.set("ground_truth_length", groundTruthLength);
    m.set("length_error_percent", 100.0 * (s.totalLength / groundTruthLength - 1.0));
  }
  m.finish();
}

// The CT crown as the pipeline sees it: hollow stems filled, simplified at
// 11 / 15 / 19, then skeletonised.
void ctSkeleton(const LoadedImage& ct)
{
  std::vector<float> filled = ct.values;
  const HollowFillResult hollow =
    findHollowFill(filled.data(), ct.dims, 11, 15, Connectivity::TwentySix, ProgressRange(nullptr, 0, 1));
  for (int64_t i : hollow.voxels)
    filled[i] = 15;
  SimplificationParameters p;
  p.shapeThreshold = 15;
  p.neighbourhoodThreshold = 11;
  p.kernelThreshold = 19;
  const SimplificationResult r =
    simplifyTopology(filled.data(), ct.dims, ct.spacing, p, nullptr, nullptr, nullptr);
  filled = std::vector<float>();
  std::cerr << "toporoot-bench: CT crown segmented to " << r.after.toString() << "\n";
  skeletonOf(ct.name + " (filled, simplified 11/15/19: " + std::to_string(r.after.b0) + "/" +
      std::to_string(r.after.b1) + "/" + std::to_string(r.after.b2) + ")",
    r.label.toVector(), ct.dims, ct.spacing, 0);
}

void phantomSkeleton(int64_t size)
{
  RootPhantomParameters p;
  p.size = size;
  p.seed = 7;
  p.nodalRoots = 16;
  p.lateralsPerNodal = 8;
  const RootPhantom phantom = makeRootPhantom(p);
  const double spacing[3] = { 1, 1, 1 };
  const BettiNumbers b = computeBettiNumbers(phantom.mask.data(), phantom.dims, Connectivity::TwentySix);
  skeletonOf("synthetic root " + phantom.dims.toString() + " (" + std::to_string(phantom.roots.size()) +
      " roots, Betti " + std::to_string(b.b0) + "/" + std::to_string(b.b1) + "/" + std::to_string(b.b2) + ")",
    phantom.mask, phantom.dims, spacing, phantom.totalLength());
}

// Median seconds of `runs` calls of `work` with the core limited to `threads`.
double medianSeconds(int threads, int runs, const std::function<void()>& work)
{
  setWorkerCount(threads);
  std::vector<double> t;
  for (int r = 0; r < runs; ++r)
  {
    const auto start = std::chrono::steady_clock::now();
    work();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  setWorkerCount(0);
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// Each parallel phase of the core at 1 and 2 threads (median of 5).
void threadSpeedups(const LoadedMask& ct)
{
  auto report = [](const std::string& phase, const std::string& input, int64_t voxels,
                  const std::function<void()>& work) {
    Measurement m("threads/" + phase, input, voxels);
    const double one = medianSeconds(1, 5, work), two = medianSeconds(2, 5, work);
    m.set("seconds_1_thread", one);
    m.set("seconds_2_threads", two);
    m.set("speedup", one / two);
    m.finish();
  };
  const double unit[3] = { 1, 1, 1 };
  const std::string input = ct.name + " (threshold 15)";
  report("distance transform (full grid)", input, ct.dims.voxelCount(),
    [&] { squaredDistanceTransform(ct.mask.data(), ct.dims, unit, false, true); });
  report("distance transform (on the shape)", input, ct.dims.voxelCount(),
    [&] { squaredDistanceInside(ct.mask.data(), ct.dims, unit, true); });
  report("betti numbers", input, ct.dims.voxelCount(),
    [&] { computeBettiNumbers(ct.mask.data(), ct.dims, Connectivity::TwentySix); });
  SyntheticRootParameters sp;
  sp.seed = 1;
  const SyntheticRootSystem sys = makeSyntheticRootSystem(sp);
  const RasterGrid g = gridAround(sys.skeleton, 0.05, 0.3, int64_t(1) << 30);
  RasterParameters rp;
  rp.noise = 0.02;
  report("phantom rasteriser", "synthetic crown at 0.05 cm, e = 0.02", g.dims.voxelCount(),
    [&] { rasterizeSignedDistance(sys.skeleton, g, rp, ProgressRange(nullptr, 0, 1)); });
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
  LoadedImage ctImage;
  const bool needCt =
    wanted(o, "betti") || wanted(o, "simple-point") || wanted(o, "simplify") || wanted(o, "skeleton") ||
    wanted(o, "threads");
  if (needCt && loadImage(o, "ct-maize-root-crown", ctImage))
  {
    const LoadedMask ct = thresholded(ctImage, 15);
    if (wanted(o, "simple-point"))
    {
      const auto codes = boundaryCodes(ct);
      for (Connectivity c : { Connectivity::TwentySix, Connectivity::Six })
        simplePointRate("simple-point/ct-boundary", "ct-maize-root-crown boundary voxels", codes, c);
      for (Connectivity c : { Connectivity::TwentySix, Connectivity::Six })
        simplePointRateFromMask(ct, c);
    }
    if (wanted(o, "betti"))
      for (Connectivity c : { Connectivity::TwentySix, Connectivity::Six })
        bettiOf(ct, c);
    if (wanted(o, "threads"))
      threadSpeedups(ct);
  }
  const double automatic = std::nan("");
  const SolverMode modes[] = { SolverMode::Global, SolverMode::CutOnly, SolverMode::FillOnly,
    SolverMode::Greedy };
  if (wanted(o, "simplify"))
  {
    if (!ctImage.values.empty())
    {
      simplification(ctImage, 11, 15, 19, SolverMode::Global, 0);
      for (SolverMode mode : modes)
        simplification(ctImage, 11, 15, 19, mode);
      simplification(ctImage, automatic, 15, automatic, SolverMode::Global);
    }
  }
  if (wanted(o, "skeleton"))
  {
    if (!ctImage.values.empty())
      ctSkeleton(ctImage);
  }
  // Free the CT so that the peak memory of what follows is its own.
  ctImage.values = std::vector<float>();
  if (wanted(o, "skeleton"))
    phantomSkeleton(512);
  if (wanted(o, "simplify"))
  {
    const struct
    {
      const char* path;
      double s;
    } volumes[] = { { "volumes/HeadMRVolume.mhd", 60 }, { "volumes/headsq/quarter.nhdr", 1150 },
      { "volumes/ironProt.vtk", 128 } };
    for (const auto& v : volumes)
    {
      LoadedImage image;
      if (!loadImage(o, v.path, image))
        continue;
      for (SolverMode mode : modes)
        simplification(image, automatic, v.s, automatic, mode);
    }
  }
  return 0;
}
