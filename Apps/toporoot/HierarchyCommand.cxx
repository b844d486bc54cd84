// toporoot hierarchy <skel.vtp | original.ply | roots.rsml> --out tree.vtp [--traits ..] [--roots ..] [--rsml ..]
#include "AnalysisOptions.h"
#include "CommandLine.h"
#include "Commands.h"
#include "FieldText.h"
#include "OutputFiles.h"
#include "Pipeline.h"
#include "ResultTable.h"
#include "TraitColumns.h"

#include "vtkFieldData.h"
#include "vtkTopoRootFieldData.h"
#include "vtkImageData.h"
#include "vtkImageStackReader.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkRSMLReader.h"
#include "vtkRootCycleBreaking.h"
#include "vtkRootHierarchy.h"
#include "vtkRootTraits.h"
#include "vtkRootWhorls.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTopoRootPLYReader.h"
#include "vtkVariant.h"
#include "vtkXMLPolyDataReader.h"

#include "VolumeFileChecks.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace toporootcli
{
namespace
{
std::string extensionOf(const std::string& path)
{
  std::string e = std::filesystem::path(path).extension().string();
  for (char& c : e)
    c = static_cast<char>(std::tolower(c));
  return e;
}

} // namespace

int runHierarchy(const Arguments& args)
{
  CommandLine cl("hierarchy",
    "Root architecture from a skeleton: keeps its longest component, breaks its cycles by a\n"
    "minimum spanning tree, finds the stem and labels every root (1 nodal, 2 first-order\n"
    "lateral, ...), then computes traits per level, per root and for the whole system.\n"
    "Input: a skeleton from 'toporoot skeleton' (.vtp), a skeleton of the original TopoRoot\n"
    "(.ply, its levels ignored), or an RSML hierarchy (.rsml: traits only).");
  cl.addPositional("input", "skeleton (.vtp), original TopoRoot skeleton (.ply) or RSML (.rsml)");
  cl.addOption("out", "tree.vtp", "where to write the hierarchy (polydata with Level, RootId)");
  cl.addOption("traits", "traits.csv", "per-level traits (one row per level group)");
  cl.addOption("roots", "roots.csv", "per-root traits");
  cl.addOption("system", "system.csv", "whole-system traits (one row)");
  cl.addOption("rsml", "roots.rsml", "the hierarchy as RSML");
  cl.addOption("whorls", "whorls.csv", "the whorls of nodal roots (one row per whorl)");
  cl.addOption("segmentation", "seg.vti", "the segmentation, for volume and surface area");
  addHierarchyOptions(cl);
  cl.addOption("min-aspect", "a", "remove detached pieces shorter than a x their radius", "5");
  cl.addOption("resolution", "r", "radii below r count as r there: the smallest detail the scan resolves (world units)");
  cl.addOption("unit", "name",
    "unit of the coordinates, for the tables and RSML (default: an RSML input's own, else pixel)");
  cl.addSummaryOptions();
  if (cl.parseOrHelp(args))
    return 0;
  const std::string input = cl.text("input");
  const std::string ext = extensionOf(input);
  if (ext != ".vtp" && ext != ".ply" && ext != ".rsml")
    throw UsageError("the input must be a .vtp skeleton, a .ply of the original TopoRoot or an .rsml file, not '" +
      input + "'.");
  if (!std::filesystem::exists(input))
    throw RunError("'" + input + "' does not exist.");
  if (!cl.has("out"))
    throw UsageError("--out is required.");
  const std::string out = cl.text("out");
  checkOutputPath(input, out, "out", ".vtp");
  for (const auto& [option, extension] : { std::make_pair("traits", ".csv"), std::make_pair("roots", ".csv"),
         std::make_pair("system", ".csv"), std::make_pair("rsml", ".rsml"),
         std::make_pair("whorls", ".csv") })
    if (cl.has(option))
      checkOutputPath(input, cl.text(option), option, extension);
  HierarchyOptions options = hierarchyOptions(cl);
  const std::string format = cl.format();
  const bool progress = cl.progress();

  vtkSmartPointer<vtkAlgorithm> source;
  if (ext == ".vtp")
  {
    // Our own check first: VTK's XML reader crashes on some malformed files.
    std::string problem = toporoot::checkVtkXmlFile(input);
    if (!problem.empty())
      throw RunError(problem + ".");
    auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    reader->SetFileName(input.c_str());
    source = reader;
  }
  else if (ext == ".ply")
  {
    auto reader = vtkSmartPointer<vtkTopoRootPLYReader>::New();
    reader->SetFileName(input.c_str());
    source = reader;
  }
  else
  {
    auto reader = vtkSmartPointer<vtkRSMLReader>::New();
    reader->SetFileName(input.c_str());
    source = reader;
  }
  vtkNew<vtkRootCycleBreaking> breaking;
  vtkNew<vtkRootHierarchy> hierarchy;
  vtkAlgorithm* tree = source;
  if (ext != ".rsml")
  {
    breaking->SetInputConnection(source->GetOutputPort());
    breaking->SetLambda(options.lambda);
    breaking->SetStemLowerFraction(options.stemLower);
    breaking->SetStemUpperFraction(options.stemUpper);
    breaking->SetStemRegionFactor(options.stemRegion);
    breaking->SetMultipleTillers(options.tillers);
    breaking->SetTaproot(options.taproot);
    breaking->SetStemEnd(options.thresholdStem ? vtkRootCycleBreaking::Threshold : vtkRootCycleBreaking::Profile);
    const double aspect = cl.number("min-aspect");
    if (!(aspect >= 0))
      throw UsageError("--min-aspect must not be negative.");
    breaking->SetMinimumAspectRatio(aspect);
    breaking->SetResolution(cl.positiveLength("resolution", 0.0)); // 0: radii as measured
    hierarchy->SetInputConnection(breaking->GetOutputPort());
    hierarchy->SetStemLowerFraction(options.stemLower);
    hierarchy->SetStemUpperFraction(options.stemUpper);
    hierarchy->SetStemRegionFactor(options.stemRegion);
    hierarchy->SetMultipleTillers(options.tillers);
    hierarchy->SetTaproot(options.taproot);
    hierarchy->SetContinuation(options.reach ? vtkRootHierarchy::Reach : vtkRootHierarchy::Geometry);
    hierarchy->SetStemEnd(options.thresholdStem ? vtkRootHierarchy::Threshold : vtkRootHierarchy::Profile);
    hierarchy->SetGrowthDirection(options.growth);
    tree = hierarchy;
  }
  vtkNew<vtkRootWhorls> whorls;
  whorls->SetInputConnection(tree->GetOutputPort());
  whorls->SetBandwidthFactor(options.whorlBandwidth);
  whorls->SetClustering(options.whorlMixture ? 1 : 0);
  whorls->SetSoilPlane(options.soilPlane);
  whorls->SetUseGivenSoilPlane(options.soilGiven);
  vtkNew<vtkRootTraits> traits;
  traits->SetInputConnection(whorls->GetOutputPort(0));
  vtkNew<vtkImageStackReader> segmentation;
  if (cl.has("segmentation"))
  {
    segmentation->SetFileName(cl.text("segmentation").c_str());
    traits->SetSegmentationConnection(segmentation->GetOutputPort());
  }
  runPipeline(traits, progress);
  // The unit the coordinates are in: an RSML file says it (its reader scales
  // pixels to it), and so do our skeleton and hierarchy files and the
  // segmentation; the original tool's PLY is in voxels. Else --unit, else
  // "unknown", with a warning.
  vtkDataObject* read = source->GetOutputDataObject(0);
  std::string unit = cl.has("unit") ? cl.text("unit") : spatialUnitOf(read);
  if (unit.empty() && cl.has("segmentation"))
    unit = imageUnit(segmentation->GetSpatialUnit(), segmentation->GetOutput()->GetSpacing());
  if (unit.empty())
    unit = ext == ".ply" ? "pixel" : "";
  if (unit.empty() && ext != ".rsml")
  {
    unit = "unknown";
    std::cerr << "toporoot hierarchy: warning: '" << input << "' does not say the unit of its coordinates; "
              << "the tables call it 'unknown' (give --unit).\n";
  }
  if (ext == ".rsml")
  {
    const std::string fileUnit = vtkTopoRootFieldData::GetString(read->GetFieldData(), "Unit");
    if (!fileUnit.empty() && cl.has("unit") && cl.text("unit") != fileUnit)
      throw UsageError("--unit " + cl.text("unit") + " differs from the unit of '" + input + "' (" + fileUnit +
        "), in which its coordinates are; leave --unit out.");
    // RSML without a unit is in pixels (its resolution defaults to 1).
    unit = !fileUnit.empty() ? fileUnit : unit.empty() ? "pixel" : unit;
  }

  vtkPolyData* result = whorls->GetOutput(0);
  writeData(result, out);
  if (cl.has("traits"))
    writeTraitCsv(traits->GetOutput(0), cl.text("traits"), unit);
  if (cl.has("roots"))
    writeTraitCsv(vtkTable::SafeDownCast(traits->GetOutputDataObject(1)), cl.text("roots"), unit);
  if (cl.has("system"))
    writeTraitCsv(vtkTable::SafeDownCast(traits->GetOutputDataObject(2)), cl.text("system"), unit);
  if (cl.has("rsml"))
    writeRsml(result, cl.text("rsml"), unit);
  if (cl.has("whorls"))
    writeTraitCsv(vtkTable::SafeDownCast(whorls->GetOutputDataObject(1)), cl.text("whorls"), unit);
  if (ext != ".rsml")
  {
    vtkPolyData* broken = breaking->GetOutput();
    std::cerr << "toporoot hierarchy: kept the longest of " << numberText(fieldValue(broken, "ComponentsBefore"))
              << " components (" << numberText(fieldValue(broken, "ComponentsDropped")) << " dropped, length "
              << numberText(std::round(fieldValue(broken, "LengthDropped") * 100) / 100) << "); broke "
              << numberText(fieldValue(broken, "CyclesBefore")) << " cycles.\n";
  }
  printLevelTraits(traits->GetOutput(0), std::cout, format, unit);
  return 0;
}

} // namespace toporootcli
