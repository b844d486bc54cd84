// The options of the whole analysis, shared by `analyze` and `batch`.
#pragma once

#include <array>
#include <string>
#include <vector>

class vtkRootAnalysis;

namespace toporootcli
{
class CommandLine;

/// Cycle breaking and hierarchy: --lambda, --stem-lower, --stem-upper,
/// --stem-region, --tillers, --taproot, --growth, --continuation, and the
/// whorls' --whorl-bandwidth and --soil-plane.
void addHierarchyOptions(CommandLine& cl);

struct HierarchyOptions
{
  double lambda = 1, stemLower = 0.2, stemUpper = 0.9, stemRegion = 1.6;
  bool tillers = false, taproot = false;
  bool reach = false;          // --continuation reach: the thesis' rule
  bool thresholdStem = false;  // --stem-end threshold (the default with --continuation reach)
  double growth[3] = { 0, 0, 0 }; // all zero: from the stem
  double whorlBandwidth = 0.1; // the whorls' kernel, in stem radii
  bool whorlMixture = false;   // --whorl-clustering mixture
  bool soilGiven = false;
  double soilPlane[6] = { 0, 0, 0, 0, 0, 1 }; // point, normal
};
/// The parsed hierarchy options, checked (UsageError with one sentence).
HierarchyOptions hierarchyOptions(const CommandLine& cl);

/// --S, --N, --K, --downsample, --no-fill-hollow, the simplification's,
/// skeleton's and hierarchy's options, --voxel-size, --unit.
void addAnalysisOptions(CommandLine& cl);

/// --voxel-size (h or x,y,z, world units), checked, for
/// vtkImageStackReader::SetVoxelSize; 0 0 0 when not given. It needs --unit.
std::array<double, 3> voxelSize(const CommandLine& cl);

/// The unit of the analysed image's coordinates: --unit, else the file's
/// (`fileUnit`, vtkImageStackReader::GetSpatialUnit), else "pixel" for a
/// spacing of 1, else "unknown" with a warning. UsageError for a unit given
/// to an image without a voxel size (slices) and without --voxel-size.
std::string spatialUnit(
  const CommandLine& cl, const std::string& fileUnit, const double spacing[3], std::vector<std::string>& warnings);

/// Checks the parsed options (UsageError with one sentence) and sets them on `analysis`.
void configureAnalysis(const CommandLine& cl, vtkRootAnalysis* analysis);

} // namespace toporootcli
