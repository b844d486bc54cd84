// toporoot analyze <image | slice dir> --out DIR [--S ..] [--N ..] [--K ..] [--downsample d]
#include "AnalysisOptions.h"
#include "CommandLine.h"
#include "Commands.h"
#include "JsonObject.h"
#include "FieldText.h"
#include "OutputFiles.h"
#include "TraitColumns.h"
#include "Pipeline.h"
#include "ResultTable.h"
#include "ThresholdSweep.h"

#include "HierarchyEditsFile.h"
#include "ProcessMemory.h"
#include "Version.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkImageStackReader.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRootAnalysis.h"
#include "vtkRootHierarchyEdits.h"
#include "vtkStringArray.h"
#include "vtkTopoRootFieldData.h"
#include "vtkTable.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace toporootcli
{
namespace
{
double secondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

JsonObject stepJson(const std::string& name, double seconds, double memory)
{
  JsonObject o;
  o.text("step", name).number("seconds", seconds).number("peak_memory_mb", memory);
  return o;
}
} // namespace

const char* const kAnalysisFiles[] = { "segmentation.vti", "skeleton.vtp", "hierarchy.vtp", "traits.csv",
  "roots.csv", "system.csv", "whorls.csv", "roots.rsml", "summary.json" };

int runAnalyze(const Arguments& args)
{
  CommandLine cl("analyze",
    "The whole analysis of one scan: hollow stem filling, topological simplification,\n"
    "skeleton, cycle breaking, hierarchy and traits. Writes into DIR: segmentation.vti,\n"
    "skeleton.vtp, hierarchy.vtp, traits.csv (per level), roots.csv (per root), system.csv\n"
    "(whole system), whorls.csv (per whorl), roots.rsml and summary.json (inputs, parameters, every step's\n"
    "figures, seconds and peak memory). Every file is written whole or not at all;\n"
    "summary.json is written last, so its presence means the analysis finished.");
  cl.addImageInput();
  cl.addOption("out", "DIR", "folder for the results (created if missing; its parent must exist)");
  addAnalysisOptions(cl);
  cl.addOption("sweep", "from:to:step|auto",
    "first analyse at every S of the range (auto: 7 values around S, a grey level apart, or (S-N)/4 for a "
    "floating-point image), find where nodal roots and length hold within 10 %, and use S there unless --S is "
    "given (sweep.csv, sweep.svg)");
  cl.addFlag("sweep-margins", "with --sweep, also vary N and K around their values at the chosen S");
  cl.addOption("edits", "FILE",
    "corrections by hand to the hierarchy (an edits file, saved by ParaView's TopoRoot macros), made again "
    "before the whorls and traits; refused when made on another sample");
  cl.addSummaryOptions();
  if (cl.parseOrHelp(args))
    return 0;
  const std::string input = cl.text("input");
  if (!cl.has("out"))
    throw UsageError("--out DIR is required.");
  const std::string dir = cl.text("out");
  vtkNew<vtkRootAnalysis> analysis;
  configureAnalysis(cl, analysis);
  const std::string format = cl.format();
  const bool progress = cl.progress();
  // A wildcard pattern of slices is the reader's to expand.
  if (input.find_first_of("*?[") == std::string::npos && !std::filesystem::exists(input))
    throw RunError("the input '" + input + "' does not exist.");
  prepareOutputFolder(input, dir);
  namespace fs = std::filesystem;
  auto path = [&](const char* name) { return (fs::path(dir) / name).string(); };
  for (const char* name : kAnalysisFiles)
    checkOutputPath(input, path(name), "out", fs::path(name).extension().string().c_str());
  const bool sweep = cl.has("sweep");
  if (sweep)
    for (const char* name : { "sweep.csv", "sweep.svg" })
      checkOutputPath(input, path(name), "out", fs::path(name).extension().string().c_str());
  if (cl.has("sweep-margins") && !sweep)
    throw UsageError("--sweep-margins goes with --sweep.");
  std::string editsPath, edits;
  if (cl.has("edits"))
  {
    editsPath = cl.text("edits");
    edits = readTextFile(editsPath, "edits file");
    try
    {
      toporoot::parseEditsFile(edits);
    }
    catch (const std::invalid_argument& e)
    {
      throw RunError("the edits file '" + editsPath + "' cannot be used: " + e.what() + ".");
    }
  }

  // Until this run's summary.json is written, the folder does not claim a
  // finished analysis (batch skips folders that have one).
  std::error_code removed;
  std::filesystem::remove(path("summary.json"), removed);

  const auto start = std::chrono::steady_clock::now();
  std::vector<JsonObject> stepList;
  vtkNew<vtkImageStackReader> reader;
  reader->SetFileName(input.c_str());
  reader->SetVoxelSize(voxelSize(cl).data());
  // Without a sweep the scan is released to the analysis, which fills it in
  // place (held once, not twice); set before reading, so that the reader keeps
  // no cache of a VTK-read file beside it.
  if (!sweep)
    reader->ReleaseDataFlagOn();
  runPipeline(reader, progress);
  stepList.push_back(stepJson("read", secondsSince(start), toporoot::peakMemoryMB()));
  vtkImageData* image = reader->GetOutput();
  // What summary.json says of the input, taken now: the analysis may release it.
  int dims[3];
  double spacing[3];
  image->GetDimensions(dims);
  image->GetSpacing(spacing);
  const std::string scanType =
    image->GetPointData()->GetScalars() ? image->GetPointData()->GetScalars()->GetDataTypeAsString() : "none";
  // Edits of another sample are refused here, before a --sweep runs the analysis at
  // other thresholds (the analysis checks again when it gets them).
  if (!edits.empty())
  {
    const std::string refusal =
      vtkRootHierarchyEdits::CheckSample(edits, vtkRootAnalysis::GetSampleFingerprint(image));
    if (!refusal.empty())
      throw RunError("'" + editsPath + "': " + refusal);
  }

  analysis->SetInputConnection(reader->GetOutputPort());
  SweepReport sweepReport;
  std::vector<std::string> sweepWarnings;
  double readSpacing[3];
  image->GetSpacing(readSpacing);
  const std::string unit = spatialUnit(cl, reader->GetSpatialUnit(), readSpacing, sweepWarnings);
  if (sweep)
  {
    SweepRange range;
    if (cl.text("sweep") == "auto")
    {
      // Around S (given, or Otsu's): three grey levels either side, or for a
      // floating-point image three quarters of S - N either side (N as the
      // analysis at S puts it), in seven steps.
      vtkDataArray* scalars = image->GetPointData()->GetScalars();
      const bool floating =
        !scalars || scalars->GetDataType() == VTK_FLOAT || scalars->GetDataType() == VTK_DOUBLE;
      double s0 = analysis->GetShapeThreshold(), unit = 1;
      if (!cl.has("S") || floating)
      {
        runPipeline(analysis, progress);
        s0 = fieldValue(analysis->GetSegmentation(), "ShapeThreshold");
        if (floating)
          unit = (s0 - fieldValue(analysis->GetSegmentation(), "NeighbourhoodThreshold")) / 4;
      }
      if (!(unit > 0))
        throw UsageError("--sweep auto cannot find a range (N = S here): give --sweep from:to:step.");
      range = { s0 - 3 * unit, s0 + 3 * unit, unit };
    }
    else
      range = parseSweepRange(cl.text("sweep"));
    sweepReport = runThresholdSweep(analysis, range, cl.has("sweep-margins"), true);
    if (!cl.has("S") && sweepReport.chosen)
    {
      analysis->AutomaticShapeThresholdOff();
      analysis->SetShapeThreshold(sweepReport.chosenS);
    }
    const toporoot::Plateau& pl = sweepReport.plateau;
    if (!pl.found)
      sweepWarnings.push_back("the sweep found no plateau (no three thresholds in a row whose nodal root counts and "
                              "total lengths agree within 10 %): the results depend on S, so read them with care "
                              "(sweep.csv), or widen the sweep.");
    else if (cl.has("S") && (cl.number("S") < sweepReport.rows[pl.first].s || cl.number("S") > sweepReport.rows[pl.last].s))
      sweepWarnings.push_back("S = " + cl.text("S") + " lies outside the plateau of the sweep (S " +
        numberText(sweepReport.rows[pl.first].s) + " to " + numberText(sweepReport.rows[pl.last].s) +
        "), where the results change with S: S = " + numberText(sweepReport.chosenS) + " is in it.");
  }
  // The edits were made at one threshold: set after the sweep, which tries others.
  if (!edits.empty())
    analysis->SetEdits(edits.c_str());
  runPipeline(analysis, progress);
  vtkTable* log = analysis->GetSteps();
  for (vtkIdType r = 0; r < log->GetNumberOfRows(); ++r)
    stepList.push_back(stepJson(log->GetValue(r, 0).ToString(), log->GetValue(r, 1).ToDouble(),
      log->GetValue(r, 2).ToDouble()));

  const auto writing = std::chrono::steady_clock::now();
  vtkImageData* segmentation = analysis->GetSegmentation();
  vtkPolyData* hierarchy = analysis->GetHierarchy();
  for (vtkDataObject* data : { static_cast<vtkDataObject*>(segmentation),
         static_cast<vtkDataObject*>(analysis->GetSkeleton()), static_cast<vtkDataObject*>(hierarchy) })
    setSpatialUnit(data, unit);
  writeData(segmentation, path("segmentation.vti"));
  writeData(analysis->GetSkeleton(), path("skeleton.vtp"));
  writeData(hierarchy, path("hierarchy.vtp"));
  writeTraitTables(analysis->GetLevelTraits(), analysis->GetRootTraits(), analysis->GetSystemTraits(), dir, unit);
  writeTraitCsv(analysis->GetWhorls(), path("whorls.csv"), unit);
  writeRsml(hierarchy, path("roots.rsml"), unit);
  if (sweep)
    writeSweep(sweepReport, dir);
  stepList.push_back(stepJson("write", secondsSince(writing), toporoot::peakMemoryMB()));

  JsonObject in;
  in.text("path", input)
    .numbers("dimensions", { double(dims[0]), double(dims[1]), double(dims[2]) })
    .numbers("spacing", { spacing[0], spacing[1], spacing[2] })
    .text("unit", unit)
    .text("type", scanType)
    .text("fingerprint", vtkTopoRootFieldData::GetString(hierarchy->GetFieldData(), "SampleFingerprint"));
  std::vector<std::string> warnings = sweepWarnings;
  // Every edit that no longer applies is said (a warning, and here), never dropped in silence.
  JsonObject editsJson;
  if (!edits.empty())
  {
    std::vector<std::string> report;
    if (auto* r = vtkStringArray::SafeDownCast(hierarchy->GetFieldData()->GetAbstractArray("EditsReport")))
      for (vtkIdType i = 0; i < r->GetNumberOfValues(); ++i)
        report.push_back(r->GetValue(i)); // those that do not apply were warnings on stderr too
    const double notApplied = fieldValue(hierarchy, "EditsNotApplied");
    editsJson.text("file", editsPath)
      .number("applied", fieldValue(hierarchy, "EditsApplied"))
      .number("not_applied", notApplied)
      .number("tolerance", fieldValue(hierarchy, "EditsTolerance"))
      .texts("report", report);
  }
  if (auto* w = vtkStringArray::SafeDownCast(hierarchy->GetFieldData()->GetAbstractArray("Warnings")))
    for (vtkIdType i = 0; i < w->GetNumberOfValues(); ++i)
      warnings.push_back(w->GetValue(i));
  // What was decided, and from what.
  auto text = [&](const char* name) {
    auto* a = vtkStringArray::SafeDownCast(hierarchy->GetFieldData()->GetAbstractArray(name));
    return a && a->GetNumberOfValues() > 0 ? a->GetValue(0) : std::string();
  };
  JsonObject decisions;
  const bool taproot = fieldValue(hierarchy, "Taproot") != 0;
  decisions.text("mode", taproot ? "taproot (--taproot): the primary root, continued from the end of the thickest "
                                   "branch, is level 1"
                                 : "crown: a stem (level 0), nodal roots from its region (level 1)");
  if (!taproot)
    decisions
      .text("stem", "found " + (text("StemSource") == "cycle breaking" ? std::string("once, by cycle breaking") : "by the hierarchy") +
        " as the longest path through points at least " + numberText(fieldValue(hierarchy, "StemThreshold")) +
        " thick (" + numberText(fieldValue(hierarchy, "StemThresholdRaised")) +
        " times raised above roots the path ran into), ending " +
        (text("StemEnd") == "threshold" ? "where that threshold does (--stem-end threshold)"
                                        : "where its radius profile drops"))
      .number("stem_threshold", fieldValue(hierarchy, "StemThreshold"));
  decisions.text("shape_threshold", sweep && sweepReport.chosen && !cl.has("S")
      ? "chosen in the plateau of the sweep (the middle of S " + numberText(sweepReport.rows[sweepReport.plateau.first].s) +
        " to " + numberText(sweepReport.rows[sweepReport.plateau.last].s) + ")"
      : cl.has("S") ? "given (--S)" : "Otsu's threshold of the image's histogram");
  decisions.text("growth_direction",
    fieldValue(hierarchy, "GrowthFromSkeleton") != 0
      ? std::string(taproot ? "the primary root's axis" : "the stem's axis") + ", from its free end towards the roots"
      : "given (--growth)");
  decisions.text("continuation", text("Continuation") == "reach"
      ? "the thesis' rule: the deepest child continues a root (--continuation reach)"
      : "the child that best continues a root's direction and thickness");
  JsonObject summary;
  summary.text("toporoot_version", toporoot::kVersion)
    .object("input", in)
    .number("shape_threshold", fieldValue(segmentation, "ShapeThreshold"))
    .number("neighbourhood_threshold", fieldValue(segmentation, "NeighbourhoodThreshold"))
    .number("kernel_threshold", fieldValue(segmentation, "KernelThreshold"))
    .object("segmentation", JsonObject::fromFieldData(segmentation->GetFieldData()))
    .object("skeleton",
      JsonObject::fromFieldData(analysis->GetSkeleton()->GetFieldData(), { segmentation->GetFieldData() }))
    .object("hierarchy",
      JsonObject::fromFieldData(
        hierarchy->GetFieldData(), { segmentation->GetFieldData(), analysis->GetSkeleton()->GetFieldData() }))
    .object("decisions", decisions)
    .texts("warnings", warnings);
  if (!edits.empty())
    summary.object("edits", editsJson);
  if (sweep)
    summary.object("sweep", sweepJson(sweepReport));
  summary
    .object("system", JsonObject::fromTraitRow(analysis->GetSystemTraits(), 0, unit))
    .objects("steps", stepList)
    .number("seconds", secondsSince(start))
    .number("peak_memory_mb", toporoot::peakMemoryMB());
  writeTextFile(path("summary.json"), summary.str() + "\n");

  std::cerr << "toporoot analyze: S " << numberText(fieldValue(segmentation, "ShapeThreshold")) << ", N "
            << numberText(fieldValue(segmentation, "NeighbourhoodThreshold")) << ", K "
            << numberText(fieldValue(segmentation, "KernelThreshold")) << "; Betti "
            << bettiText(segmentation, "BettiBefore") << " -> " << bettiText(segmentation, "BettiAfter") << "; "
            << numberText(std::round(secondsSince(start) * 100) / 100) << " s; results in " << dir << "\n";
  for (const std::string& w : warnings)
    std::cerr << "toporoot analyze: warning: " << w << "\n";
  printLevelTraits(analysis->GetLevelTraits(), std::cout, format, unit);
  return 0;
}

} // namespace toporootcli
