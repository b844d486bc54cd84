#include "vtkTopoRootPLYReader.h"

#include "vtkTopoRootRequest.h"

#include "TopoRootPly.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <fstream>

vtkStandardNewMacro(vtkTopoRootPLYReader);

vtkTopoRootPLYReader::vtkTopoRootPLYReader()
{
  this->SetNumberOfInputPorts(0);
}

void vtkTopoRootPLYReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "ReadAnnotations: " << this->ReadAnnotations << "\n";
}

bool vtkTopoRootPLYReader::CanReadFile(const char* path)
{
  std::ifstream in(path ? path : "");
  std::string first, second;
  return in && std::getline(in, first) && first.rfind("ply", 0) == 0 && std::getline(in, second) &&
    second.rfind("format ascii", 0) == 0;
}

int vtkTopoRootPLYReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  return vtkTopoRootRequest::Run(this, [&] {
    vtkPolyData* output = vtkPolyData::GetData(outputVector);
    if (this->FileName.empty())
    {
      vtkErrorMacro("No file name: set FileName to a TopoRoot .ply skeleton.");
      return 0;
    }
    toporoot::TopoRootPly ply;
    toporoot::TopoRootAnnotations annotations;
    try
    {
      ply = toporoot::readTopoRootPly(this->FileName);
      if (this->ReadAnnotations)
        annotations = toporoot::readTopoRootAnnotations(
          toporoot::annotationPathFor(this->FileName), ply.declaredVertices);
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro(<< e.what() << ".");
      return 0;
    }
    const vtkIdType n = static_cast<vtkIdType>(ply.declaredVertices);
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(n);
    const auto& x = *ply.property("x");
    const auto& y = *ply.property("y");
    const auto& z = *ply.property("z");
    for (vtkIdType i = 0; i < n; ++i)
      points->SetPoint(i, x[i], y[i], z[i]);
    output->SetPoints(points);
    vtkNew<vtkCellArray> lines;
    for (const auto& [a, b] : ply.edges)
    {
      const vtkIdType ids[2] = { a, b };
      lines->InsertNextCell(2, ids);
    }
    output->SetLines(lines);
    vtkPointData* pd = output->GetPointData();
    for (size_t k = 0; k < ply.vertexProperties.size(); ++k)
    {
      const std::string& name = ply.vertexProperties[k];
      if (name == "x" || name == "y" || name == "z")
        continue;
      const auto& values = ply.vertexValues[k];
      if (name == "level")
      {
        vtkNew<vtkIntArray> a;
        a->SetName("OriginalLevel");
        a->SetNumberOfTuples(n);
        for (vtkIdType i = 0; i < n; ++i)
          a->SetValue(i, static_cast<int>(values[i]));
        pd->AddArray(a);
        continue;
      }
      vtkNew<vtkFloatArray> a;
      a->SetName(name == "radius" ? "Radius" : name.c_str());
      a->SetNumberOfTuples(n);
      for (vtkIdType i = 0; i < n; ++i)
        a->SetValue(i, static_cast<float>(values[i]));
      pd->AddArray(a);
    }
    if (annotations.present)
    {
      for (const auto& [name, ids] : { std::make_pair("StemPath", &annotations.stemPath),
             std::make_pair("StemRegion", &annotations.stemRegion) })
      {
        vtkNew<vtkUnsignedCharArray> a;
        a->SetName(name);
        a->SetNumberOfTuples(n);
        a->FillValue(0);
        for (int32_t id : *ids)
          a->SetValue(id, 1);
        pd->AddArray(a);
      }
      vtkNew<vtkIntArray> perLevel;
      perLevel->SetName("AnnotatedRootsPerLevel");
      const int32_t top = annotations.rootsPerLevel.empty() ? 0 : annotations.rootsPerLevel.rbegin()->first;
      for (int32_t level = 0; level <= top; ++level)
      {
        const auto it = annotations.rootsPerLevel.find(level);
        perLevel->InsertNextValue(it == annotations.rootsPerLevel.end() ? 0 : static_cast<int>(it->second));
      }
      output->GetFieldData()->AddArray(perLevel);
    }
    return 1;
  });
}
