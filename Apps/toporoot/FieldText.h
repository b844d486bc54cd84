// Reading our filters' field data for the CLI's tables and sentences.
#pragma once

#include <string>

class vtkDataObject;

namespace toporootcli
{

/// Component `c` of a numeric field-data array of `data`; throws RunError
/// when absent (our filters always write the fields the CLI prints).
double fieldValue(vtkDataObject* data, const char* name, int c = 0);
/// "b0/b1/b2" from a 3-component field-data array.
std::string bettiText(vtkDataObject* data, const char* name);
/// A number without trailing zeros ("15", "0.25", "5231.5").
std::string numberText(double value);

} // namespace toporootcli
