// The command line's option parsing: arguments (the input split at NUL
// bytes) against the options `analyze` has; a UsageError or values, never
// a crash.
#include "CommandLine.h"

#include <string>
#include <vector>

using toporootcli::CommandLine;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  std::vector<std::string> args(1);
  for (size_t k = 0; k < size && args.size() < 64; ++k)
  {
    if (data[k] == 0)
      args.emplace_back();
    else
      args.back() += static_cast<char>(data[k]);
  }
  CommandLine cl("analyze", "fuzzed");
  cl.addImageInput();
  cl.addOption("out", "DIR", "results");
  cl.addOption("S", "value", "shape threshold");
  cl.addOption("time-limit", "seconds", "limit", "60");
  cl.addOption("jobs", "N", "jobs", "1");
  cl.addOption("shard", "i/n", "shard");
  cl.addFlag("taproot", "a flag");
  cl.addConnectivity();
  cl.addSummaryOptions();
  try
  {
    if (cl.parseOrHelp(args))
      return 0;
    if (cl.has("S"))
      cl.number("S");
    cl.seconds("time-limit");
    cl.integer("jobs");
    cl.connectivity();
    cl.format();
    cl.progress();
    if (cl.has("out"))
      cl.text("out");
    cl.usage();
  }
  catch (const toporootcli::UsageError&)
  {
  }
  return 0;
}
