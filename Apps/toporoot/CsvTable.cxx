#include "CsvTable.h"

#include "CommandLine.h"
#include "Pipeline.h"

#include <fstream>
#include <sstream>

namespace toporootcli
{
namespace
{
std::vector<std::string> splitLine(const std::string& line)
{
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i)
  {
    const char c = line[i];
    if (quoted)
    {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
        cells.back() += '"', ++i;
      else if (c == '"')
        quoted = false;
      else
        cells.back() += c;
    }
    else if (c == '"')
      quoted = true;
    else if (c == ',')
      cells.emplace_back();
    else if (c != '\r')
      cells.back() += c;
  }
  return cells;
}

std::string quoted(const std::string& cell)
{
  if (cell.find_first_of(",\"\n") == std::string::npos)
    return cell;
  std::string out = "\"";
  for (char c : cell)
    out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}
} // namespace

CsvTable CsvTable::read(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
    throw RunError("cannot read '" + path + "'.");
  CsvTable t;
  std::string line;
  if (std::getline(in, line))
    t.header = splitLine(line);
  while (std::getline(in, line))
  {
    if (line.empty() || line == "\r")
      continue;
    t.rows.push_back(splitLine(line));
    if (t.rows.back().size() != t.header.size())
      throw RunError("'" + path + "' has a row of " + std::to_string(t.rows.back().size()) + " cells under a header of " +
        std::to_string(t.header.size()) + ".");
  }
  return t;
}

void CsvTable::write(const std::string& path) const
{
  std::ostringstream s;
  auto line = [&s](const std::vector<std::string>& cells) {
    for (size_t c = 0; c < cells.size(); ++c)
      s << (c ? "," : "") << quoted(cells[c]);
    s << "\n";
  };
  line(this->header);
  for (const auto& r : this->rows)
    line(r);
  writeTextFile(path, s.str());
}

int CsvTable::column(const std::string& name) const
{
  for (size_t c = 0; c < this->header.size(); ++c)
    if (this->header[c] == name)
      return static_cast<int>(c);
  throw RunError("a table lacks its column '" + name + "'.");
}

} // namespace toporootcli
