#include "ResultTable.h"

#include "CsvTable.h"
#include "JsonObject.h"
#include "StrictNumbers.h"

#include <algorithm>
#include <cstdlib>
#include <iomanip>

#include "FieldText.h"

#include "vtkTable.h"
#include "vtkVariant.h"

#include <cmath>

namespace toporootcli
{

namespace
{
bool looksNumeric(const std::string& s)
{
  if (s.empty())
    return false;
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return *end == '\0';
}

} // namespace

ResultTable::ResultTable(std::vector<std::string> columns)
  : Columns(std::move(columns))
{
}

void ResultTable::addRow(std::vector<std::string> cells)
{
  cells.resize(this->Columns.size());
  this->Rows.push_back(std::move(cells));
}

void ResultTable::print(std::ostream& out, const std::string& format) const
{
  const size_t n = this->Columns.size();
  if (format == "csv")
  {
    out << CsvTable::line(this->Columns);
    for (const auto& row : this->Rows)
      out << CsvTable::line(row);
    return;
  }
  if (format == "json")
  {
    // One object per line (JSON Lines); a cell is a number when it is one.
    for (const auto& row : this->Rows)
    {
      JsonObject line;
      for (size_t c = 0; c < n; ++c)
      {
        double v = 0;
        if (toporoot::parseFiniteDouble(row[c], v))
          line.number(this->Columns[c], v);
        else
          line.text(this->Columns[c], row[c]);
      }
      out << line.line() << "\n";
    }
    return;
  }
  std::vector<size_t> width(n);
  for (size_t c = 0; c < n; ++c)
  {
    width[c] = this->Columns[c].size();
    for (const auto& row : this->Rows)
      width[c] = std::max(width[c], row[c].size());
  }
  auto line = [&](const std::vector<std::string>& cells, bool header) {
    for (size_t c = 0; c < n; ++c)
    {
      const bool right = !header && looksNumeric(cells[c]);
      out << (c ? "  " : "") << (right ? std::right : std::left) << std::setw(int(width[c]))
          << cells[c];
    }
    out << std::left << "\n";
  };
  line(this->Columns, true);
  for (size_t c = 0; c < n; ++c)
    out << (c ? "  " : "") << std::string(width[c], '-');
  out << "\n";
  for (const auto& row : this->Rows)
    line(row, false);
}

namespace
{
std::string cell(vtkTable* t, vtkIdType row, const char* column, double scale = 100)
{
  const vtkVariant v = t->GetValueByName(row, column);
  if (v.IsString())
    return v.ToString();
  const double x = v.ToDouble();
  if (std::isnan(x))
    return "-";
  return numberText(std::round(x * scale) / scale);
}
} // namespace

void printLevelTraits(vtkTable* levels, std::ostream& out, const std::string& format)
{
  ResultTable table({ "group", "count", "total_length", "average_length", "average_radius",
    "average_tortuosity", "emergence_angle", "tip_angle", "children" });
  for (vtkIdType r = 0; r < levels->GetNumberOfRows(); ++r)
    table.addRow({ cell(levels, r, "group"), cell(levels, r, "count"), cell(levels, r, "total_length"),
      cell(levels, r, "average_length"), cell(levels, r, "average_radius"),
      cell(levels, r, "average_tortuosity", 1000), cell(levels, r, "average_emergence_angle", 10),
      cell(levels, r, "average_tip_angle", 10), cell(levels, r, "average_children") });
  table.print(out, format);
}

} // namespace toporootcli
