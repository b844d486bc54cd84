#include "CsvTable.h"

#include "CsvText.h"

#include "CommandLine.h"
#include "OutputFiles.h"

#include <fstream>
#include <sstream>

namespace toporootcli
{
CsvTable CsvTable::read(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw RunError("cannot read '" + path + "'.");
  std::ostringstream text;
  text << in.rdbuf();
  bool unterminated = false;
  std::vector<std::vector<std::string>> all = toporoot::parseCsv(text.str(), unterminated);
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
  return toporoot::csvLine(cells);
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
