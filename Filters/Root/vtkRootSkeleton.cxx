#include "vtkRootSkeleton.h"

#include "vtkTopoRootFieldData.h"
#include "vtkTopoRootImageInput.h"
#include "vtkTopoRootProgress.h"
#include "vtkTopoRootRequest.h"

#include "CurveSkeleton.h"
#include "Parallel.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <sstream>

vtkStandardNewMacro(vtkRootSkeleton);

vtkRootSkeleton::vtkRootSkeleton()
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

void vtkRootSkeleton::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PruneRatio: " << this->PruneRatio << "\n";
  os << indent << "MinimumLength: " << this->MinimumLength << "\n";
  os << indent << "NoiseVoxels: " << this->NoiseVoxels << "\n";
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "MinimumAspectRatio: " << this->MinimumAspectRatio << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "Connectivity: " << this->Connectivity << "\n";
}

int vtkRootSkeleton::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkRootSkeleton::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return vtkTopoRootRequest::Run(this, [&] {
    const int threads = toporoot::workerCount(); // as vtkTopoRootRequest set it
    vtkImageData* image = vtkImageData::GetData(inputVector[0]);
    vtkPolyData* output = vtkPolyData::GetData(outputVector);
    int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector, association);
    const vtkTopoRootImageInput input(image, scalars, association, this->Connectivity);
    if (!input.IsValid())
    {
      vtkErrorMacro(<< input.GetError());
      return 0;
    }
    // A binary mask: zero and at most one other, positive, value.
    if (!input.IsBinary())
    {
      vtkErrorMacro("Array '" << (input.GetScalars()->GetName() ? input.GetScalars()->GetName() : "")
                              << "' is not a binary mask (values other than 0 and one positive "
                                 "value); segment it first, e.g. with TopoRoot Topological "
                                 "Simplification, and use its Label array.");
      return 0;
    }
    if (input.GetMaximum() == 0)
    {
      vtkErrorMacro("The mask is empty: there is no shape to skeletonise.");
      return 0;
    }
    // A byte mask (the simplification's Label) is read where it is; other
    // types are copied to bytes first.
    vtkDataArray* maskArray = input.GetScalars();
    const bool bytes = (maskArray->GetDataType() == VTK_UNSIGNED_CHAR || maskArray->GetDataType() == VTK_CHAR ||
                         maskArray->GetDataType() == VTK_SIGNED_CHAR) &&
      maskArray->GetNumberOfComponents() == 1 && maskArray->HasStandardMemoryLayout();
    std::vector<uint8_t> copied;
    if (!bytes)
      copied = input.NonzeroMask();
    const uint8_t* mask = bytes ? static_cast<const uint8_t*>(maskArray->GetVoidPointer(0)) : copied.data();

    double spacing[3], origin[3];
    image->GetSpacing(spacing);
    image->GetOrigin(origin);
    if (association == vtkDataObject::FIELD_ASSOCIATION_CELLS)
      for (int a = 0; a < 3; ++a)
        origin[a] += 0.5 * spacing[a]; // cell centres
    toporoot::SkeletonParameters p;
    p.connectivity = input.GetConnectivity();
    p.pruneRatio = this->PruneRatio;
    p.minimumLength = this->MinimumLength;
    p.noiseVoxels = this->NoiseVoxels;
    p.minimumAspectRatio = this->MinimumAspectRatio;
    p.resolution = this->Resolution;
    p.smoothingIterations = this->SmoothingIterations;
    vtkTopoRootProgress progress(this);
    toporoot::Skeleton s;
    s = toporoot::computeCurveSkeleton(mask, input.GetDims(), spacing, origin, p, &progress);

    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(static_cast<vtkIdType>(s.points.size()));
    vtkNew<vtkFloatArray> radius;
    radius->SetName("Radius");
    radius->SetNumberOfTuples(static_cast<vtkIdType>(s.points.size()));
    vtkNew<vtkUnsignedCharArray> type;
    type->SetName("PointType");
    type->SetNumberOfTuples(static_cast<vtkIdType>(s.points.size()));
    for (size_t i = 0; i < s.points.size(); ++i)
    {
      points->SetPoint(static_cast<vtkIdType>(i), s.points[i].data());
      radius->SetValue(static_cast<vtkIdType>(i), s.radius[i]);
      type->SetValue(static_cast<vtkIdType>(i), static_cast<unsigned char>(s.type[i]));
    }
    vtkNew<vtkCellArray> verts, lines;
    vtkNew<vtkIntArray> branchId;
    branchId->SetName("BranchId");
    vtkNew<vtkDoubleArray> length;
    length->SetName("Length");
    // Cell data follow VTK's cell order: vertices first, then lines.
    for (int32_t id : s.isolatedPoints)
    {
      const vtkIdType point = id;
      verts->InsertNextCell(1, &point);
      branchId->InsertNextValue(-1);
      length->InsertNextValue(0.0);
    }
    std::vector<vtkIdType> ids;
    for (size_t b = 0; b < s.branches.size(); ++b)
    {
      ids.assign(s.branches[b].begin(), s.branches[b].end());
      lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
      branchId->InsertNextValue(static_cast<int>(b));
      length->InsertNextValue(s.branchLength[b]);
    }
    output->SetPoints(points);
    output->SetVerts(verts);
    output->SetLines(lines);
    output->GetPointData()->AddArray(radius);
    output->GetPointData()->SetScalars(radius);
    output->GetPointData()->AddArray(type);
    output->GetCellData()->AddArray(branchId);
    output->GetCellData()->AddArray(length);

    vtkFieldData* fd = output->GetFieldData();
    using F = vtkTopoRootFieldData;
    F::SetIntegers(fd, "Threads", { threads }); // the workers of its distance transform
    F::SetIntegers(fd, "Junctions", { s.junctions });
    F::SetIntegers(fd, "Ends", { s.ends });
    F::SetIntegers(fd, "Branches", { static_cast<int64_t>(s.branches.size()) });
    F::SetIntegers(fd, "Components", { s.components });
    F::SetIntegers(fd, "Cycles", { s.cycles });
    F::SetNumber(fd, "TotalLength", s.totalLength);
    F::SetIntegers(fd, "PrunedBranches", { s.prunedBranches });
    F::SetIntegers(fd, "TipsExtended", { s.tipsExtended });
    F::SetIntegers(fd, "SkeletonVoxels", { s.skeletonVoxels });
    F::SetNumber(fd, "PruneRatio", this->PruneRatio);
    F::SetNumber(fd, "MinimumLength", this->MinimumLength);
    F::SetNumber(fd, "NoiseVoxels", this->NoiseVoxels);
    F::SetNumber(fd, "MinimumAspectRatio", this->MinimumAspectRatio);
    F::SetNumber(fd, "Resolution", this->Resolution);
    F::SetIntegers(fd, "SmoothingIterations", { this->SmoothingIterations });
    F::SetIntegers(fd, "Connectivity", { this->Connectivity });
    F::SetVersion(fd);
    return 1;
  });
}
