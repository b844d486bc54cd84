#include "AnalysisOptions.h"

#include "CommandLine.h"

#include "StrictNumbers.h"

#include "vtkRootAnalysis.h"

#include <algorithm>
#include <sstream>

namespace toporootcli
{

void addAnalysisOptions(CommandLine& cl)
{
  cl.addOption("S", "value", "shape threshold (default: Otsu's threshold of the image)");
  cl.addOption("N", "value", "neighbourhood threshold, <= S (default: from the histogram)");
  cl.addOption("K", "value", "kernel threshold, >= S (default: from the histogram)");
  cl.addOption("downsample", "d", "average d x d x d blocks first (the original tool's --d)", "1");
  cl.addFlag("no-fill-hollow", "do not fill hollow stems before the simplification");
  cl.addConnectivity();
  cl.addOption("bridge-rounds", "n", "rounds of bridge refinement in the simplification", "2");
  cl.addOption("time-limit", "seconds", "for the simplification's local search", "60");
  cl.addOption("prune-ratio", "r", "skeleton: prune end branches shorter than r x junction radius", "0.75");
  cl.addOption("min-length", "l", "skeleton: prune end branches shorter than l (world units)", "0");
  cl.addOption("noise-voxels", "v", "skeleton: prune end branches shorter than v voxels", "3");
  cl.addOption("min-aspect", "a", "skeleton: prune end branches shorter than a x their own radius", "5");
  cl.addOption("resolution", "r",
    "the smallest detail the scan resolves (world units; default: the voxel size): give it for a scan "
    "resampled finer than it was taken, so that --noise-voxels counts in r and --min-aspect takes radii of "
    "at least r");
  addHierarchyOptions(cl);
  cl.addOption("voxel-size", "h|x,y,z", "voxel size in world units, replacing the file's (slices carry none)");
  cl.addOption("unit", "name",
    "unit of the voxel size, for the tables, RSML and summary.json (default: the file's: a NRRD's space "
    "units, else mm for MetaImage, NRRD and NIfTI; pixel for slices without --voxel-size)");
}

std::array<double, 3> voxelSize(const CommandLine& cl)
{
  std::array<double, 3> size = { 0, 0, 0 };
  if (!cl.has("voxel-size"))
    return size;
  const std::vector<double> values = cl.numbers("voxel-size", 0, "one size h or three x,y,z");
  const bool positive = std::all_of(values.begin(), values.end(), [](double v) { return v > 0; });
  if (!positive || (values.size() != 1 && values.size() != 3))
    throw UsageError("--voxel-size must be one size h or three x,y,z, each a number above 0 (not '" +
      cl.text("voxel-size") + "').");
  for (int a = 0; a < 3; ++a)
    size[a] = values[values.size() == 1 ? 0 : a];
  if (!cl.has("unit"))
    throw UsageError("--voxel-size needs --unit, the unit it is in (for example mm or cm).");
  return size;
}

std::string spatialUnit(
  const CommandLine& cl, const std::string& fileUnit, const double spacing[3], std::vector<std::string>& warnings)
{
  const bool unitSpacing = spacing[0] == 1 && spacing[1] == 1 && spacing[2] == 1;
  if (cl.has("unit"))
  {
    const std::string unit = cl.text("unit");
    // Slices say nothing of their size: a unit alone would call voxels centimetres.
    if (fileUnit.empty() && unitSpacing && !cl.has("voxel-size") && unit != "pixel")
      throw UsageError("--unit " + unit + " names the unit of the voxel size, but this image has none (1 x 1 x 1): "
        "give --voxel-size too.");
    return unit;
  }
  if (!fileUnit.empty())
    return fileUnit;
  if (unitSpacing)
    return "pixel";
  std::ostringstream size;
  size << spacing[0] << " x " << spacing[1] << " x " << spacing[2];
  warnings.push_back("the image does not say the unit of its voxel size (" + size.str() +
    "): the results are in that unit, and roots.rsml calls it 'unknown' (give --unit).");
  return "unknown";
}

void addHierarchyOptions(CommandLine& cl)
{
  cl.addOption("lambda", "l", "weight of the distance to the stem in cycle breaking", "1");
  cl.addOption("stem-lower", "f", "stem: thinnest point, as a fraction of the thickest", "0.2");
  cl.addOption("stem-upper", "f", "stem: it must reach this fraction of the thickest", "0.9");
  cl.addOption("stem-region", "k", "stem region: within k local radii of the stem path", "1.6");
  cl.addFlag("tillers", "a stem in every thick part (several tillers, e.g. sorghum)");
  cl.addFlag("taproot", "a taproot system: the primary root instead of a stem");
  cl.addOption("growth", "x,y,z", "direction of growth (default: along the stem, from its free end)");
  cl.addOption("continuation", "geometry|reach",
    "which child continues a root: straightest and most alike in thickness, or the thesis' deepest", "geometry");
  cl.addOption("stem-end", "profile|threshold",
    "stem: end where its radius drops, or run through all points above --stem-lower (the thesis'; "
    "the default with --continuation reach)");
  cl.addOption("whorl-bandwidth", "b", "whorls: width of the kernel over the nodal roots' nodes along the stem, in stem radii",
    "0.1");
  cl.addOption("whorl-clustering", "modes|mixture",
    "whorls: the modes of the nodes' density (a kernel --whorl-bandwidth wide), or a Gaussian mixture whose "
    "number of whorls and spread come from the nodes (BIC)", "modes");
  cl.addOption("soil-plane", "x,y,z,nx,ny,nz",
    "the soil plane by hand: a point and a normal (default: where first-order laterals start along the stem)");
}

HierarchyOptions hierarchyOptions(const CommandLine& cl)
{
  HierarchyOptions o;
  o.lambda = cl.number("lambda");
  o.stemLower = cl.number("stem-lower");
  o.stemUpper = cl.number("stem-upper");
  o.stemRegion = cl.number("stem-region");
  if (!(o.lambda >= 0))
    throw UsageError("--lambda must not be negative.");
  if (!(o.stemLower > 0 && o.stemLower <= o.stemUpper && o.stemUpper <= 1))
    throw UsageError("--stem-lower and --stem-upper must satisfy 0 < lower <= upper <= 1.");
  if (!(o.stemRegion >= 1))
    throw UsageError("--stem-region must be at least 1.");
  o.tillers = cl.has("tillers");
  o.taproot = cl.has("taproot");
  const std::string continuation = cl.text("continuation");
  if (continuation != "geometry" && continuation != "reach")
    throw UsageError("--continuation must be geometry or reach.");
  o.reach = continuation == "reach";
  const std::string stemEnd = cl.has("stem-end") ? cl.text("stem-end") : (o.reach ? "threshold" : "profile");
  if (stemEnd != "profile" && stemEnd != "threshold")
    throw UsageError("--stem-end must be profile or threshold.");
  o.thresholdStem = stemEnd == "threshold";
  if (cl.has("growth"))
  {
    const std::vector<double> g = cl.numbers("growth", 3, "three numbers x,y,z");
    if (g[0] == 0 && g[1] == 0 && g[2] == 0)
      throw UsageError("--growth must not be 0,0,0: it is a direction.");
    std::copy(g.begin(), g.end(), o.growth);
  }
  o.whorlBandwidth = cl.number("whorl-bandwidth");
  if (!(o.whorlBandwidth >= 1e-3 && o.whorlBandwidth <= 100))
    throw UsageError("--whorl-bandwidth must be a number of stem radii from 0.001 to 100.");
  const std::string clustering = cl.text("whorl-clustering");
  if (clustering != "modes" && clustering != "mixture")
    throw UsageError("--whorl-clustering must be modes or mixture.");
  o.whorlMixture = clustering == "mixture";
  if (cl.has("soil-plane"))
  {
    const std::vector<double> plane = cl.numbers("soil-plane", 6, "six numbers x,y,z,nx,ny,nz");
    if (plane[3] == 0 && plane[4] == 0 && plane[5] == 0)
      throw UsageError("--soil-plane needs a normal other than 0,0,0 (x,y,z,nx,ny,nz).");
    o.soilGiven = true;
    std::copy(plane.begin(), plane.end(), o.soilPlane);
  }
  return o;
}

void configureAnalysis(const CommandLine& cl, vtkRootAnalysis* a)
{
  voxelSize(cl); // checked with the others, before any work
  const bool hasS = cl.has("S");
  const double s = hasS ? cl.number("S") : 0;
  if (hasS)
  {
    a->AutomaticShapeThresholdOff();
    a->SetShapeThreshold(s);
  }
  if (cl.has("N"))
  {
    const double n = cl.number("N");
    if (hasS && n > s)
      throw UsageError("the thresholds must satisfy N <= S (N is " + cl.text("N") + ", S " + cl.text("S") + ").");
    a->AutomaticNeighbourhoodThresholdOff();
    a->SetNeighbourhoodThreshold(n);
  }
  if (cl.has("K"))
  {
    const double k = cl.number("K");
    if (hasS && k < s)
      throw UsageError("the thresholds must satisfy S <= K (K is " + cl.text("K") + ", S " + cl.text("S") + ").");
    if (cl.has("N") && k < cl.number("N"))
      throw UsageError("the thresholds must satisfy N <= K.");
    a->AutomaticKernelThresholdOff();
    a->SetKernelThreshold(k);
  }
  const int d = cl.integer("downsample");
  if (d < 1 || d > 64)
    throw UsageError("--downsample must be an integer from 1 to 64.");
  a->SetDownsampleFactor(d);
  a->SetFillHollow(!cl.has("no-fill-hollow"));
  a->SetConnectivity(cl.connectivity());
  const int bridges = cl.integer("bridge-rounds");
  if (bridges < 0 || bridges > 10)
    throw UsageError("--bridge-rounds must be between 0 and 10.");
  a->SetBridgeRounds(bridges);
  const double timeLimit = cl.seconds("time-limit");
  a->SetTimeLimit(timeLimit);
  const double prune = cl.number("prune-ratio"), minLength = cl.number("min-length"),
               noise = cl.number("noise-voxels"), aspect = cl.number("min-aspect");
  const double resolution = cl.positiveLength("resolution", 0.0); // 0: the voxel size
  if (!(prune >= 0) || !(minLength >= 0) || !(noise >= 0) || !(aspect >= 0))
    throw UsageError("--prune-ratio, --min-length, --noise-voxels and --min-aspect must not be negative.");
  a->SetResolution(resolution);
  a->SetMinimumAspectRatio(aspect);
  a->SetPruneRatio(prune);
  a->SetMinimumLength(minLength);
  a->SetNoiseVoxels(noise);
  HierarchyOptions h = hierarchyOptions(cl);
  a->SetLambda(h.lambda);
  a->SetStemLowerFraction(h.stemLower);
  a->SetStemUpperFraction(h.stemUpper);
  a->SetStemRegionFactor(h.stemRegion);
  a->SetTaproot(h.taproot);
  a->SetMultipleTillers(h.tillers);
  a->SetGrowthDirection(h.growth);
  a->SetContinuation(h.reach ? 1 : 0);
  a->SetStemEnd(h.thresholdStem ? 1 : 0);
  a->SetWhorlBandwidthFactor(h.whorlBandwidth);
  a->SetWhorlClustering(h.whorlMixture ? 1 : 0);
  a->SetSoilPlane(h.soilPlane);
  a->SetUseGivenSoilPlane(h.soilGiven);
}

} // namespace toporootcli
