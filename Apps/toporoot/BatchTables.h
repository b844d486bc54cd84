// The tables of a batch folder: the combined traits.csv, status.csv, and
// merging the folders of several shards.
#pragma once

#include "BatchSamples.h"
#include "CsvTable.h"

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace toporootcli
{
class CommandLine;

struct Outcome
{
  std::string status; // done, skipped, failed
  double seconds = 0;
  std::string reason;
};

/// One row of the combined table for a finished sample folder (RunError when
/// its system.csv or traits.csv cannot be read).
CsvTable sampleRow(const std::string& name, const std::filesystem::path& folder);

/// DIR/traits.csv from the sampleRow of each finished sample, in name order.
void writeCombinedTable(const std::string& out, const std::vector<CsvTable>& rows);

/// DIR/status.csv: every sample with its status, seconds and reason.
void writeStatus(const std::string& out, const std::vector<Sample>& samples, const std::map<std::string, Outcome>& outcome);

/// `toporoot batch --merge DIR... --out DIR`.
int runMerge(const CommandLine& cl, const std::vector<std::string>& folders);

} // namespace toporootcli
