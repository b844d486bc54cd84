// toporoot skeleton <seg.vti> --out skel.vtp
#include "CommandLine.h"
#include "Commands.h"
#include "FieldText.h"
#include "OutputFiles.h"
#include "Pipeline.h"
#include "ResultTable.h"

#include "vtkDataObject.h"
#include "vtkImageStackReader.h"
#include "vtkNew.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRootSkeleton.h"

#include <chrono>
#include <cmath>
#include <iostream>

namespace toporootcli
{

int runSkeleton(const Arguments& args)
{
  CommandLine cl("skeleton",
    "Curve skeleton with thickness of a binary segmentation (e.g. the output of\n"
    "'toporoot simplify'): one polyline per branch, Radius at every point. Spurious end\n"
    "branches (reaching less than ratio x R beyond the junction's ball) are pruned.");
  cl.addPositional("input", "binary mask: .vti from 'toporoot simplify', or any 3D image file");
  cl.addOption("array", "name", "mask array (default: Label if present, else the active scalars)");
  cl.addOption("prune-ratio", "r", "pruning ratio (0 keeps every branch)", "0.75");
  cl.addOption("min-length", "l", "also prune end branches protruding less than l (world units)", "0");
  cl.addOption("noise-voxels", "v", "and those protruding less than v voxels (surface noise)", "3");
  cl.addOption("min-aspect", "a", "and those protruding less than a x their own radius (bumps)", "5");
  cl.addOption("resolution", "r",
    "the smallest detail the scan resolves (world units; default: the voxel size): --noise-voxels counts in r "
    "and --min-aspect takes radii of at least r");
  cl.addOption("smoothing", "n", "smoothing passes over branch points", "2");
  cl.addConnectivity();
  cl.addOption("out", "skel.vtp", "where to write the skeleton");
  cl.addSummaryOptions();
  if (cl.parseOrHelp(args))
    return 0;
  const std::string input = cl.text("input");
  const std::string out = cl.text("out");
  checkOutputPath(input, out, "out", ".vtp");
  const std::string format = cl.format();
  const double ratio = cl.number("prune-ratio"), minimum = cl.number("min-length"),
               noise = cl.number("noise-voxels"), aspect = cl.number("min-aspect");
  const int smoothing = cl.integer("smoothing");
  const double resolution = cl.positiveLength("resolution", 0.0); // 0: the voxel size
  if (ratio < 0 || minimum < 0 || noise < 0 || aspect < 0 || smoothing < 0)
    throw UsageError(
      "--prune-ratio, --min-length, --noise-voxels, --min-aspect and --smoothing must not be negative.");

  vtkNew<vtkImageStackReader> reader;
  reader->SetFileName(input.c_str());
  // Only the mask array is read from a .vti (a segmentation's Edit is not needed).
  reader->SetPointArrayName(cl.has("array") ? cl.text("array").c_str() : "Label");
  vtkNew<vtkRootSkeleton> skeleton;
  skeleton->SetInputConnection(reader->GetOutputPort());
  skeleton->SetPruneRatio(ratio);
  skeleton->SetMinimumLength(minimum);
  skeleton->SetNoiseVoxels(noise);
  skeleton->SetMinimumAspectRatio(aspect);
  skeleton->SetResolution(resolution);
  skeleton->SetSmoothingIterations(smoothing);
  skeleton->SetConnectivity(cl.connectivity());
  // The mask array: explicit, else Label when the file has one, else the scalars.
  runPipeline(reader, cl.progress());
  vtkPointData* pd = reader->GetOutput()->GetPointData();
  const std::string array = cl.has("array") ? cl.text("array") : (pd->GetArray("Label") ? "Label" : "");
  if (!array.empty())
  {
    if (!pd->GetArray(array.c_str()))
      throw RunError("'" + input + "' has no point array '" + array + "'.");
    skeleton->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, array.c_str());
  }
  const auto start = std::chrono::steady_clock::now();
  runPipeline(skeleton, cl.progress());
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  vtkPolyData* result = skeleton->GetOutput();
  setSpatialUnit(result, imageUnit(reader->GetSpatialUnit(), reader->GetOutput()->GetSpacing()));
  writeData(result, out);
  ResultTable table({ "input", "branches", "junctions", "ends", "components", "cycles",
    "total_length", "pruned", "seconds" });
  table.addRow({ input, numberText(fieldValue(result, "Branches")),
    numberText(fieldValue(result, "Junctions")), numberText(fieldValue(result, "Ends")),
    numberText(fieldValue(result, "Components")), numberText(fieldValue(result, "Cycles")),
    numberText(std::round(fieldValue(result, "TotalLength") * 100) / 100),
    numberText(fieldValue(result, "PrunedBranches")), numberText(std::round(seconds * 100) / 100) });
  table.print(std::cout, format);
  return 0;
}

} // namespace toporootcli
