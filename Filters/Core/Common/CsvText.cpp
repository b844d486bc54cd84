#include "CsvText.h"

namespace toporoot
{

std::string csvLine(const std::vector<std::string>& cells)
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

std::vector<std::vector<std::string>> parseCsv(const std::string& text, bool& unterminated)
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

} // namespace toporoot
