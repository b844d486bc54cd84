/**
 * @class   vtkTopoRootTable
 * @brief   Fills the columns of the TopoRoot tables (traits, whorls).
 *
 * A table column is one array of one type, named, with one value per row:
 * what every table-making filter writes, in one place.
 */
#ifndef vtkTopoRootTable_h
#define vtkTopoRootTable_h

#include "vtkNew.h"
#include "vtkTable.h"
#include "vtkType.h"

#include <vector>

class vtkTopoRootTable
{
public:
  /// Adds column `name` (an `Array`, e.g. vtkDoubleArray) holding `value(row)` for each of `rows`.
  template <typename Array, typename Row, typename Value>
  static void AddColumn(vtkTable* table, const char* name, const std::vector<Row>& rows, Value&& value)
  {
    vtkNew<Array> a;
    a->SetName(name);
    a->SetNumberOfTuples(static_cast<vtkIdType>(rows.size()));
    for (size_t i = 0; i < rows.size(); ++i)
      a->SetValue(static_cast<vtkIdType>(i), value(rows[i]));
    table->AddColumn(a);
  }

  /// Adds column `name` (an `Array`) holding `values`.
  template <typename Array, typename T>
  static void AddColumn(vtkTable* table, const char* name, const std::vector<T>& values)
  {
    AddColumn<Array>(table, name, values, [](const T& v) { return v; });
  }
};

#endif
