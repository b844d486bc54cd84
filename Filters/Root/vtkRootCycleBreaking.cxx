#include "vtkRootCycleBreaking.h"

#include "vtkRootSkeletonData.h"
#include "vtkTopoRootFieldData.h"
#include "vtkTopoRootRequest.h"

#include "CycleBreaking.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

vtkStandardNewMacro(vtkRootCycleBreaking);

void vtkRootCycleBreaking::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Lambda: " << this->Lambda << "\n";
  os << indent << "StemLowerFraction: " << this->StemLowerFraction << "\n";
  os << indent << "StemUpperFraction: " << this->StemUpperFraction << "\n";
  os << indent << "StemEnd: " << (this->StemEnd == Threshold ? "Threshold" : "Profile") << "\n";
  os << indent << "StemRegionFactor: " << this->StemRegionFactor << "\n";
  os << indent << "MultipleTillers: " << this->MultipleTillers << "\n";
  os << indent << "Taproot: " << this->Taproot << "\n";
  os << indent << "MinimumAspectRatio: " << this->MinimumAspectRatio << "\n";
  os << indent << "Resolution: " << this->Resolution << "\n";
}

int vtkRootCycleBreaking::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return vtkTopoRootRequest::Run(this, [&] {
    vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
    vtkPolyData* output = vtkPolyData::GetData(outputVector);
    toporoot::RootSkeleton skeleton;
    std::string error;
    if (!vtkRootSkeletonData::ToCore(input, skeleton, error))
    {
      vtkErrorMacro(<< error);
      return 0;
    }
    toporoot::CycleBreakingParameters p;
    p.lambda = this->Lambda;
    p.stem.lowerFraction = this->StemLowerFraction;
    p.stem.upperFraction = this->StemUpperFraction;
    p.stem.profileEnd = this->StemEnd == Profile;
    p.stem.regionFactor = this->StemRegionFactor;
    p.stem.multipleTillers = this->MultipleTillers;
    p.taproot = this->Taproot;
    p.minimumAspectRatio = this->MinimumAspectRatio;
    p.resolution = this->Resolution;
    toporoot::CycleBreakingResult r;
    this->UpdateProgress(0.1);
    r = toporoot::breakCycles(skeleton, p);
    this->UpdateProgress(0.8);

    vtkRootSkeletonData::CopyPoints(r.tree, input, r.sourcePoint, output);
    vtkNew<vtkUnsignedCharArray> detached;
    detached->SetName("Detached");
    detached->SetNumberOfTuples(r.tree.pointCount());
    for (int32_t i = 0; i < r.tree.pointCount(); ++i)
      detached->SetValue(i, i >= skeleton.pointCount() ? 1 : 0);
    output->GetPointData()->AddArray(detached);
    // The stem found here, for the hierarchy to use (its region is recomputed
    // from the path): which stem path a point is on, and where along it.
    vtkNew<vtkIntArray> stemPath, stemOrder;
    stemPath->SetName("StemPath");
    stemOrder->SetName("StemPathOrder");
    stemPath->SetNumberOfTuples(r.tree.pointCount());
    stemOrder->SetNumberOfTuples(r.tree.pointCount());
    stemPath->FillValue(-1);
    stemOrder->FillValue(-1);
    for (size_t k = 0; k < r.stem.paths.size(); ++k)
      for (size_t i = 0; i < r.stem.paths[k].size(); ++i)
      {
        stemPath->SetValue(r.stem.paths[k][i], static_cast<int>(k));
        stemOrder->SetValue(r.stem.paths[k][i], static_cast<int>(i));
      }
    output->GetPointData()->AddArray(stemPath);
    output->GetPointData()->AddArray(stemOrder);
    vtkNew<vtkCellArray> lines;
    vtkNew<vtkIntArray> branchId;
    branchId->SetName("BranchId");
    vtkNew<vtkDoubleArray> length;
    length->SetName("Length");
    for (size_t k = 0; k < r.tree.polylines.size(); ++k)
    {
      const auto& line = r.tree.polylines[k];
      lines->InsertNextCell(static_cast<vtkIdType>(line.size()));
      for (int32_t id : line)
        lines->InsertCellPoint(id);
      branchId->InsertNextValue(static_cast<int>(k));
      length->InsertNextValue(toporoot::polylineLength(r.tree, line));
    }
    output->SetLines(lines);
    output->GetCellData()->AddArray(branchId);
    output->GetCellData()->AddArray(length);

    using F = vtkTopoRootFieldData;
    vtkFieldData* fd = output->GetFieldData();
    F::SetNumber(fd, "ComponentsBefore", static_cast<double>(r.components));
    F::SetNumber(fd, "ComponentsDropped", static_cast<double>(r.componentsDropped));
    F::SetNumber(fd, "LengthKept", r.lengthKept);
    F::SetNumber(fd, "LengthDropped", r.lengthDropped);
    F::SetNumber(fd, "CyclesBefore", static_cast<double>(r.cyclesBefore));
    F::SetNumber(fd, "KeptJunctions", static_cast<double>(r.junctions));
    F::SetNumber(fd, "KeptBranches", static_cast<double>(r.branches));
    F::SetNumber(fd, "Arcs", static_cast<double>(r.arcs));
    F::SetNumber(fd, "ArcsDetached", static_cast<double>(r.arcsDetached));
    F::SetNumber(fd, "DetachedPiecesRemoved", static_cast<double>(r.detachedPiecesRemoved));
    F::SetNumber(fd, "CrossingsPassedOver", static_cast<double>(r.crossingsPassedOver));
    F::SetNumber(fd, "MinimumAspectRatio", this->MinimumAspectRatio);
    F::SetNumber(fd, "Resolution", this->Resolution);
    F::SetNumber(fd, "StemPathPoints", r.stem.paths.empty() ? 0.0 : static_cast<double>(r.stem.paths[0].size()));
    F::SetNumber(fd, "Lambda", this->Lambda);
    F::SetNumber(fd, "StemLowerFraction", this->StemLowerFraction);
    F::SetNumber(fd, "StemUpperFraction", this->StemUpperFraction);
    F::SetString(fd, "StemEnd", this->StemEnd == Threshold ? "threshold" : "profile");
    F::SetNumber(fd, "StemRegionFactor", this->StemRegionFactor);
    F::SetNumber(fd, "MultipleTillers", this->MultipleTillers ? 1 : 0);
    F::SetNumber(fd, "StemThreshold", r.stem.threshold);
    F::SetNumber(fd, "StemThresholdRaised", r.stem.raised);
    F::SetNumber(fd, "Taproot", this->Taproot ? 1 : 0);
    F::SetVersion(fd);
    return 1;
  });
}
