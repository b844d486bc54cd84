#include "vtkTopoRootFieldData.h"

#include "Version.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkStringArray.h"
#include "vtkTypeInt64Array.h"

void vtkTopoRootFieldData::SetNumber(vtkFieldData* fd, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->RemoveArray(name);
  fd->AddArray(a);
}

void vtkTopoRootFieldData::SetIntegers(
  vtkFieldData* fd, const char* name, std::initializer_list<int64_t> values)
{
  vtkNew<vtkTypeInt64Array> a;
  a->SetName(name);
  a->SetNumberOfComponents(static_cast<int>(values.size()));
  a->SetNumberOfTuples(1);
  int c = 0;
  for (int64_t v : values)
    a->SetTypedComponent(0, c++, v);
  fd->RemoveArray(name);
  fd->AddArray(a);
}

void vtkTopoRootFieldData::SetString(vtkFieldData* fd, const char* name, const std::string& value)
{
  vtkNew<vtkStringArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->RemoveArray(name);
  fd->AddArray(a);
}

std::string vtkTopoRootFieldData::GetString(vtkFieldData* fd, const char* name)
{
  auto* a = vtkStringArray::SafeDownCast(fd->GetAbstractArray(name));
  return a && a->GetNumberOfValues() == 1 ? a->GetValue(0) : std::string();
}

void vtkTopoRootFieldData::SetVersion(vtkFieldData* fd)
{
  SetString(fd, "TopoRootVersion", toporoot::kVersion);
}
