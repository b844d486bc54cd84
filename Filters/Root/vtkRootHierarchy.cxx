#include "vtkRootHierarchy.h"

#include "vtkRootSkeletonData.h"
#include "vtkTopoRootFieldData.h"
#include "vtkTopoRootRequest.h"

#include "RootHierarchy.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <utility>

vtkStandardNewMacro(vtkRootHierarchy);


void vtkRootHierarchy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "StemLowerFraction: " << this->StemLowerFraction << "\n";
  os << indent << "StemUpperFraction: " << this->StemUpperFraction << "\n";
  os << indent << "StemEnd: " << (this->StemEnd == Threshold ? "Threshold" : "Profile") << "\n";
  os << indent << "StemRegionFactor: " << this->StemRegionFactor << "\n";
  os << indent << "MultipleTillers: " << this->MultipleTillers << "\n";
  os << indent << "Taproot: " << this->Taproot << "\n";
  os << indent << "Continuation: " << (this->Continuation == Reach ? "Reach" : "Geometry") << "\n";
  os << indent << "GrowthDirection: " << this->GrowthDirection[0] << " " << this->GrowthDirection[1] << " "
     << this->GrowthDirection[2] << "\n";
}

int vtkRootHierarchy::RequestData(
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
    for (double c : this->GrowthDirection)
      if (!std::isfinite(c))
      {
        vtkErrorMacro("The growth direction must be three numbers.");
        return 0;
      }
    toporoot::HierarchyParameters p;
    p.stem.lowerFraction = this->StemLowerFraction;
    p.stem.upperFraction = this->StemUpperFraction;
    p.stem.profileEnd = this->StemEnd == Profile;
    p.stem.regionFactor = this->StemRegionFactor;
    p.stem.multipleTillers = this->MultipleTillers;
    p.taproot = this->Taproot;
    p.continuation.rule =
      this->Continuation == Reach ? toporoot::ContinuationRule::Reach : toporoot::ContinuationRule::Geometry;
    p.growth = { this->GrowthDirection[0], this->GrowthDirection[1], this->GrowthDirection[2] };
    // The stem cycle breaking found (StemPath, StemPathOrder), if any: found
    // once, on the skeleton with its cycles, and handed on.
    std::string stemSource = "detected";
    vtkDataArray* stemPath = input->GetPointData()->GetArray("StemPath");
    vtkDataArray* stemOrder = input->GetPointData()->GetArray("StemPathOrder");
    if (!this->Taproot && stemPath && stemOrder && stemPath->GetNumberOfTuples() == skeleton.pointCount() &&
      stemOrder->GetNumberOfTuples() == skeleton.pointCount())
    {
      std::vector<std::vector<std::pair<int, int32_t>>> ordered;
      for (int32_t q = 0; q < skeleton.pointCount(); ++q)
      {
        const double k = stemPath->GetComponent(q, 0), i = stemOrder->GetComponent(q, 0);
        if (!(k >= 0) || !(i >= 0) || k > 1000 || i > 1e9)
          continue;
        if (ordered.size() <= static_cast<size_t>(k))
          ordered.resize(static_cast<size_t>(k) + 1);
        ordered[static_cast<size_t>(k)].emplace_back(static_cast<int>(i), q);
      }
      for (auto& path : ordered)
      {
        std::sort(path.begin(), path.end());
        std::vector<int32_t> ids;
        for (const auto& entry : path)
          ids.push_back(entry.second);
        if (ids.size() >= 2)
          p.stemPaths.push_back(std::move(ids));
      }
      if (!p.stemPaths.empty())
        stemSource = "cycle breaking";
    }
    toporoot::HierarchyResult h;
    this->UpdateProgress(0.1);
    h = toporoot::computeHierarchy(skeleton, p);
    this->UpdateProgress(0.8);

    vtkRootSkeletonData::CopyPoints(skeleton, input, {}, output);
    output->GetFieldData()->PassData(input->GetFieldData());
    vtkRootSkeletonData::AddHierarchy(h, output);
    using F = vtkTopoRootFieldData;
    vtkFieldData* fd = output->GetFieldData();
    F::SetNumber(fd, "StemLowerFraction", this->StemLowerFraction);
    F::SetNumber(fd, "StemUpperFraction", this->StemUpperFraction);
    F::SetString(fd, "StemEnd", this->StemEnd == Threshold ? "threshold" : "profile");
    F::SetNumber(fd, "StemRegionFactor", this->StemRegionFactor);
    F::SetNumber(fd, "MultipleTillers", this->MultipleTillers ? 1 : 0);
    F::SetNumber(fd, "Taproot", this->Taproot ? 1 : 0);
    F::SetString(fd, "Continuation", this->Continuation == Reach ? "reach" : "geometry");
    F::SetString(fd, "StemSource", stemSource);
    F::SetVersion(fd);
    return 1;
  });
}
