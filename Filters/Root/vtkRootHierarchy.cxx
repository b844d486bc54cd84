#include "vtkRootHierarchy.h"

#include "vtkRootSkeletonData.h"
#include "vtkTopoRootFieldData.h"
#include "vtkTopoRootProgress.h"

#include "RootHierarchy.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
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

#include <cmath>

vtkStandardNewMacro(vtkRootHierarchy);

namespace
{
// The thesis' colours (Fig. 3.9): stem dark blue, nodal light blue, then
// green, orange, red, dark red for level 5 and beyond; grey when unassigned.
void levelColour(int level, unsigned char rgb[3])
{
  static const unsigned char colours[6][3] = { { 0, 0, 139 }, { 135, 206, 250 }, { 0, 160, 0 },
    { 255, 140, 0 }, { 220, 0, 0 }, { 139, 0, 0 } };
  static const unsigned char grey[3] = { 128, 128, 128 };
  const unsigned char* c = level < 0 ? grey : colours[level < 5 ? level : 5];
  for (int k = 0; k < 3; ++k)
    rgb[k] = c[k];
}

vtkSmartPointer<vtkUnsignedCharArray> coloursOf(vtkIntArray* levels)
{
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetName("LevelColour");
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(levels->GetNumberOfTuples());
  for (vtkIdType i = 0; i < levels->GetNumberOfTuples(); ++i)
  {
    unsigned char rgb[3];
    levelColour(levels->GetValue(i), rgb);
    colours->SetTypedTuple(i, rgb);
  }
  return colours;
}
} // namespace

void vtkRootHierarchy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "StemLowerFraction: " << this->StemLowerFraction << "\n";
  os << indent << "StemUpperFraction: " << this->StemUpperFraction << "\n";
  os << indent << "StemRegionFactor: " << this->StemRegionFactor << "\n";
  os << indent << "MultipleTillers: " << this->MultipleTillers << "\n";
  os << indent << "Taproot: " << this->Taproot << "\n";
  os << indent << "GrowthDirection: " << this->GrowthDirection[0] << " " << this->GrowthDirection[1] << " "
     << this->GrowthDirection[2] << "\n";
}

int vtkRootHierarchy::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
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
  p.stem.regionFactor = this->StemRegionFactor;
  p.stem.multipleTillers = this->MultipleTillers;
  p.taproot = this->Taproot;
  p.growth = { this->GrowthDirection[0], this->GrowthDirection[1], this->GrowthDirection[2] };
  toporoot::HierarchyResult h;
  this->UpdateProgress(0.1);
  try
  {
    h = toporoot::computeHierarchy(skeleton, p);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< vtkTopoRootProgress::Sentence(e));
    return 0;
  }
  this->UpdateProgress(0.8);

  vtkRootSkeletonData::CopyPoints(skeleton, input, {}, output);
  auto intArray = [](const char* name) {
    vtkNew<vtkIntArray> a;
    a->SetName(name);
    return a;
  };
  vtkNew<vtkIntArray> pointLevel, pointRoot;
  pointLevel->SetName("Level");
  pointRoot->SetName("RootId");
  pointLevel->SetNumberOfTuples(skeleton.pointCount());
  pointRoot->SetNumberOfTuples(skeleton.pointCount());
  for (int32_t i = 0; i < skeleton.pointCount(); ++i)
  {
    pointLevel->SetValue(i, h.level[i]);
    pointRoot->SetValue(i, h.rootId[i]);
  }
  output->GetPointData()->AddArray(pointLevel);
  output->GetPointData()->AddArray(pointRoot);
  output->GetPointData()->AddArray(coloursOf(pointLevel));
  output->GetPointData()->SetActiveScalars("Level");

  vtkNew<vtkCellArray> lines;
  auto level = intArray("Level"), rootId = intArray("RootId"), parent = intArray("ParentRootId");
  vtkNew<vtkUnsignedCharArray> region;
  region->SetName("StemRegion");
  auto addLine = [&](const std::vector<int32_t>& ids, int lv, int id, int par, bool inRegion) {
    lines->InsertNextCell(static_cast<vtkIdType>(ids.size()));
    for (int32_t q : ids)
      lines->InsertCellPoint(q);
    level->InsertNextValue(lv);
    rootId->InsertNextValue(id);
    parent->InsertNextValue(par);
    region->InsertNextValue(inRegion ? 1 : 0);
  };
  std::vector<int> perLevel(static_cast<size_t>(h.levels) + 1, 0);
  for (const toporoot::HierarchyRoot& root : h.roots)
  {
    addLine(root.points, root.level, root.id, root.parent, false);
    ++perLevel[root.level];
  }
  for (const auto& part : h.stemRegion)
    addLine(part, 0, h.rootId[part.front()], -1, true);
  output->SetLines(lines);
  output->GetCellData()->AddArray(level);
  output->GetCellData()->AddArray(rootId);
  output->GetCellData()->AddArray(parent);
  output->GetCellData()->AddArray(region);
  output->GetCellData()->AddArray(coloursOf(level));
  output->GetCellData()->SetActiveScalars("Level");

  using F = vtkTopoRootFieldData;
  vtkFieldData* fd = output->GetFieldData();
  fd->PassData(input->GetFieldData());
  vtkNew<vtkDoubleArray> growth;
  growth->SetName("GrowthDirection");
  growth->SetNumberOfComponents(3);
  growth->InsertNextTuple(h.growth.data());
  fd->RemoveArray("GrowthDirection");
  fd->AddArray(growth);
  F::SetNumber(fd, "GrowthFromSkeleton", h.growthFromSkeleton ? 1 : 0);
  F::SetNumber(fd, "Stems", h.stems);
  F::SetNumber(fd, "Levels", h.levels);
  vtkNew<vtkIntArray> counts;
  counts->SetName("RootsPerLevel");
  for (int c : perLevel)
    counts->InsertNextValue(c);
  fd->RemoveArray("RootsPerLevel");
  fd->AddArray(counts);
  F::SetNumber(fd, "StemLowerFraction", this->StemLowerFraction);
  F::SetNumber(fd, "StemUpperFraction", this->StemUpperFraction);
  F::SetNumber(fd, "StemRegionFactor", this->StemRegionFactor);
  F::SetNumber(fd, "MultipleTillers", this->MultipleTillers ? 1 : 0);
  F::SetNumber(fd, "Taproot", this->Taproot ? 1 : 0);
  F::SetVersion(fd);
  this->UpdateProgress(1.0);
  return 1;
}
