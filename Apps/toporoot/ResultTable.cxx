#include "ResultTable.h"

#include "CsvTable.h"
#include "JsonObject.h"
#include "StrictNumbers.h"

#include <algorithm>
#include <cstdlib>
#include <iomanip>
#include <sstream>

#include "FieldText.h"
#include "TraitColumns.h"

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
        if (row[c].empty())
          line.number(this->Columns[c], std::nan("")); // no value: null
        else if (toporoot::parseFiniteDouble(row[c], v))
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
  // Numbers (and "-", no number) right-aligned; no spaces at the end of a line.
  auto line = [&](const std::vector<std::string>& cells, bool header) {
    std::ostringstream text;
    for (size_t c = 0; c < n; ++c)
    {
      const bool right = !header && (looksNumeric(cells[c]) || cells[c] == "-");
      text << (c ? "  " : "") << (right ? std::right : std::left) << std::setw(int(width[c])) << cells[c];
    }
    std::string s = text.str();
    s.erase(s.find_last_not_of(' ') + 1);
    out << s << "\n";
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
// A cell of a trait table, rounded for reading (1/scale); empty without meaning.
std::string cell(vtkTable* t, vtkIdType row, const char* column, double scale = 100)
{
  const int c = t->GetColumnIndex(column);
  const vtkVariant v = t->GetValue(row, c);
  if (v.IsString() || traitCellText(t, row, c).empty())
    return traitCellText(t, row, c);
  return numberText(std::round(v.ToDouble() * scale) / scale);
}
} // namespace

void printLevelTraits(vtkTable* levels, std::ostream& out, const std::string& format, const std::string& unit)
{
  // The CSV's names (TraitColumns.h), for a subset of its columns.
  const std::pair<const char*, double> columns[] = { { "group", 1 }, { "count", 1 }, { "total_length", 100 },
    { "average_length", 100 }, { "average_diameter", 100 }, { "average_tortuosity", 1000 },
    { "average_emergence_angle", 10 }, { "average_tip_angle", 10 }, { "average_children", 100 } };
  std::vector<std::string> header;
  for (const auto& [name, scale] : columns)
    header.push_back(traitColumnName(name, unit));
  ResultTable table(header);
  for (vtkIdType r = 0; r < levels->GetNumberOfRows(); ++r)
  {
    std::vector<std::string> cells;
    for (const auto& [name, scale] : columns)
      cells.push_back(cell(levels, r, name, scale));
    table.addRow(cells);
  }
  table.print(out, format);
}

} // namespace toporootcli
