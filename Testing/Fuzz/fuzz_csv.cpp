// The CSV reader of `batch --merge` and the tables it reads back: any text
// parses, and what the writer makes of the records parses back to them.
#include "CsvText.h"

#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  bool unterminated = false;
  const std::vector<std::vector<std::string>> records =
    toporoot::parseCsv(std::string(reinterpret_cast<const char*>(data), size), unterminated);
  std::string written;
  for (const auto& r : records)
    written += toporoot::csvLine(r);
  bool again = false;
  const std::vector<std::vector<std::string>> back = toporoot::parseCsv(written, again);
  // A record of one empty cell writes as a blank line, which is no record.
  std::vector<std::vector<std::string>> expected;
  for (const auto& r : records)
    if (!(r.size() == 1 && r[0].empty()))
      expected.push_back(r);
  if (again || back != expected)
    __builtin_trap();
  return 0;
}
