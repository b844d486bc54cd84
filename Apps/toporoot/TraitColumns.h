// The vocabulary of the trait tables as the CLI writes them: one name per
// trait in every CSV, on stdout and in summary.json, with its unit in the name.
#pragma once

#include <string>
#include <utility>
#include <vector>

class vtkTable;

namespace toporootcli
{

/// A trait column's name with its unit: lengths get "_<unit>" (total_length_mm),
/// areas "_<unit>2", volumes "_<unit>3", angles "_deg"; counts, ratios,
/// names and directions stay as they are. `unit` is the image's ("mm",
/// "pixel" -> "px", any other name with its non-alphanumeric bytes dropped).
std::string traitColumnName(const std::string& column, const std::string& unit);

/// The text of one cell: numbers as numberText, and an empty cell where the
/// value has no meaning (NaN; -1 for a level or a parent id).
std::string traitCellText(vtkTable* table, long long row, int column);

/// The header of a trait table (vtkRootTraits' outputs) with units.
std::vector<std::string> traitHeader(vtkTable* table, const std::string& unit);

/// Writes a trait table as CSV (atomically), with traitHeader and traitCellText.
void writeTraitCsv(vtkTable* table, const std::string& path, const std::string& unit);

} // namespace toporootcli
