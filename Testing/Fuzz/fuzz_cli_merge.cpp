// `toporoot batch --merge A B --out O` on the tables it reads back: the
// input is cut at ASCII record separators (0x1e) into A/traits.csv,
// A/status.csv, B/traits.csv and B/status.csv. A merge that succeeds must
// write tables that the CSV reader takes again.
#include "FuzzCommandLine.h"
#include "FuzzFile.h"

#include "CsvText.h"

#include <fstream>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const char* kFiles[] = { "A/traits.csv", "A/status.csv", "B/traits.csv", "B/status.csv" };
  std::filesystem::remove_all(fuzzFolder() + "/A");
  std::filesystem::remove_all(fuzzFolder() + "/B");
  size_t begin = 0;
  for (int part = 0; part < 4 && begin <= size; ++part)
  {
    size_t end = begin;
    while (end < size && data[end] != 0x1e)
      ++end;
    fuzzFile(kFiles[part], data + begin, end - begin);
    begin = end + 1;
  }
  const std::string out = fuzzFolder() + "/merged";
  std::filesystem::remove_all(out);
  const FuzzCommandResult r = fuzzCommandLine({ "batch", "--merge", fuzzFolder() + "/A", fuzzFolder() + "/B",
    "--out", out }, data, size);
  if (r.status == 0)
    for (const char* table : { "/traits.csv", "/status.csv" })
    {
      std::ifstream in(out + table, std::ios::binary);
      std::stringstream text;
      text << in.rdbuf();
      bool unterminated = false;
      toporoot::parseCsv(text.str(), unterminated);
      if (!in || unterminated)
        __builtin_trap();
    }
  return 0;
}
