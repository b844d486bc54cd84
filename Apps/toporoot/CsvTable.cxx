#include "CsvTable.h"

#include "CommandLine.h"
#include "Pipeline.h"

#include <fstream>
#include <sstream>

namespace toporootcli
{
namespace
{
// The records of RFC 4180 text: cells split at commas outside quotes,
// records at line breaks outside quotes; blank lines are no records.
std::vector<std::vector<std::string>> records(const std::string& text, bool& unterminated)
{
  std::vector<std::vector<std::string>> out;
  std::vector<std::string> cells(1);
  bool quoted = false, any = false;
  for (size_t i = 0; i < text.size(); ++i)
  {
    const char c = text[i];
    if (quoted)
    {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"')
        cells.back() += '"', ++i;
      else if (c == '"')
        quoted = false;
      else
        cells.back() += c;
    }
    else if (c == '"')
      quoted = any = true;
    else if (c == ',')
      cells.emplace_back(), any = true;
    else if (c == '\n')
    {
      if (any || cells.size() > 1 || !cells[0].empty())
        out.push_back(std::move(cells));
      cells.assign(1, std::string());
      any = false;
    }
    else if (c != '\r')
      cells.back() += c, any = true;
  }
  if (any || cells.size() > 1 || !cells[0].empty())
    out.push_back(std::move(cells));
  unterminated = quoted;
  return out;
}
} // namespace

CsvTable CsvTable::read(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw RunError("cannot read '" + path + "'.");
  std::ostringstream text;
  text << in.rdbuf();
  bool unterminated = false;
  std::vector<std::vector<std::string>> all = records(text.str(), unterminated);
  if (unterminated)
    throw RunError("'" + path + "' ends inside a quoted cell.");
  CsvTable t;
  if (!all.empty())
    t.header = std::move(all.front());
  for (size_t k = 1; k < all.size(); ++k)
  {
    if (all[k].size() != t.header.size())
      throw RunError("'" + path + "' has a row of " + std::to_string(all[k].size()) + " cells under a header of " +
        std::to_string(t.header.size()) + ".");
    t.rows.push_back(std::move(all[k]));
  }
  return t;
}

std::string CsvTable::line(const std::vector<std::string>& cells)
{
  std::string s;
  for (size_t c = 0; c < cells.size(); ++c)
  {
    if (c)
      s += ',';
    const std::string& cell = cells[c];
    if (cell.find_first_of(",\"\r\n") == std::string::npos)
    {
      s += cell;
      continue;
    }
    s += '"';
    for (char ch : cell)
      s += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    s += '"';
  }
  return s + "\n";
}

void CsvTable::write(const std::string& path) const
{
  std::string s = line(this->header);
  for (const auto& r : this->rows)
    s += line(r);
  writeTextFile(path, s);
}

int CsvTable::column(const std::string& name) const
{
  for (size_t c = 0; c < this->header.size(); ++c)
    if (this->header[c] == name)
      return static_cast<int>(c);
  throw RunError("a table lacks its column '" + name + "'.");
}

} // namespace toporootcli
