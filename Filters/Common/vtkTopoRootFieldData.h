/**
 * @class   vtkTopoRootFieldData
 * @brief   Records parameters, results and the library version as field data.
 *
 * Every TopoRoot output carries the parameters that produced it and the
 * library version (DESIGN.md, data contracts), so a file on disk says how it
 * was made. Arrays of the same name are replaced, never duplicated.
 */
#ifndef vtkTopoRootFieldData_h
#define vtkTopoRootFieldData_h

#include "TopoRootFiltersCommonModule.h" // for export macro

#include <cstdint>
#include <initializer_list>
#include <string>

class vtkFieldData;

class TOPOROOTFILTERSCOMMON_EXPORT vtkTopoRootFieldData
{
public:
  static void SetNumber(vtkFieldData* fd, const char* name, double value);
  static void SetIntegers(vtkFieldData* fd, const char* name, std::initializer_list<int64_t> values);
  static void SetString(vtkFieldData* fd, const char* name, const std::string& value);
  /// The value of a string array of one value (as SetString writes it), else "".
  static std::string GetString(vtkFieldData* fd, const char* name);
  /// Adds "TopoRootVersion".
  static void SetVersion(vtkFieldData* fd);
};

#endif
