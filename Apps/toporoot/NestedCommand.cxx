// toporoot nested <input> [--levels a,b,c | --masks] [--strategy ..] --out nest.vti
#include "CommandLine.h"
#include "Commands.h"
#include "FieldText.h"
#include "OutputFiles.h"
#include "Pipeline.h"
#include "ResultTable.h"
#include "StrictNumbers.h"

#include "vtkImageData.h"
#include "vtkImageStackReader.h"
#include "vtkNestedTopologicalSimplification.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include <cmath>
#include <iostream>
#include <sstream>

namespace toporootcli
{
namespace
{
std::vector<std::string> splitCommas(const std::string& text)
{
  std::vector<std::string> parts;
  std::stringstream s(text);
  for (std::string part; std::getline(s, part, ',');)
    parts.push_back(part);
  return parts;
}

std::string cell(vtkTable* t, vtkIdType row, const char* column)
{
  const vtkVariant v = t->GetValueByName(row, column);
  return v.IsString() ? v.ToString() : numberText(v.ToDouble());
}
} // namespace

int runNested(const Arguments& args)
{
  CommandLine cl("nested",
    "Topological simplification of nested shapes T1 in T2 in ... in Tn (thesis ch. 4): every\n"
    "shape as simple as possible with the least change, the results still nested. Shapes are\n"
    "the level sets {I >= level} of a grayscale image (--levels), binary masks (--masks), or\n"
    "a nesting-index image (per voxel the first shape holding it, 1..n; 0 none). Writes the\n"
    "simplified nesting index (array NestingIndex) as .vti and prints one row per shape.");
  cl.addPositional("input",
    "image file, slice folder or wildcard; --masks: mask files, innermost first, a,b,c");
  cl.addOption("levels", "a,b,c", "level-set mode: the levels, in any order (shape 1 = highest)");
  cl.addFlag("masks", "the input is a list of nested binary masks (nonzero = in)");
  cl.addOption("strategy", "beam|propagation|optimal", "conflict-free labelling search", "beam");
  cl.addOption("beam-width", "B", "states kept by beam search", "1");
  cl.addOption("time-limit", "seconds", "for the search; the best nested result found is kept", "600");
  cl.addOption("K", "value", "level sets: kernel {I >= K} (>= the highest level; default one voxel)");
  cl.addOption("N", "value", "level sets: neighbourhood {I >= N} (<= the lowest level; default all)");
  cl.addOption("cost", "auto|unit|intensity|gradient",
    "geometric cost of a voxel (auto: gradient for level sets, unit otherwise)", "auto");
  cl.addConnectivity();
  cl.addOption("bridge-rounds", "n", "bridge refinement rounds of each shape", "2");
  cl.addOption("out", "nest.vti", "where to write the simplified nesting index");
  cl.addOption("table", "shapes.csv", "also write the per-shape table as CSV");
  cl.addSummaryOptions();
  if (cl.parseOrHelp(args))
    return 0;
  const std::string input = cl.text("input");
  const std::string out = cl.text("out");
  const bool masks = cl.has("masks");
  if (masks && cl.has("levels"))
    throw UsageError("--levels and --masks are two ways to give the shapes; choose one.");
  if (!cl.has("levels") && (cl.has("K") || cl.has("N")))
    throw UsageError("--K and --N are thresholds of the image: they need --levels.");
  const std::vector<std::string> inputs = masks ? splitCommas(input) : std::vector<std::string>{ input };
  for (const std::string& file : inputs)
    checkOutputPath(file, out, "out");
  if (cl.has("table"))
    for (const std::string& file : inputs)
      checkOutputPath(file, cl.text("table"), "table", ".csv");
  const std::string strategy = cl.choice("strategy", { "beam", "propagation", "optimal" });
  const std::string cost = cl.choice("cost", { "auto", "unit", "intensity", "gradient" });
  const std::string format = cl.format();
  const int beamWidth = cl.integer("beam-width");
  if (beamWidth < 1)
    throw UsageError("--beam-width must be at least 1.");
  const double timeLimit = cl.seconds("time-limit");
  const int bridges = cl.integer("bridge-rounds");
  if (bridges < 0 || bridges > 10)
    throw UsageError("--bridge-rounds must be between 0 and 10.");

  vtkNew<vtkNestedTopologicalSimplification> nested;
  std::vector<vtkSmartPointer<vtkImageStackReader>> readers;
  for (const std::string& file : inputs)
  {
    auto reader = vtkSmartPointer<vtkImageStackReader>::New();
    reader->SetFileName(file.c_str());
    nested->AddInputConnection(reader->GetOutputPort());
    readers.push_back(reader);
  }
  if (cl.has("levels"))
  {
    const std::vector<double> levels = cl.numbers("levels", 0, "the thresholds t1,t2,...");
    nested->SetInputMode(vtkNestedTopologicalSimplification::LEVEL_SETS);
    nested->SetNumberOfLevels(static_cast<int>(levels.size()));
    for (size_t i = 0; i < levels.size(); ++i)
      nested->SetLevel(static_cast<int>(i), levels[i]);
    if (cl.has("K"))
    {
      nested->UseKernelThresholdOn();
      nested->SetKernelThreshold(cl.number("K"));
    }
    if (cl.has("N"))
    {
      nested->UseNeighbourhoodThresholdOn();
      nested->SetNeighbourhoodThreshold(cl.number("N"));
    }
  }
  else
  {
    nested->SetInputMode(masks ? vtkNestedTopologicalSimplification::MASKS
                               : vtkNestedTopologicalSimplification::NESTING_INDEX);
  }
  nested->SetStrategy(strategy == "propagation" ? vtkNestedTopologicalSimplification::PROPAGATION
      : strategy == "optimal"                   ? vtkNestedTopologicalSimplification::OPTIMAL
                                                : vtkNestedTopologicalSimplification::BEAM);
  nested->SetBeamWidth(beamWidth);
  nested->SetTimeLimit(timeLimit);
  nested->SetGeometricCost(cost == "unit" ? vtkNestedTopologicalSimplification::UNIT_COST
      : cost == "intensity"               ? vtkNestedTopologicalSimplification::INTENSITY_COST
      : cost == "gradient"                ? vtkNestedTopologicalSimplification::GRADIENT_COST
                                          : vtkNestedTopologicalSimplification::AUTOMATIC_COST);
  nested->SetConnectivity(cl.connectivity());
  nested->SetBridgeRounds(bridges);
  runPipeline(nested, cl.progress());

  vtkImageData* result = nested->GetOutput(0);
  vtkTable* shapes = vtkTable::SafeDownCast(nested->GetOutputDataObject(1));
  writeData(result, out);
  if (cl.has("table"))
    writeTableCsv(shapes, cl.text("table"));

  const bool levels = cl.has("levels");
  std::vector<std::string> columns{ "shape" };
  if (levels)
    columns.push_back("level");
  for (const char* c : { "betti_before", "betti_after", "betti_independent", "geometric_cost",
         "voxels_cut", "voxels_filled" })
    columns.push_back(c);
  ResultTable table(columns);
  for (vtkIdType row = 0; row < shapes->GetNumberOfRows(); ++row)
  {
    auto betti = [&](const char* suffix) {
      return cell(shapes, row, (std::string("b0_") + suffix).c_str()) + "/" +
        cell(shapes, row, (std::string("b1_") + suffix).c_str()) + "/" +
        cell(shapes, row, (std::string("b2_") + suffix).c_str());
    };
    std::vector<std::string> cells{ cell(shapes, row, "shape") };
    if (levels)
      cells.push_back(row + 1 < shapes->GetNumberOfRows() ? cell(shapes, row, "level") : "-");
    cells.push_back(betti("before"));
    cells.push_back(betti("after"));
    cells.push_back(betti("independent"));
    cells.push_back(cell(shapes, row, "geometric_cost"));
    cells.push_back(cell(shapes, row, "voxels_cut"));
    cells.push_back(cell(shapes, row, "voxels_filled"));
    table.addRow(cells);
  }
  table.print(std::cout, format);
  if (format == "table")
    std::cout << "strategy " << strategy << ": " << numberText(fieldValue(result, "InitialConflicts"))
              << " conflicts between shapes resolved, "
              << numberText(fieldValue(result, "IndependentViolationVoxels"))
              << " voxels out of nesting if each shape were simplified alone; "
              << numberText(fieldValue(result, "StatesExpanded")) << " states expanded, "
              << numberText(fieldValue(result, "ShapeSolves")) << " shape solves; search "
              << numberText(std::round(fieldValue(result, "SecondsSearch") * 100) / 100) << " s, candidates "
              << numberText(std::round(fieldValue(result, "SecondsCandidates") * 100) / 100) << " s\n";
  if (fieldValue(result, "ShapeTimeLimitReached") > 0)
    std::cerr << "toporoot: warning: some shape's labelling ran out of its time and is not exact.\n";
  if (fieldValue(result, "TimeLimitReached") > 0)
    std::cerr << "toporoot: warning: the time limit stopped the search; the result is nested but "
                 "may not be the best; a larger --time-limit may lower its cost.\n";
  return 0;
}

} // namespace toporootcli
