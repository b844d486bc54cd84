#include "vtkRootSkeletonData.h"

#include "vtkTopoRootProgress.h"

#include "RootTraits.h" // kMaxRootLevel

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkTopoRootFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>

bool vtkRootSkeletonData::ToCore(
  vtkPolyData* input, toporoot::RootSkeleton& out, std::string& error, bool requireRadius)
{
  if (!input || input->GetNumberOfPoints() == 0 || input->GetNumberOfLines() == 0)
  {
    error = "The skeleton is empty: it has no polylines.";
    return false;
  }
  vtkDataArray* radius = input->GetPointData()->GetArray("Radius");
  if (!radius && requireRadius)
  {
    error = "The skeleton has no point array 'Radius' (thickness); it comes with TopoRoot Root Skeleton, "
            "the TopoRoot PLY reader and the RSML reader.";
    return false;
  }
  const vtkIdType n = input->GetNumberOfPoints();
  out.points.resize(static_cast<size_t>(n));
  out.radius.assign(static_cast<size_t>(n), 0.0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    input->GetPoint(i, out.points[i].data());
    if (radius)
      out.radius[i] = radius->GetComponent(i, 0);
  }
  out.polylines.clear();
  auto it = vtk::TakeSmartPointer(input->GetLines()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType count;
    const vtkIdType* ids;
    it->GetCurrentCell(count, ids);
    if (count < 2)
      continue;
    out.polylines.emplace_back(ids, ids + count);
  }
  try
  {
    toporoot::validateSkeleton(out);
  }
  catch (const std::exception& e)
  {
    error = vtkTopoRootProgress::Sentence(e);
    return false;
  }
  return true;
}

std::map<int32_t, vtkIdType> vtkRootSkeletonData::GetRootCells(vtkPolyData* hierarchy)
{
  std::map<int32_t, vtkIdType> cells;
  vtkDataArray* ids = hierarchy ? hierarchy->GetCellData()->GetArray("RootId") : nullptr;
  if (!ids)
    return cells;
  vtkDataArray* region = hierarchy->GetCellData()->GetArray("StemRegion");
  for (vtkIdType c = 0; c < hierarchy->GetNumberOfCells(); ++c)
    if (!region || region->GetComponent(c, 0) == 0)
      cells.emplace(static_cast<int32_t>(ids->GetComponent(c, 0)), c);
  return cells;
}

void vtkRootSkeletonData::CopyPoints(const toporoot::RootSkeleton& s, vtkPolyData* input,
  const std::vector<int32_t>& sourcePoint, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(s.pointCount());
  for (int32_t i = 0; i < s.pointCount(); ++i)
    points->SetPoint(i, s.points[i].data());
  output->SetPoints(points);
  vtkPointData* in = input->GetPointData();
  vtkPointData* pd = output->GetPointData();
  pd->CopyAllocate(in, s.pointCount());
  for (int32_t i = 0; i < s.pointCount(); ++i)
    pd->CopyData(in, sourcePoint.empty() ? i : sourcePoint[i], i);
}

bool vtkRootSkeletonData::HierarchyToCore(vtkPolyData* input, toporoot::RootSkeleton& skeleton,
  toporoot::HierarchyResult& h, std::string& error)
{
  if (!ToCore(input, skeleton, error, false))
    return false;
  vtkCellData* cd = input->GetCellData();
  vtkDataArray* level = cd->GetArray("Level");
  vtkDataArray* rootId = cd->GetArray("RootId");
  vtkDataArray* parent = cd->GetArray("ParentRootId");
  vtkDataArray* region = cd->GetArray("StemRegion");
  if (!level || !rootId || !parent)
  {
    error = "The input is not a root hierarchy: it lacks the cell arrays Level, RootId and ParentRootId "
            "(made by TopoRoot Root Hierarchy or the RSML reader).";
    return false;
  }
  if (input->GetNumberOfCells() != input->GetNumberOfLines())
  {
    error = "The hierarchy must hold polylines only.";
    return false;
  }
  h = toporoot::HierarchyResult();
  h.level.assign(skeleton.points.size(), -1);
  h.rootId.assign(skeleton.points.size(), -1);
  std::vector<int32_t> seen;
  size_t line = 0;
  auto it = vtk::TakeSmartPointer(input->GetLines()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++line)
  {
    const vtkIdType cell = it->GetCurrentCellId();
    vtkIdType count;
    const vtkIdType* ids;
    it->GetCurrentCell(count, ids);
    if (count < 2)
      continue;
    if (region && region->GetComponent(cell, 0) != 0)
    {
      h.stemRegion.emplace_back(ids, ids + count);
      continue;
    }
    toporoot::HierarchyRoot root;
    root.id = static_cast<int32_t>(rootId->GetComponent(cell, 0));
    root.level = static_cast<int32_t>(level->GetComponent(cell, 0));
    root.parent = static_cast<int32_t>(parent->GetComponent(cell, 0));
    root.points.assign(ids, ids + count);
    if (root.level < 0 || root.level > toporoot::kMaxRootLevel)
    {
      error = "Root " + std::to_string(root.id) + " has level " + std::to_string(root.level) +
        "; levels run from 0 (stem) to " + std::to_string(toporoot::kMaxRootLevel) + ".";
      return false;
    }
    if (std::find(seen.begin(), seen.end(), root.id) != seen.end())
    {
      error = "Root " + std::to_string(root.id) + " has more than one polyline; a hierarchy has one per root.";
      return false;
    }
    seen.push_back(root.id);
    h.stems += root.level == 0;
    h.levels = std::max(h.levels, root.level);
    for (vtkIdType k = 0; k < count; ++k)
      if (k > 0 || root.parent < 0)
      {
        h.level[ids[k]] = root.level;
        h.rootId[ids[k]] = root.id;
      }
    h.roots.push_back(std::move(root));
  }
  if (h.roots.empty())
  {
    error = "The hierarchy has no roots.";
    return false;
  }
  // Growth direction: recorded, or from the stem (or a root without parent).
  vtkDataArray* growth = input->GetFieldData()->GetArray("GrowthDirection");
  toporoot::Point3 g{ 0, 0, 0 };
  if (growth && growth->GetNumberOfComponents() == 3 && growth->GetNumberOfTuples() > 0)
  {
    growth->GetTuple(0, g.data());
    h.growthFromSkeleton = false;
  }
  else
  {
    const toporoot::HierarchyRoot* base = &h.roots[0];
    for (const auto& r : h.roots)
      if (r.level == 0 || (base->level != 0 && r.parent < 0 && r.level < base->level))
        base = &r;
    const auto& a = skeleton.points[base->points.front()];
    const auto& b = skeleton.points[base->points.back()];
    g = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  }
  const double norm = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  if (!(norm > 0))
  {
    error = "The hierarchy gives no growth direction (its stem or first root has no extent).";
    return false;
  }
  for (int a = 0; a < 3; ++a)
    h.growth[a] = g[a] / norm;
  return true;
}

namespace
{
vtkSmartPointer<vtkUnsignedCharArray> coloursOf(vtkIntArray* levels)
{
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetName("LevelColour");
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(levels->GetNumberOfTuples());
  for (vtkIdType i = 0; i < levels->GetNumberOfTuples(); ++i)
  {
    unsigned char rgb[3];
    vtkRootSkeletonData::GetLevelColour(levels->GetValue(i), rgb);
    colours->SetTypedTuple(i, rgb);
  }
  return colours;
}

vtkSmartPointer<vtkIntArray> intArray(const char* name)
{
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  return a;
}
} // namespace

void vtkRootSkeletonData::FromCore(const toporoot::RootSkeleton& s, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(s.pointCount());
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("Radius");
  radius->SetNumberOfTuples(s.pointCount());
  for (int32_t i = 0; i < s.pointCount(); ++i)
  {
    points->SetPoint(i, s.points[i].data());
    radius->SetValue(i, s.radius[i]);
  }
  output->SetPoints(points);
  output->GetPointData()->AddArray(radius);
}

void vtkRootSkeletonData::AddHierarchy(const toporoot::HierarchyResult& h, vtkPolyData* output)
{
  const vtkIdType n = output->GetNumberOfPoints();
  auto pointLevel = intArray("Level"), pointRoot = intArray("RootId");
  pointLevel->SetNumberOfTuples(n);
  pointRoot->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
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
  vtkNew<vtkDoubleArray> growth;
  growth->SetName("GrowthDirection");
  growth->SetNumberOfComponents(3);
  growth->InsertNextTuple(h.growth.data());
  fd->RemoveArray("GrowthDirection");
  fd->AddArray(growth);
  F::SetNumber(fd, "GrowthFromSkeleton", h.growthFromSkeleton ? 1 : 0);
  F::SetNumber(fd, "Stems", h.stems);
  F::SetNumber(fd, "Levels", h.levels);
  auto counts = intArray("RootsPerLevel");
  for (int c : perLevel)
    counts->InsertNextValue(c);
  fd->RemoveArray("RootsPerLevel");
  fd->AddArray(counts);
}

//------------------------------------------------------------------------------
void vtkRootSkeletonData::GetLevelColour(int level, unsigned char rgb[3])
{
  static const unsigned char colours[NumberOfLevelColours][3] = { { 0, 0, 139 }, { 135, 206, 250 },
    { 0, 160, 0 }, { 255, 140, 0 }, { 220, 0, 0 }, { 139, 0, 0 } };
  static const unsigned char grey[3] = { 128, 128, 128 };
  const unsigned char* c =
    level < 0 ? grey : colours[level < NumberOfLevelColours ? level : NumberOfLevelColours - 1];
  for (int k = 0; k < 3; ++k)
    rgb[k] = c[k];
}

//------------------------------------------------------------------------------
std::string vtkRootSkeletonData::GetLevelName(int level)
{
  return toporoot::levelName(level);
}
