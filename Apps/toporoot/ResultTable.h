// Printing result rows as an aligned table, CSV or JSON lines.
#pragma once

#include <ostream>

class vtkTable;
#include <string>
#include <vector>

namespace toporootcli
{

class ResultTable
{
public:
  explicit ResultTable(std::vector<std::string> columns);
  void addRow(std::vector<std::string> cells);
  /// format: "table" (aligned, for people), "csv" or "json" (one object per line).
  void print(std::ostream& out, const std::string& format) const;

private:
  std::vector<std::string> Columns;
  std::vector<std::vector<std::string>> Rows;
};

/// The per-level traits of vtkRootTraits (output 0) as a ResultTable: group,
/// count, lengths, diameter, tortuosity, angles, children, under the names
/// traits.csv gives them (with `unit`); empty cells where there is no value.
void printLevelTraits(vtkTable* levels, std::ostream& out, const std::string& format, const std::string& unit);

} // namespace toporootcli
