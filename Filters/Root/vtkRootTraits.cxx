#include "vtkRootTraits.h"

#include "vtkRootSkeletonData.h"
#include "vtkTopoRootFieldData.h"
#include "vtkTopoRootImageInput.h"
#include "vtkTopoRootRequest.h"
#include "vtkTopoRootTable.h"

#include "RootTraits.h"

#include "vtkCellData.h"
#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <cmath>
#include <functional>
#include <map>
#include <limits>

vtkStandardNewMacro(vtkRootTraits);

vtkRootTraits::vtkRootTraits()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(3);
  this->SetInputArrayToProcess(0, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Label");
}

void vtkRootTraits::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "EmergenceFraction: " << this->EmergenceFraction << "\n";
  os << indent << "MidpointFraction: " << this->MidpointFraction << "\n";
}

int vtkRootTraits::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}


int vtkRootTraits::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return vtkTopoRootRequest::Run(this, [&] {
    vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
    toporoot::RootSkeleton skeleton;
    toporoot::HierarchyResult hierarchy;
    std::string error;
    if (!vtkRootSkeletonData::HierarchyToCore(input, skeleton, hierarchy, error))
    {
      vtkErrorMacro(<< error);
      return 0;
    }
    toporoot::TraitParameters p;
    p.emergenceFraction = this->EmergenceFraction;
    p.midpointFraction = this->MidpointFraction;
    toporoot::TraitsResult t;
    t = toporoot::computeRootTraits(skeleton, hierarchy, p);
    this->UpdateProgress(0.6);
    if (vtkImageData* image = vtkImageData::GetData(inputVector[1]))
    {
      int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
      vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector, association);
      const vtkTopoRootImageInput segmentation(image, scalars, association, 26);
      if (!segmentation.IsValid())
      {
        vtkErrorMacro(<< "The segmentation: " << segmentation.GetError());
        return 0;
      }
      // Positive values (denorm_min: the smallest double above 0).
      const std::vector<uint8_t> mask =
        segmentation.ThresholdMask(std::numeric_limits<double>::denorm_min());
      double spacing[3];
      image->GetSpacing(spacing);
      toporoot::measureSegmentation(mask.data(), segmentation.GetDims(), spacing, t.global);
    }

    using Level = toporoot::LevelTraitRow;
    vtkTable* levels = vtkTable::GetData(outputVector, 0);
    vtkTopoRootTable::AddColumn<vtkStringArray>(levels, "group", t.levels, [](const Level& l) { return l.group; });
    vtkTopoRootTable::AddColumn<vtkIntArray>(levels, "level", t.levels, [](const Level& l) { return l.level; });
    vtkTopoRootTable::AddColumn<vtkIntArray>(levels, "count", t.levels,
      [](const Level& l) { return static_cast<int>(l.count); });
    vtkTopoRootTable::AddColumn<vtkDoubleArray>(levels, "total_length", t.levels,
      [](const Level& l) { return l.totalLength; });
    vtkTopoRootTable::AddColumn<vtkDoubleArray>(levels, "average_length", t.levels,
      [](const Level& l) { return l.averageLength; });
    vtkTopoRootTable::AddColumn<vtkDoubleArray>(levels, "average_radius", t.levels,
      [](const Level& l) { return l.averageRadius; });
    vtkTopoRootTable::AddColumn<vtkDoubleArray>(
      levels, "average_diameter", t.levels, [](const Level& l) { return 2 * l.averageRadius; });
    vtkTopoRootTable::AddColumn<vtkDoubleArray>(
      levels, "average_tortuosity", t.levels, [](const Level& l) { return l.averageTortuosity; });
    vtkTopoRootTable::AddColumn<vtkDoubleArray>(
      levels, "average_emergence_angle", t.levels, [](const Level& l) { return l.averageEmergenceAngle; });
    vtkTopoRootTable::AddColumn<vtkDoubleArray>(
      levels, "average_midpoint_angle", t.levels, [](const Level& l) { return l.averageMidpointAngle; });
    vtkTopoRootTable::AddColumn<vtkDoubleArray>(levels, "average_tip_angle", t.levels,
      [](const Level& l) { return l.averageTipAngle; });
    vtkTopoRootTable::AddColumn<vtkDoubleArray>(levels, "average_children", t.levels,
      [](const Level& l) { return l.averageChildren; });

    using Root = toporoot::RootTraitRow;
    vtkTable* roots = vtkTable::GetData(outputVector, 1);
    vtkTopoRootTable::AddColumn<vtkIntArray>(roots, "root_id", t.roots, [](const Root& r) { return r.id; });
    vtkTopoRootTable::AddColumn<vtkIntArray>(roots, "parent_id", t.roots, [](const Root& r) { return r.parent; });
    vtkTopoRootTable::AddColumn<vtkIntArray>(roots, "level", t.roots, [](const Root& r) { return r.level; });
    vtkTopoRootTable::AddColumn<vtkStringArray>(
      roots, "level_name", t.roots, [](const Root& r) { return toporoot::levelName(r.level); });
    vtkTopoRootTable::AddColumn<vtkDoubleArray>(roots, "length", t.roots, [](const Root& r) { return r.length; });
    vtkTopoRootTable::AddColumn<vtkDoubleArray>(roots, "radius", t.roots, [](const Root& r) { return r.radius; });
    vtkTopoRootTable::AddColumn<vtkDoubleArray>(roots, "diameter", t.roots, [](const Root& r) { return 2 * r.radius; });
    vtkTopoRootTable::AddColumn<vtkDoubleArray>(roots, "tortuosity", t.roots,
      [](const Root& r) { return r.tortuosity; });
    vtkTopoRootTable::AddColumn<vtkDoubleArray>(roots, "emergence_angle", t.roots,
      [](const Root& r) { return r.emergenceAngle; });
    vtkTopoRootTable::AddColumn<vtkDoubleArray>(roots, "midpoint_angle", t.roots,
      [](const Root& r) { return r.midpointAngle; });
    vtkTopoRootTable::AddColumn<vtkDoubleArray>(roots, "tip_angle", t.roots, [](const Root& r) { return r.tipAngle; });
    vtkTopoRootTable::AddColumn<vtkIntArray>(roots, "children", t.roots, [](const Root& r) { return r.children; });
    const char* axes[3] = { "x", "y", "z" };
    for (int a = 0; a < 3; ++a)
      vtkTopoRootTable::AddColumn<vtkDoubleArray>(roots, (std::string("base_") + axes[a]).c_str(), t.roots,
        [a](const Root& r) { return r.base[a]; });
    for (int a = 0; a < 3; ++a)
      vtkTopoRootTable::AddColumn<vtkDoubleArray>(roots, (std::string("tip_") + axes[a]).c_str(), t.roots,
        [a](const Root& r) { return r.tip[a]; });
    // Whorls and the soil (vtkRootWhorls upstream): per root from its cell.
    vtkDataArray* whorlCells = input->GetCellData()->GetArray("Whorl");
    vtkDataArray* aboveCells = input->GetCellData()->GetArray("AboveSoil");
    std::map<int32_t, std::pair<int, int>> whorlOfRoot;
    if (whorlCells && aboveCells)
    {
      for (const auto& [id, c] : vtkRootSkeletonData::GetRootCells(input))
        whorlOfRoot[id] = { static_cast<int>(whorlCells->GetComponent(c, 0)),
          static_cast<int>(aboveCells->GetComponent(c, 0)) };
      vtkTopoRootTable::AddColumn<vtkIntArray>(roots, "whorl", t.roots,
        [&](const Root& r) { return whorlOfRoot[r.id].first; });
      vtkTopoRootTable::AddColumn<vtkIntArray>(roots, "above_soil", t.roots,
        [&](const Root& r) { return whorlOfRoot[r.id].second; });
    }

    vtkTable* global = vtkTable::GetData(outputVector, 2);
    const toporoot::GlobalTraits& g = t.global;
    const std::pair<const char*, double> values[] = { { "stem_length", g.stemLength },
      { "stem_radius", g.stemRadius }, { "stem_diameter", 2 * g.stemRadius }, { "total_length", g.totalLength },
      { "root_count", static_cast<double>(g.rootCount) }, { "average_length", g.averageLength },
      { "depth", g.depth }, { "width", g.width }, { "convex_hull_volume", g.convexHullVolume },
      { "volume", g.volume }, { "surface_area", g.surfaceArea }, { "growth_x", g.growth[0] },
      { "growth_y", g.growth[1] }, { "growth_z", g.growth[2] } };
    auto addGlobal = [global](const char* name, double value) {
      vtkNew<vtkDoubleArray> a;
      a->SetName(name);
      a->InsertNextValue(value);
      global->AddColumn(a);
    };
    for (const auto& [name, value] : values)
      addGlobal(name, value);
    if (!whorlOfRoot.empty())
    {
      vtkDataArray* count = input->GetFieldData()->GetArray("WhorlCount");
      addGlobal("whorl_count", count && count->GetNumberOfTuples() > 0 ? count->GetTuple1(0) : 0.0);
      int above = 0, below = 0;
      for (const auto& entry : whorlOfRoot)
      {
        above += entry.second.second == 1;
        below += entry.second.second == 0;
      }
      vtkDataArray* plane = input->GetFieldData()->GetArray("SoilPlane");
      const bool found = plane && plane->GetNumberOfTuples() == 6 && std::isfinite(plane->GetTuple1(0));
      addGlobal("nodal_above_soil", found ? above : std::numeric_limits<double>::quiet_NaN());
      addGlobal("nodal_below_soil", found ? below : std::numeric_limits<double>::quiet_NaN());
      const char* names[6] = { "soil_x", "soil_y", "soil_z", "soil_nx", "soil_ny", "soil_nz" };
      for (int k = 0; k < 6; ++k)
        addGlobal(names[k], found ? plane->GetTuple1(k) : std::numeric_limits<double>::quiet_NaN());
    }
    for (vtkTable* table : { levels, roots, global })
    {
      vtkTopoRootFieldData::SetNumber(table->GetFieldData(), "EmergenceFraction", this->EmergenceFraction);
      vtkTopoRootFieldData::SetNumber(table->GetFieldData(), "MidpointFraction", this->MidpointFraction);
      vtkTopoRootFieldData::SetVersion(table->GetFieldData());
    }
    return 1;
  });
}
