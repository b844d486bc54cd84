#include "FieldText.h"

#include "CommandLine.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkFieldData.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace toporootcli
{

double fieldValue(vtkDataObject* data, const char* name, int c)
{
  vtkDataArray* a = data->GetFieldData()->GetArray(name);
  if (!a || c >= a->GetNumberOfComponents() || a->GetNumberOfTuples() < 1)
    throw RunError(std::string("the result lacks its field '") + name +
      "' (a bug: please report it).");
  return a->GetComponent(0, c);
}

std::string numberText(double value)
{
  std::ostringstream s;
  s.precision(10);
  s << value;
  return s.str();
}

std::string bettiText(vtkDataObject* data, const char* name)
{
  return numberText(fieldValue(data, name, 0)) + "/" + numberText(fieldValue(data, name, 1)) + "/" +
    numberText(fieldValue(data, name, 2));
}

} // namespace toporootcli
