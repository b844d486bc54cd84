#include "vtkTopologicalSimplification.h"

#include "vtkTopoRootArrayRange.h"
#include "vtkTopoRootFieldData.h"
#include "vtkTopoRootImageInput.h"
#include "vtkTopoRootProgress.h"
#include "vtkTopoRootRequest.h"

#include "Histogram.h"
#include "TopologicalSimplification.h"

#include "vtkCellData.h"
#include "vtkCharArray.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSignedCharArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <sstream>

vtkStandardNewMacro(vtkTopologicalSimplification);

namespace
{
const char* methodName(int m)
{
  switch (m)
  {
    case vtkTopologicalSimplification::MASKS:
      return "masks";
    case vtkTopologicalSimplification::MORPHOLOGICAL:
      return "morphological";
    default:
      return "thresholds";
  }
}

// A point (or cell) array of the input as a 0/1 mask, or an error.
bool maskFromArray(vtkImageData* image, int association, const std::string& name,
  const char* role, std::vector<uint8_t>& mask, std::string& error)
{
  vtkDataSetAttributes* attributes = association == vtkDataObject::FIELD_ASSOCIATION_CELLS
    ? static_cast<vtkDataSetAttributes*>(image->GetCellData())
    : static_cast<vtkDataSetAttributes*>(image->GetPointData());
  vtkDataArray* array = name.empty() ? nullptr : attributes->GetArray(name.c_str());
  if (!array)
  {
    error = std::string("The ") + role + " array '" + name + "' is not an array of the input.";
    return false;
  }
  if (array->GetNumberOfComponents() != 1)
  {
    error = std::string("The ") + role + " array '" + name + "' must have one component.";
    return false;
  }
  mask.resize(static_cast<size_t>(array->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
    mask[i] = array->GetComponent(i, 0) != 0 ? 1 : 0;
  return true;
}

// A VTK array that takes over the core's buffer (no copy), its range stored.
template <typename ArrayType, typename Value>
vtkSmartPointer<ArrayType> adoptArray(const char* name, toporoot::VoxelArray<Value>& values)
{
  static_assert(sizeof(typename ArrayType::ValueType) == sizeof(Value), "same layout");
  auto a = vtkSmartPointer<ArrayType>::New();
  a->SetName(name);
  const vtkIdType count = static_cast<vtkIdType>(values.size());
  a->SetArray(reinterpret_cast<typename ArrayType::ValueType*>(values.release()), count, 0,
    vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  vtkTopoRootArrayRange::Store(a);
  return a;
}
} // namespace

vtkTopologicalSimplification::vtkTopologicalSimplification()
{
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

void vtkTopologicalSimplification::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ShapeThreshold: " << this->ShapeThreshold << "\n";
  os << indent << "NeighbourhoodThreshold: " << this->NeighbourhoodThreshold
     << (this->AutomaticNeighbourhoodThreshold ? " (automatic)" : "") << "\n";
  os << indent << "KernelThreshold: " << this->KernelThreshold
     << (this->AutomaticKernelThreshold ? " (automatic)" : "") << "\n";
  os << indent << "CandidateMethod: " << methodName(this->CandidateMethod) << "\n";
  os << indent << "KernelArrayName: " << this->KernelArrayName << "\n";
  os << indent << "NeighbourhoodArrayName: " << this->NeighbourhoodArrayName << "\n";
  os << indent << "MorphologicalRadius: " << this->MorphologicalRadius << "\n";
  os << indent << "Mode: " << this->Mode << "\n";
  os << indent << "GeometricCost: " << this->GeometricCost << "\n";
  os << indent << "Connectivity: " << this->Connectivity << "\n";
  os << indent << "ExactLimit: " << this->ExactLimit << "\n";
  os << indent << "TimeLimit: " << this->TimeLimit << "\n";
  os << indent << "WindowSize: " << this->WindowSize << "\n";
  os << indent << "BridgeRounds: " << this->BridgeRounds << "\n";
  os << indent << "GenerateEdit: " << (this->GenerateEdit ? "on" : "off") << "\n";
  os << indent << "GenerateCandidateMap: " << (this->GenerateCandidateMap ? "on" : "off") << "\n";
}

int vtkTopologicalSimplification::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkTopologicalSimplification::RequestInformation(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->Superclass::RequestInformation(request, inputVector, outputVector);
  for (int port = 0; port < 2; ++port)
    vtkDataObject::SetPointDataActiveScalarInfo(
      outputVector->GetInformationObject(port), VTK_UNSIGNED_CHAR, 1);
  return 1;
}

int vtkTopologicalSimplification::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return vtkTopoRootRequest::Run(this, [&] {
    vtkImageData* image = vtkImageData::GetData(inputVector[0]);
    vtkImageData* segmentation = vtkImageData::GetData(outputVector, 0);
    vtkImageData* candidates = vtkImageData::GetData(outputVector, 1);

    int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector, association);
    const vtkTopoRootImageInput input(image, scalars, association, this->Connectivity);
    if (!input.IsValid())
    {
      vtkErrorMacro(<< input.GetError());
      return 0;
    }
    std::string error = input.CheckThreshold("ShapeThreshold", this->ShapeThreshold);
    if (!error.empty())
    {
      vtkErrorMacro(<< error);
      return 0;
    }
    std::vector<float> converted; // only for array types the core does not read as they are
    const toporoot::ScalarField intensity = input.Field(converted);
    const toporoot::GridDims dims = input.GetDims();

    if (!(this->TimeLimit >= 0))
    {
      vtkErrorMacro(<< "TimeLimit must be a number of seconds, at least 0 (inf: no limit), not " << this->TimeLimit
                    << ".");
      return 0;
    }
    toporoot::SimplificationParameters p;
    p.shapeThreshold = this->ShapeThreshold;
    p.connectivity = input.GetConnectivity();
    p.cost = static_cast<toporoot::GeometricCostType>(this->GeometricCost);
    p.solver.mode = static_cast<toporoot::SolverMode>(this->Mode);
    p.solver.exactLimit = this->ExactLimit;
    p.solver.timeLimitSeconds = this->TimeLimit;
    p.solver.windowSize = this->WindowSize;
    p.bridgeRounds = this->BridgeRounds;
    p.candidateMap = this->GenerateCandidateMap;
    p.edit = this->GenerateEdit;
    p.morphologicalRadius = this->MorphologicalRadius;
    p.method = static_cast<toporoot::CandidateMethod>(this->CandidateMethod);

    std::vector<uint8_t> kernelMask, neighbourhoodMask;
    if (p.method == toporoot::CandidateMethod::Masks)
    {
      if (!maskFromArray(image, association, this->KernelArrayName, "kernel", kernelMask, error) ||
        !maskFromArray(
          image, association, this->NeighbourhoodArrayName, "neighbourhood", neighbourhoodMask, error))
      {
        vtkErrorMacro(<< error);
        return 0;
      }
    }
    else if (p.method == toporoot::CandidateMethod::Thresholds)
    {
      p.neighbourhoodThreshold = this->NeighbourhoodThreshold;
      p.kernelThreshold = this->KernelThreshold;
      if (this->AutomaticNeighbourhoodThreshold || this->AutomaticKernelThreshold)
      {
        // A pass over the scan: only when a threshold comes from it.
        const toporoot::Histogram histogram(intensity, dims.voxelCount());
        if (this->AutomaticNeighbourhoodThreshold)
          p.neighbourhoodThreshold = toporoot::autoNeighbourhoodThreshold(histogram, p.shapeThreshold);
        if (this->AutomaticKernelThreshold)
          p.kernelThreshold = toporoot::autoKernelThreshold(histogram, p.shapeThreshold);
      }
      if (this->AutomaticNeighbourhoodThreshold && p.neighbourhoodThreshold >= p.shapeThreshold)
        vtkWarningMacro("The automatic neighbourhood threshold equals S = "
          << p.shapeThreshold << ": no voxel can be filled. Set N below S to allow fills.");
    }

    double spacing[3];
    image->GetSpacing(spacing);
    vtkTopoRootProgress progress(this);
    toporoot::SimplificationResult r;
    r = toporoot::simplifyTopology(intensity, dims, spacing, p,
      kernelMask.empty() ? nullptr : kernelMask.data(),
      neighbourhoodMask.empty() ? nullptr : neighbourhoodMask.data(), &progress);
    std::vector<float>().swap(converted); // before the outputs are made
    if (p.method == toporoot::CandidateMethod::Morphological && r.candidates.kernelVoxels == 0 &&
      r.cutsRemoved > 0)
    {
      vtkWarningMacro("The opening of the shape is empty: no part of the shape is protected.");
    }

    const bool cells = association == vtkDataObject::FIELD_ASSOCIATION_CELLS;
    auto attach = [&](vtkImageData* out, std::initializer_list<vtkDataArray*> arrays) {
      out->CopyStructure(image);
      vtkDataSetAttributes* a = cells ? static_cast<vtkDataSetAttributes*>(out->GetCellData())
                                      : static_cast<vtkDataSetAttributes*>(out->GetPointData());
      bool first = true;
      for (vtkDataArray* array : arrays)
      {
        if (first)
          a->SetScalars(array);
        else
          a->AddArray(array);
        first = false;
      }
    };
    auto label = adoptArray<vtkUnsignedCharArray>("Label", r.label);
    if (this->GenerateEdit)
      attach(segmentation, { label, adoptArray<vtkSignedCharArray>("Edit", r.edit) });
    else
      attach(segmentation, { label });
    if (this->GenerateCandidateMap)
    {
      auto code = adoptArray<vtkUnsignedCharArray>("Candidate", r.candidateMap);
      // The core keeps nodes sparse (blocks without candidates store nothing).
      toporoot::VoxelArray<int32_t> nodes = r.nodeOfVoxel.dense();
      auto node = adoptArray<vtkIntArray>("NodeId", nodes);
      attach(candidates, { code, node });
    }
    else
      candidates->CopyStructure(image);
    r.nodeOfVoxel = {};

    for (vtkImageData* out : { segmentation, candidates })
    {
      vtkFieldData* fd = out->GetFieldData();
      using F = vtkTopoRootFieldData;
      F::SetIntegers(fd, "BettiBefore", { r.before.b0, r.before.b1, r.before.b2 });
      F::SetIntegers(fd, "BettiAfter", { r.after.b0, r.after.b1, r.after.b2 });
      F::SetIntegers(fd, "EulerBefore", { r.before.euler });
      F::SetIntegers(fd, "EulerAfter", { r.after.euler });
      F::SetNumber(fd, "GeometricCost", r.geometricCost);
      F::SetIntegers(fd, "VoxelsCut", { r.voxelsCut });
      F::SetIntegers(fd, "VoxelsFilled", { r.voxelsFilled });
      F::SetIntegers(fd, "CutsRemoved", { r.cutsRemoved });
      F::SetIntegers(fd, "FillsAdded", { r.fillsAdded });
      F::SetIntegers(fd, "CandidateVoxels",
        { r.candidates.kernelVoxels, r.candidates.cutVoxels, r.candidates.fillVoxels });
      F::SetIntegers(fd, "Nodes", { r.kernelNodes, r.cutNodes, r.fillNodes, r.neighbourhoodNodes });
      F::SetIntegers(fd, "Edges", { r.edges });
      F::SetIntegers(fd, "Bridges", { r.bridgeNodes, r.bridgeVoxels });
      F::SetIntegers(fd, "Pieces", { r.solver.pieces });
      F::SetIntegers(fd, "PiecesSolved", { r.solver.exactPieces, r.solver.heuristicPieces });
      F::SetIntegers(fd, "FreeNodesSolved", { r.solver.exactFreeNodes, r.solver.heuristicFreeNodes });
      F::SetIntegers(fd, "LargestPiece", { r.solver.largestPiece });
      F::SetIntegers(fd, "TimeLimitReached", { r.solver.timeLimitReached ? 1 : 0 });
      F::SetNumber(fd, "SecondsCandidates", r.seconds.candidates);
      F::SetNumber(fd, "SecondsGraph", r.seconds.graph);
      F::SetNumber(fd, "SecondsSolve", r.seconds.solve);
      F::SetNumber(fd, "SecondsBetti", r.seconds.betti);
      F::SetNumber(fd, "ShapeThreshold", p.shapeThreshold);
      if (p.method == toporoot::CandidateMethod::Thresholds)
      {
        F::SetNumber(fd, "NeighbourhoodThreshold", p.neighbourhoodThreshold);
        F::SetNumber(fd, "KernelThreshold", p.kernelThreshold);
      }
      if (p.method == toporoot::CandidateMethod::Morphological)
        F::SetNumber(fd, "MorphologicalRadius", p.morphologicalRadius);
      F::SetString(fd, "CandidateMethod", methodName(this->CandidateMethod));
      F::SetString(fd, "Mode", toporoot::solverModeName(p.solver.mode));
      F::SetString(fd, "GeometricCostType",
        toporoot::geometricCostName(p.method == toporoot::CandidateMethod::Morphological
            ? toporoot::GeometricCostType::Unit
            : p.cost));
      F::SetIntegers(fd, "Connectivity", { this->Connectivity });
      F::SetIntegers(fd, "ExactLimit", { this->ExactLimit });
      F::SetNumber(fd, "TimeLimit", this->TimeLimit);
      F::SetIntegers(fd, "WindowSize", { this->WindowSize });
      F::SetIntegers(fd, "BridgeRounds", { this->BridgeRounds });
      F::SetVersion(fd);
    }
    return 1;
  });
}
