// The command table of `toporoot` and its error handling: what main() runs,
// and what the fuzz targets run in-process (Testing/Fuzz/fuzz_cli_*).
#include "CommandLine.h"
#include "Commands.h"
#include "Excerpt.h"

#include "Version.h"

#include "ProcessMemory.h"
#include "VolumeFileChecks.h"

#include <cstring>
#include <iomanip>
#include <iostream>
#include <string>

namespace
{
struct Command
{
  const char* name;
  const char* summary;
  int (*run)(const toporootcli::Arguments&);
};

const Command kCommands[] = {
  { "demo", "run the pipeline on generated shapes with known topology", toporootcli::runDemo },
  { "betti", "Betti numbers of a thresholded 3D image", toporootcli::runBetti },
  { "fill-hollow", "fill the hollow inside of stems and thick roots", toporootcli::runFillHollow },
  { "simplify", "remove islands, handles and cavities with the least change", toporootcli::runSimplify },
  { "nested", "simplify nested shapes (level sets, layers, time series), kept nested", toporootcli::runNested },
  { "skeleton", "curve skeleton with radius of a binary segmentation", toporootcli::runSkeleton },
  { "hierarchy", "stem, nodal roots, laterals and traits from a skeleton", toporootcli::runHierarchy },
  { "analyze", "the whole analysis of one scan: segmentation to traits", toporootcli::runAnalyze },
  { "batch", "analyze many scans, in parallel, resumable, in shards", toporootcli::runBatch },
  { "phantom", "a synthetic root system image with its ground truth", toporootcli::runPhantom },
};

void printUsage(std::ostream& out)
{
  out << "usage: toporoot <command> [arguments] [options]\n\n"
         "Plant root architecture and voxel topology from 3D images.\n\ncommands:\n";
  for (const Command& c : kCommands)
    out << "  " << c.name << std::string(14 - std::strlen(c.name), ' ') << c.summary << "\n";
  out << "\n'toporoot <command> --help' describes a command; 'toporoot --version' prints the version.\n";
}

// An error as one line: a reader's message may span several ("Decompression
// produced incorrect size.\nExpected 6324 and got 6316"), and a name read from
// a file may hold control bytes, shown as '?'.
std::string oneLine(const char* text)
{
  std::string s = toporoot::terminalText(text ? text : "", false);
  while (!s.empty() && s.back() == ' ')
    s.pop_back();
  return s;
}
} // namespace

int toporootcli::runCommandLine(const Arguments& words)
{
  if (words.empty() || words[0] == "-h" || words[0] == "--help")
  {
    printUsage(words.empty() ? std::cerr : std::cout);
    return words.empty() ? 2 : 0;
  }
  if (words[0] == "--version")
  {
    std::cout << "toporoot " << toporoot::kVersion << "\n";
    return 0;
  }
  const Arguments args(words.begin() + 1, words.end());
  for (const Command& c : kCommands)
  {
    if (words[0] != c.name)
      continue;
    try
    {
      return c.run(args);
    }
    catch (const toporootcli::UsageError& e)
    {
      std::cerr << "toporoot " << c.name << ": error: " << oneLine(e.what()) << "\n"
                << "Run 'toporoot " << c.name << " --help' for usage.\n";
      return 2;
    }
    catch (const std::bad_alloc&)
    {
      std::cerr << "toporoot " << c.name << ": error: not enough memory (the process had reached "
                << std::setprecision(3) << toporoot::peakMemoryMB() / 1024 << " GB of this machine's "
                << toporoot::physicalMemoryBytes() / (1 << 30) << " GB).\n";
      return 1;
    }
    catch (const std::exception& e)
    {
      std::cerr << "toporoot " << c.name << ": error: " << oneLine(e.what()) << "\n";
      return 1;
    }
  }
  std::cerr << "toporoot: error: unknown command '" << words[0] << "'.\n";
  printUsage(std::cerr);
  return 2;
}
