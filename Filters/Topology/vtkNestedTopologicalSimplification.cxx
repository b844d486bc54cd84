#include "vtkNestedTopologicalSimplification.h"

#include "vtkTopoRootArrayRange.h"
#include "vtkTopoRootFieldData.h"
#include "vtkTopoRootImageInput.h"
#include "vtkTopoRootProgress.h"
#include "vtkTopoRootRequest.h"

#include "NestedSimplification.h"

#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedShortArray.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

vtkStandardNewMacro(vtkNestedTopologicalSimplification);

namespace
{
const char* inputModeName(int mode)
{
  switch (mode)
  {
    case vtkNestedTopologicalSimplification::NESTING_INDEX:
      return "nesting index";
    case vtkNestedTopologicalSimplification::MASKS:
      return "masks";
    default:
      return "level sets";
  }
}

toporoot::NestedStrategy strategyOf(int s)
{
  return s == vtkNestedTopologicalSimplification::PROPAGATION ? toporoot::NestedStrategy::Propagation
    : s == vtkNestedTopologicalSimplification::OPTIMAL        ? toporoot::NestedStrategy::Optimal
                                                              : toporoot::NestedStrategy::Beam;
}

// A point array of `image` as a 0/1 mask; "" or the reason it cannot be.
std::string pointMask(vtkImageData* image, const std::string& name, const char* role,
  const toporoot::GridDims& dims, std::vector<uint8_t>& mask)
{
  vtkDataArray* array = image->GetPointData()->GetArray(name.c_str());
  if (!array)
    return std::string("The ") + role + " array '" + name + "' is not a point array of the input.";
  const vtkTopoRootImageInput input(image, array, vtkDataObject::FIELD_ASSOCIATION_POINTS);
  if (!input.IsValid())
    return input.GetError();
  if (!(input.GetDims() == dims))
    return std::string("The ") + role + " array does not cover the image.";
  mask = input.NonzeroMask();
  return "";
}

void addColumn(vtkTable* table, const char* name, int64_t rows,
  const std::function<double(int64_t)>& value, bool integer)
{
  vtkSmartPointer<vtkDataArray> a;
  if (integer)
    a = vtkSmartPointer<vtkTypeInt64Array>::New();
  else
    a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfTuples(rows);
  for (int64_t r = 0; r < rows; ++r)
    a->SetTuple1(r, value(r));
  table->AddColumn(a);
}
} // namespace

vtkNestedTopologicalSimplification::vtkNestedTopologicalSimplification()
{
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

void vtkNestedTopologicalSimplification::SetLevel(int i, double value)
{
  if (i < 0)
    return;
  if (static_cast<size_t>(i) >= this->Levels.size())
    this->Levels.resize(static_cast<size_t>(i) + 1, 0.0);
  if (this->Levels[i] != value || static_cast<size_t>(i) + 1 == this->Levels.size())
  {
    this->Levels[i] = value;
    this->Modified();
  }
}

double vtkNestedTopologicalSimplification::GetLevel(int i) const
{
  return i >= 0 && static_cast<size_t>(i) < this->Levels.size() ? this->Levels[i] : 0.0;
}

void vtkNestedTopologicalSimplification::SetNumberOfLevels(int n)
{
  n = std::max(0, n);
  if (static_cast<size_t>(n) != this->Levels.size())
  {
    this->Levels.resize(static_cast<size_t>(n), 0.0);
    this->Modified();
  }
}

void vtkNestedTopologicalSimplification::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "InputMode: " << inputModeName(this->InputMode) << "\n";
  os << indent << "Levels:";
  for (double l : this->Levels)
    os << " " << l;
  os << "\n";
  os << indent << "KernelArrayName: " << this->KernelArrayName << "\n";
  os << indent << "NeighbourhoodArrayName: " << this->NeighbourhoodArrayName << "\n";
  os << indent << "KernelThreshold: " << this->KernelThreshold
     << (this->UseKernelThreshold ? "" : " (unused)") << "\n";
  os << indent << "NeighbourhoodThreshold: " << this->NeighbourhoodThreshold
     << (this->UseNeighbourhoodThreshold ? "" : " (unused)") << "\n";
  os << indent << "Strategy: " << toporoot::nestedStrategyName(strategyOf(this->Strategy)) << "\n";
  os << indent << "BeamWidth: " << this->BeamWidth << "\n";
  os << indent << "TimeLimit: " << this->TimeLimit << "\n";
  os << indent << "ConflictChoice: " << this->ConflictChoice << "\n";
  os << indent << "GeometricCost: " << this->GeometricCost << "\n";
  os << indent << "Connectivity: " << this->Connectivity << "\n";
  os << indent << "ExactLimit: " << this->ExactLimit << "\n";
  os << indent << "BridgeRounds: " << this->BridgeRounds << "\n";
}

int vtkNestedTopologicalSimplification::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  return 1;
}

int vtkNestedTopologicalSimplification::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkImageData" : "vtkTable");
  return 1;
}

int vtkNestedTopologicalSimplification::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  vtkInformation* out = outputVector->GetInformationObject(0);
  if (!in)
    return 1;
  int extent[6];
  in->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  out->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  if (in->Has(vtkDataObject::SPACING()))
    out->CopyEntry(in, vtkDataObject::SPACING());
  if (in->Has(vtkDataObject::ORIGIN()))
    out->CopyEntry(in, vtkDataObject::ORIGIN());
  vtkDataObject::SetPointDataActiveScalarInfo(out, VTK_UNSIGNED_SHORT, 1);
  return 1;
}

int vtkNestedTopologicalSimplification::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return vtkTopoRootRequest::Run(this, [&] {
    vtkImageData* image = vtkImageData::GetData(inputVector[0], 0);
    vtkImageData* output = vtkImageData::GetData(outputVector, 0);
    vtkTable* table = vtkTable::GetData(outputVector, 1);
    const int connections = inputVector[0]->GetNumberOfInformationObjects();
    if (this->InputMode != MASKS && connections > 1)
    {
      vtkErrorMacro(<< "Several inputs are connected: set InputMode to MASKS to give one mask per "
                       "input, or connect one image.");
      return 0;
    }
    int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector, association);
    if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
    {
      vtkErrorMacro(<< "Select a point-data array: nested shapes are read from point data.");
      return 0;
    }
    const vtkTopoRootImageInput input(image, scalars, association, this->Connectivity);
    if (!input.IsValid())
    {
      vtkErrorMacro(<< input.GetError());
      return 0;
    }
    const toporoot::GridDims dims = input.GetDims();
    double spacing[3];
    image->GetSpacing(spacing);

    std::vector<float> converted; // only for array types the core does not read as they are
    std::vector<uint8_t> kernel, neighbourhood;
    toporoot::NestedShapes shapes;
    if (this->InputMode == LEVEL_SETS)
    {
      if (this->Levels.empty())
      {
        vtkErrorMacro(<< "No levels are set: give the levels whose level sets form the shapes.");
        return 0;
      }
      shapes = toporoot::nestedShapesFromLevels(input.Field(converted), dims, spacing, this->Levels);
      const double highest = shapes.levels.front(), lowest = shapes.levels.back();
      if (this->UseKernelThreshold)
      {
        if (!(this->KernelThreshold >= highest))
        {
          vtkErrorMacro(<< "KernelThreshold = " << this->KernelThreshold
                        << " is below the highest level " << highest
                        << ": the kernel must lie inside every shape.");
          return 0;
        }
        kernel = input.ThresholdMask(this->KernelThreshold);
        if (std::find(kernel.begin(), kernel.end(), 1) == kernel.end())
        {
          vtkErrorMacro(<< "KernelThreshold = " << this->KernelThreshold << " is above the largest value "
                        << input.GetMaximum() << ": the kernel would be empty.");
          return 0;
        }
      }
      if (this->UseNeighbourhoodThreshold)
      {
        if (!(this->NeighbourhoodThreshold <= lowest))
        {
          vtkErrorMacro(<< "NeighbourhoodThreshold = " << this->NeighbourhoodThreshold
                        << " is above the lowest level " << lowest
                        << ": the neighbourhood must hold every shape.");
          return 0;
        }
        neighbourhood = input.ThresholdMask(this->NeighbourhoodThreshold);
      }
    }
    else if (this->InputMode == NESTING_INDEX)
    {
      const std::vector<float> values = input.Intensities();
      std::vector<uint16_t> index(values.size());
      for (size_t v = 0; v < values.size(); ++v)
      {
        const float x = values[v];
        if (x < 0 || x > toporoot::kMaxNestedShapes || x != std::floor(x))
        {
          std::ostringstream s;
          const auto c = dims.coordinates(static_cast<int64_t>(v));
          s << "The nesting index must hold whole numbers from 0 to " << toporoot::kMaxNestedShapes
            << ", but voxel (" << c[0] << ", " << c[1] << ", " << c[2] << ") holds " << x << ".";
          vtkErrorMacro(<< s.str());
          return 0;
        }
        index[v] = static_cast<uint16_t>(x);
      }
      shapes = toporoot::nestedShapesFromIndex(std::move(index), dims, spacing);
    }
    else
    {
      std::vector<std::vector<uint8_t>> masks;
      for (int c = 0; c < connections; ++c)
      {
        vtkImageData* maskImage = vtkImageData::GetData(inputVector[0], c);
        vtkDataArray* maskScalars = c == 0 ? scalars : nullptr;
        const vtkTopoRootImageInput mask(maskImage, maskScalars, association, this->Connectivity);
        if (!mask.IsValid())
        {
          vtkErrorMacro(<< "Mask " << c + 1 << ": " << mask.GetError());
          return 0;
        }
        if (!(mask.GetDims() == dims))
        {
          vtkErrorMacro(<< "Mask " << c + 1 << " is " << mask.GetDims().toString()
                        << " voxels but mask 1 is " << dims.toString() << ": the masks must share one grid.");
          return 0;
        }
        masks.push_back(mask.NonzeroMask());
      }
      std::vector<const uint8_t*> pointers;
      for (const auto& m : masks)
        pointers.push_back(m.data());
      shapes = toporoot::nestedShapesFromMasks(pointers, dims, spacing);
    }
    std::string error;
    if (!this->KernelArrayName.empty())
      error = pointMask(image, this->KernelArrayName, "kernel", dims, kernel);
    if (error.empty() && !this->NeighbourhoodArrayName.empty())
      error = pointMask(image, this->NeighbourhoodArrayName, "neighbourhood", dims, neighbourhood);
    if (!error.empty())
    {
      vtkErrorMacro(<< error);
      return 0;
    }

    toporoot::NestedSimplificationParameters p;
    p.connectivity = input.GetConnectivity();
    p.cost = this->GeometricCost == AUTOMATIC_COST
      ? toporoot::defaultNestedCost(shapes)
      : static_cast<toporoot::GeometricCostType>(this->GeometricCost);
    p.bridgeRounds = this->BridgeRounds;
    p.solver.exactLimit = this->ExactLimit;
    p.search.strategy = strategyOf(this->Strategy);
    p.search.beamWidth = this->BeamWidth;
    p.search.timeLimitSeconds = this->TimeLimit;
    p.search.conflictChoice = this->ConflictChoice == 1 ? toporoot::ConflictChoice::SmallestDifference
                                                        : toporoot::ConflictChoice::LargestDifference;
    if (!(this->TimeLimit >= 0))
    {
      vtkErrorMacro(<< "TimeLimit must be a number of seconds, at least 0 (inf: no limit), not " << this->TimeLimit
                    << ".");
      return 0;
    }

    vtkTopoRootProgress progress(this);
    toporoot::NestedSimplificationResult r;
    r = toporoot::simplifyNestedShapes(shapes, p, kernel.empty() ? nullptr : kernel.data(),
      neighbourhood.empty() ? nullptr : neighbourhood.data(), &progress);

    output->CopyStructure(image);
    vtkNew<vtkUnsignedShortArray> index;
    index->SetName("NestingIndex");
    index->SetNumberOfTuples(static_cast<vtkIdType>(r.nestingIndex.size()));
    std::copy(r.nestingIndex.begin(), r.nestingIndex.end(), index->GetPointer(0));
    vtkTopoRootArrayRange::Store(index);
    output->GetPointData()->SetScalars(index);

    // The table: one row per shape, then the total.
    const int n = shapes.shapeCount;
    const int64_t rows = n + 1;
    auto shape = [&](int64_t row) -> const toporoot::NestedShapeReport* {
      return row < n ? &r.shapes[static_cast<size_t>(row)] : nullptr;
    };
    auto sum = [&](const std::function<double(const toporoot::NestedShapeReport&)>& f) {
      double total = 0;
      for (const auto& s : r.shapes)
        total += f(s);
      return total;
    };
    auto column = [&](const char* name, const std::function<double(const toporoot::NestedShapeReport&)>& f,
                    bool integer = true) {
      addColumn(table, name, rows, [&](int64_t row) { return shape(row) ? f(*shape(row)) : sum(f); }, integer);
    };
    vtkNew<vtkStringArray> names;
    names->SetName("shape");
    for (int i = 1; i <= n; ++i)
      names->InsertNextValue(std::to_string(i));
    names->InsertNextValue("total");
    table->AddColumn(names);
    if (shapes.isLevelSets())
      addColumn(table, "level", rows,
        [&](int64_t row) { return shape(row) ? shape(row)->level : std::nan(""); }, false);
    column("b0_before", [](const auto& s) { return double(s.before.b0); });
    column("b1_before", [](const auto& s) { return double(s.before.b1); });
    column("b2_before", [](const auto& s) { return double(s.before.b2); });
    column("b0_after", [](const auto& s) { return double(s.after.b0); });
    column("b1_after", [](const auto& s) { return double(s.after.b1); });
    column("b2_after", [](const auto& s) { return double(s.after.b2); });
    column("geometric_cost", [](const auto& s) { return s.geometricCost; }, false);
    column("voxels_cut", [](const auto& s) { return double(s.voxelsCut); });
    column("voxels_filled", [](const auto& s) { return double(s.voxelsFilled); });
    column("cuts", [](const auto& s) { return double(s.cutNodes); });
    column("fills", [](const auto& s) { return double(s.fillNodes); });
    column("cuts_removed", [](const auto& s) { return double(s.cutsRemoved); });
    column("fills_added", [](const auto& s) { return double(s.fillsAdded); });
    column("b0_independent", [](const auto& s) { return double(s.independent.b0); });
    column("b1_independent", [](const auto& s) { return double(s.independent.b1); });
    column("b2_independent", [](const auto& s) { return double(s.independent.b2); });

    using F = vtkTopoRootFieldData;
    const int64_t before[3] = { int64_t(sum([](const auto& s) { return double(s.before.b0); })),
      int64_t(sum([](const auto& s) { return double(s.before.b1); })),
      int64_t(sum([](const auto& s) { return double(s.before.b2); })) };
    const int64_t after[3] = { int64_t(sum([](const auto& s) { return double(s.after.b0); })),
      int64_t(sum([](const auto& s) { return double(s.after.b1); })),
      int64_t(sum([](const auto& s) { return double(s.after.b2); })) };
    for (vtkFieldData* fd : { output->GetFieldData(), table->GetFieldData() })
    {
      F::SetIntegers(fd, "ShapeCount", { n });
      F::SetIntegers(fd, "BettiBefore", { before[0], before[1], before[2] });
      F::SetIntegers(fd, "BettiAfter", { after[0], after[1], after[2] });
      F::SetNumber(fd, "GeometricCost", r.geometricCost);
      F::SetIntegers(fd, "Candidates", { r.candidates });
      F::SetIntegers(fd, "Overlaps", { r.overlaps });
      F::SetIntegers(fd, "InitialConflicts", { r.search.initialConflicts });
      F::SetIntegers(fd, "IndependentViolationVoxels", { r.independentViolationVoxels });
      F::SetIntegers(fd, "StatesExpanded", { r.search.statesExpanded });
      F::SetIntegers(fd, "StatesCreated", { r.search.statesCreated });
      F::SetIntegers(fd, "InfeasibleStates", { r.search.infeasibleStates });
      F::SetIntegers(fd, "ShapeSolves", { r.search.shapeSolves });
      F::SetIntegers(fd, "TimeLimitReached", { r.search.timeLimitReached ? 1 : 0 });
      F::SetIntegers(fd, "ShapeTimeLimitReached", { r.search.shapeTimeLimitReached ? 1 : 0 });
      F::SetIntegers(fd, "FellBackToPropagation", { r.search.fellBackToPropagation ? 1 : 0 });
      F::SetNumber(fd, "SecondsCandidates", r.seconds.candidates);
      F::SetNumber(fd, "SecondsSearch", r.seconds.search);
      F::SetNumber(fd, "SecondsOutput", r.seconds.output);
      F::SetString(fd, "InputMode", inputModeName(this->InputMode));
      F::SetString(fd, "Strategy", toporoot::nestedStrategyName(p.search.strategy));
      F::SetIntegers(fd, "BeamWidth", { this->BeamWidth });
      F::SetNumber(fd, "TimeLimit", this->TimeLimit);
      F::SetIntegers(fd, "ConflictChoice", { this->ConflictChoice });
      F::SetString(fd, "GeometricCostType", toporoot::geometricCostName(p.cost));
      F::SetIntegers(fd, "Connectivity", { this->Connectivity });
      F::SetIntegers(fd, "ExactLimit", { this->ExactLimit });
      F::SetIntegers(fd, "BridgeRounds", { this->BridgeRounds });
      if (shapes.isLevelSets())
      {
        vtkNew<vtkDoubleArray> levels;
        levels->SetName("Levels");
        for (double l : shapes.levels)
          levels->InsertNextValue(l);
        fd->RemoveArray("Levels");
        fd->AddArray(levels);
      }
      F::SetVersion(fd);
    }
    return 1;
  });
}
