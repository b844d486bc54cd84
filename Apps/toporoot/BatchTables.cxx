#include "BatchTables.h"

#include "CommandLine.h"
#include "CsvTable.h"
#include "FieldText.h"
#include "OutputFiles.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <set>

namespace toporootcli
{
namespace fs = std::filesystem;

// One row per finished sample: its name, the whole-system traits, then the
// count and total and average length and emergence angle of each hierarchy
// group, under the names (and units) of the sample's own tables.
CsvTable sampleRow(const std::string& name, const fs::path& folder)
{
  const CsvTable system = CsvTable::read((folder / "system.csv").string());
  const CsvTable levels = CsvTable::read((folder / "traits.csv").string());
  CsvTable row;
  row.header.push_back("sample");
  row.rows.push_back({ name });
  for (size_t c = 0; c < system.header.size(); ++c)
  {
    row.header.push_back(system.header[c]);
    row.rows[0].push_back(system.rows.empty() ? "" : system.rows[0][c]);
  }
  // The columns by their trait, whatever unit their names carry.
  auto columnOf = [&](const std::string& trait) {
    for (size_t c = 0; c < levels.header.size(); ++c)
      if (levels.header[c] == trait || levels.header[c].rfind(trait + "_", 0) == 0)
        return static_cast<int>(c);
    return levels.column(trait); // throws, naming it
  };
  const int group = levels.column("group");
  for (const char* g : { "stem", "nodal", "lateral 1", "lateral 2", "laterals", "all roots" })
  {
    std::string key = g;
    std::replace(key.begin(), key.end(), ' ', '_');
    const std::vector<std::string>* found = nullptr;
    for (const auto& r : levels.rows)
      if (r[static_cast<size_t>(group)] == g)
        found = &r;
    for (const char* trait : { "count", "total_length", "average_length", "average_emergence_angle" })
    {
      const int c = columnOf(trait);
      row.header.push_back(key + "_" + levels.header[static_cast<size_t>(c)]);
      // A group the sample lacks has no roots and no length; its averages have no value.
      const bool sum = trait == std::string("count") || trait == std::string("total_length");
      row.rows[0].push_back(found ? (*found)[static_cast<size_t>(c)] : sum ? "0" : "");
    }
  }
  return row;
}

// traits.csv of a batch folder: one row per finished sample, in name order.
// Samples in different units (or from another version) have other columns:
// refused rather than put under the first sample's names.
void writeCombinedTable(const std::string& out, const std::vector<CsvTable>& rows)
{
  CsvTable combined;
  for (const CsvTable& row : rows)
  {
    if (combined.header.empty())
      combined.header = row.header;
    else if (row.header != combined.header)
      throw RunError("sample '" + row.rows[0][0] + "' has other trait columns than sample '" + combined.rows[0][0] +
        "' (another unit?); the tables of each sample are in its folder.");
    combined.rows.push_back(row.rows[0]);
  }
  combined.write((fs::path(out) / "traits.csv").string());
}

void writeStatus(const std::string& out, const std::vector<Sample>& samples, const std::map<std::string, Outcome>& outcome)
{
  CsvTable status;
  status.header = { "sample", "input", "status", "seconds", "reason" };
  for (const Sample& s : samples)
  {
    const auto it = outcome.find(s.name);
    if (it == outcome.end())
      status.rows.push_back({ s.name, s.path, "pending", "", "" });
    else
      status.rows.push_back({ s.name, s.path, it->second.status, numberText(std::round(it->second.seconds * 100) / 100),
        it->second.reason });
  }
  status.write((fs::path(out) / "status.csv").string());
}

int runMerge(const CommandLine& cl, const std::vector<std::string>& folders)
{
  if (!cl.has("out"))
    throw UsageError("--out DIR is required.");
  const std::string out = cl.text("out");
  CsvTable traits, status;
  std::set<std::string> seenTraits, seenStatus;
  for (const std::string& folder : folders)
  {
    const std::string traitsFile = (fs::path(folder) / "traits.csv").string();
    const std::string statusFile = (fs::path(folder) / "status.csv").string();
    const CsvTable t = CsvTable::read(traitsFile);
    const CsvTable s = CsvTable::read(statusFile);
    // What the merge reads: a sample name first in both, a status column.
    if (s.header.empty() || s.header[0] != "sample" ||
      std::find(s.header.begin(), s.header.end(), "status") == s.header.end())
      throw RunError("'" + statusFile + "' is not the status table of a batch (its columns must start with sample "
        "and include status).");
    if (!t.header.empty() && t.header[0] != "sample")
      throw RunError("'" + traitsFile + "' is not the traits table of a batch (its first column must be sample).");
    if (!t.rows.empty())
    {
      if (traits.header.empty())
        traits.header = t.header;
      else if (traits.header != t.header)
        throw RunError("the traits.csv of '" + folder + "' has other columns than the first folder's.");
    }
    if (status.header.empty())
      status.header = s.header;
    else if (status.header != s.header)
      throw RunError("the status.csv of '" + folder + "' has other columns than the first folder's.");
    for (const auto& row : t.rows)
    {
      if (!seenTraits.insert(row[0]).second)
        throw RunError("sample '" + row[0] + "' is in more than one folder; shards must not overlap.");
      traits.rows.push_back(row);
    }
    for (const auto& row : s.rows)
    {
      if (!seenStatus.insert(row[0]).second)
        throw RunError("sample '" + row[0] + "' is in more than one folder; shards must not overlap.");
      status.rows.push_back(row);
    }
  }
  prepareOutputFolder("", out); // once every table has been read
  auto byName = [](const std::vector<std::string>& a, const std::vector<std::string>& b) { return a[0] < b[0]; };
  std::sort(traits.rows.begin(), traits.rows.end(), byName);
  std::sort(status.rows.begin(), status.rows.end(), byName);
  traits.write((fs::path(out) / "traits.csv").string());
  status.write((fs::path(out) / "status.csv").string());
  size_t failed = 0;
  const int statusColumn = status.column("status");
  for (const auto& row : status.rows)
    failed += row[static_cast<size_t>(statusColumn)] == "failed";
  std::cerr << "toporoot batch: merged " << folders.size() << " folders: " << traits.rows.size()
            << " samples analysed, " << failed << " failed, in " << out << "\n";
  return 0;
}

} // namespace toporootcli
