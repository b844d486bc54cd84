// toporoot simplify <input> --S .. [--N ..] [--K ..] [--mode ..] --out seg.vti
#include "CommandLine.h"
#include "Commands.h"
#include "FieldText.h"
#include "OutputFiles.h"
#include "Pipeline.h"
#include "ResultTable.h"

#include "vtkHollowStemFill.h"
#include "vtkImageData.h"
#include "vtkImageStackReader.h"
#include "vtkNew.h"
#include "vtkTopologicalSimplification.h"

#include <chrono>
#include <cmath>
#include <iostream>

namespace toporootcli
{

int runSimplify(const Arguments& args)
{
  CommandLine cl("simplify",
    "Topological simplification: removes islands, handles and cavities of the shape\n"
    "{voxels >= S} with the least geometric change, choosing globally among candidate cuts\n"
    "(inside the shape, outside the kernel {>= K}) and fills (outside the shape, inside the\n"
    "neighbourhood {>= N}). Writes the segmentation (arrays Label and Edit) as .vti.");
  cl.addImageInput();
  cl.addOption("S", "value", "shape threshold");
  cl.addOption("N", "value", "neighbourhood threshold, <= S (default: from the histogram)");
  cl.addOption("K", "value", "kernel threshold, >= S (default: from the histogram)");
  cl.addOption("mode", "global|cut|fill|greedy|morphological",
    "solver, or morphological candidates (opening/closing)", "global");
  cl.addOption("radius", "r", "ball radius of the morphological mode, in world units", "1");
  cl.addOption("cost", "unit|intensity|gradient", "geometric cost of a voxel", "intensity");
  cl.addConnectivity();
  cl.addFlag("fill-hollow",
    "fill hollow stems first (thesis 3.4.1), with the same S and N; an automatic N is\n"
    "computed once, from the histogram of the input as read, and used by both steps");
  cl.addOption("time-limit", "seconds", "for the local search in large pieces", "60");
  cl.addOption("window", "n", "free nodes re-optimised at once by the local search", "12");
  cl.addOption("exact-limit", "n", "pieces up to this many free nodes are solved exactly", "20");
  cl.addOption("bridge-rounds", "n", "rounds of bridge refinement (0 disables)", "2");
  cl.addOption("out", "seg.vti", "where to write the segmentation");
  cl.addOption("candidates", "map.vti", "also write the candidate map (arrays Candidate, NodeId)");
  cl.addSummaryOptions();
  if (cl.parseOrHelp(args))
    return 0;
  const std::string input = cl.text("input");
  const std::string out = cl.text("out");
  checkOutputPath(input, out, "out");
  if (cl.has("candidates"))
    checkOutputPath(input, cl.text("candidates"), "candidates");
  const std::string mode =
    cl.choice("mode", { "global", "cut", "fill", "greedy", "morphological" });
  const std::string cost = cl.choice("cost", { "unit", "intensity", "gradient" });
  const std::string format = cl.format();
  const int connectivity = cl.connectivity();
  const double s = cl.number("S");
  const bool progress = cl.progress();

  vtkNew<vtkImageStackReader> reader;
  reader->SetFileName(input.c_str());
  vtkNew<vtkHollowStemFill> hollow;
  vtkNew<vtkTopologicalSimplification> simplify;
  if (cl.has("fill-hollow"))
  {
    hollow->SetInputConnection(reader->GetOutputPort());
    // The fill's output replaces the scan (same values but the filled
    // voxels): the scan is freed as soon as the fill has read it.
    reader->ReleaseDataFlagOn();
    hollow->SetShapeThreshold(s);
    hollow->SetConnectivity(connectivity);
    if (cl.has("N"))
    {
      hollow->AutomaticNeighbourhoodThresholdOff();
      hollow->SetNeighbourhoodThreshold(cl.number("N"));
    }
    simplify->SetInputConnection(hollow->GetOutputPort());
  }
  else
  {
    simplify->SetInputConnection(reader->GetOutputPort());
  }
  simplify->SetShapeThreshold(s);
  if (cl.has("N"))
  {
    simplify->AutomaticNeighbourhoodThresholdOff();
    simplify->SetNeighbourhoodThreshold(cl.number("N"));
  }
  if (cl.has("K"))
  {
    simplify->AutomaticKernelThresholdOff();
    simplify->SetKernelThreshold(cl.number("K"));
  }
  if (mode == "morphological")
  {
    simplify->SetCandidateMethod(vtkTopologicalSimplification::MORPHOLOGICAL);
    const double radius = cl.number("radius");
    if (!(radius > 0))
      throw UsageError("--radius must be positive.");
    simplify->SetMorphologicalRadius(radius);
  }
  else
  {
    simplify->SetMode(mode == "cut" ? vtkTopologicalSimplification::CUT_ONLY
        : mode == "fill"            ? vtkTopologicalSimplification::FILL_ONLY
        : mode == "greedy"          ? vtkTopologicalSimplification::GREEDY
                                    : vtkTopologicalSimplification::GLOBAL);
  }
  simplify->SetGeometricCost(cost == "unit" ? vtkTopologicalSimplification::UNIT_COST
      : cost == "gradient"                  ? vtkTopologicalSimplification::GRADIENT_COST
                                            : vtkTopologicalSimplification::INTENSITY_COST);
  simplify->SetConnectivity(connectivity);
  const double timeLimit = cl.seconds("time-limit");
  simplify->SetTimeLimit(timeLimit);
  const int window = cl.integer("window"), exact = cl.integer("exact-limit");
  if (window < 1 || window > 20)
    throw UsageError("--window must be between 1 and 20.");
  if (exact < 0 || exact > 30)
    throw UsageError("--exact-limit must be between 0 and 30.");
  simplify->SetWindowSize(window);
  simplify->SetExactLimit(exact);
  const int bridges = cl.integer("bridge-rounds");
  if (bridges < 0 || bridges > 10)
    throw UsageError("--bridge-rounds must be between 0 and 10.");
  simplify->SetBridgeRounds(bridges);
  simplify->SetGenerateCandidateMap(cl.has("candidates")); // 5 bytes per voxel nobody asked for

  const auto start = std::chrono::steady_clock::now();
  if (cl.has("fill-hollow") && !cl.has("N"))
  {
    // One N for both steps: the fill's, from the histogram of the scan.
    runPipeline(hollow, progress);
    simplify->AutomaticNeighbourhoodThresholdOff();
    simplify->SetNeighbourhoodThreshold(fieldValue(hollow->GetOutput(), "NeighbourhoodThreshold"));
  }
  runPipeline(simplify, progress);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  vtkImageData* segmentation = simplify->GetOutput(0);
  setSpatialUnit(segmentation, imageUnit(reader->GetSpatialUnit(), segmentation->GetSpacing()));
  writeData(segmentation, out);
  if (cl.has("candidates"))
    writeData(simplify->GetOutputDataObject(1), cl.text("candidates"));

  ResultTable table({ "input", "S", "N", "K", "mode", "betti_before", "betti_after",
    "geometric_cost", "voxels_cut", "voxels_filled", "seconds" });
  const bool thresholds = mode != "morphological";
  table.addRow({ input, numberText(s),
    thresholds ? numberText(fieldValue(segmentation, "NeighbourhoodThreshold")) : "-",
    thresholds ? numberText(fieldValue(segmentation, "KernelThreshold")) : "-", mode,
    bettiText(segmentation, "BettiBefore"), bettiText(segmentation, "BettiAfter"),
    numberText(fieldValue(segmentation, "GeometricCost")),
    numberText(fieldValue(segmentation, "VoxelsCut")),
    numberText(fieldValue(segmentation, "VoxelsFilled")), numberText(std::round(seconds * 100) / 100) });
  table.print(std::cout, format);
  if (fieldValue(segmentation, "TimeLimitReached") > 0)
    std::cerr << "toporoot: warning: the time limit cut the local search short; "
                 "a larger --time-limit may remove more features.\n";
  return 0;
}

int runFillHollow(const Arguments& args)
{
  CommandLine cl("fill-hollow",
    "Fills the hollow inside of stems and thick roots (thesis 3.4.1): {I >= N} is eroded\n"
    "towards {I >= S} keeping its topology, and the cavities left, with the voxels that\n"
    "close them, are raised to S. Writes the image I' as .vti.");
  cl.addImageInput();
  cl.addOption("S", "value", "shape threshold");
  cl.addOption("N", "value", "lower threshold that closes the hollows (default: from the histogram)");
  cl.addConnectivity();
  cl.addOption("out", "filled.vti", "where to write the filled image");
  cl.addSummaryOptions();
  if (cl.parseOrHelp(args))
    return 0;
  const std::string input = cl.text("input");
  const std::string out = cl.text("out");
  checkOutputPath(input, out, "out");
  const std::string format = cl.format();
  vtkNew<vtkImageStackReader> reader;
  reader->SetFileName(input.c_str());
  vtkNew<vtkHollowStemFill> hollow;
  hollow->SetInputConnection(reader->GetOutputPort());
  hollow->SetShapeThreshold(cl.number("S"));
  hollow->SetConnectivity(cl.connectivity());
  if (cl.has("N"))
  {
    hollow->AutomaticNeighbourhoodThresholdOff();
    hollow->SetNeighbourhoodThreshold(cl.number("N"));
  }
  runPipeline(hollow, cl.progress());
  vtkImageData* filled = hollow->GetOutput();
  setSpatialUnit(filled, imageUnit(reader->GetSpatialUnit(), filled->GetSpacing()));
  writeData(filled, out);
  ResultTable table({ "input", "S", "N", "voids_filled", "voxels_changed" });
  table.addRow({ input, numberText(cl.number("S")),
    numberText(fieldValue(filled, "NeighbourhoodThreshold")),
    numberText(fieldValue(filled, "VoidsFilled")), numberText(fieldValue(filled, "VoxelsChanged")) });
  table.print(std::cout, format);
  return 0;
}

} // namespace toporootcli
