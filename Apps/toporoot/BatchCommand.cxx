// toporoot batch <dir of samples | list file> --out DIR [-j N] [--shard i/n] [analysis options]
// toporoot batch --merge DIR... --out DIR
#include "AnalysisOptions.h"
#include "CommandLine.h"
#include "Commands.h"
#include "CsvTable.h"
#include "Pipeline.h"

#include "vtkNew.h"
#include "vtkRootAnalysis.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace toporootcli
{
namespace
{
namespace fs = std::filesystem;

struct Sample
{
  std::string name;
  std::string path;
};

bool isImageFile(const fs::path& p)
{
  std::string name = p.filename().string();
  for (char& c : name)
    c = static_cast<char>(std::tolower(c));
  for (const char* ext : { ".mha", ".mhd", ".nrrd", ".nhdr", ".nii", ".nii.gz", ".vti", ".tif", ".tiff" })
  {
    const std::string e = ext;
    if (name.size() > e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0)
      return true;
  }
  return false;
}

std::string sampleName(const fs::path& p)
{
  std::string name = p.filename().string();
  if (name.empty())
    name = p.parent_path().filename().string();
  for (const char* ext : { ".nii.gz", ".mha", ".mhd", ".nrrd", ".nhdr", ".nii", ".vti", ".tiff", ".tif" })
  {
    const std::string e = ext;
    if (name.size() > e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0)
      return name.substr(0, name.size() - e.size());
  }
  return name;
}

// The samples of a folder (each sub-folder of slices and each 3D image
// file; .raw/.zraw beside .mhd are data, not samples) or of a list file
// (one path per line, relative to the list's folder; '#' starts a
// comment). Sorted by name, which must be unique: the order of every table.
std::vector<Sample> findSamples(const std::string& input)
{
  std::vector<Sample> samples;
  std::error_code ec;
  if (fs::is_directory(input, ec))
  {
    for (const auto& entry : fs::directory_iterator(input, ec))
    {
      const std::string file = entry.path().filename().string();
      if (file.empty() || file[0] == '.')
        continue;
      if (entry.is_directory() || (entry.is_regular_file() && isImageFile(entry.path())))
        samples.push_back({ sampleName(entry.path()), entry.path().string() });
    }
    if (ec)
      throw RunError("cannot list the folder '" + input + "': " + ec.message() + ".");
  }
  else if (fs::is_regular_file(input, ec))
  {
    std::ifstream list(input);
    if (!list)
      throw RunError("cannot read the list '" + input + "'.");
    const fs::path base = fs::path(input).parent_path();
    std::string line;
    while (std::getline(list, line))
    {
      const size_t hash = line.find('#');
      if (hash != std::string::npos)
        line.erase(hash);
      line.erase(0, line.find_first_not_of(" \t\r"));
      line.erase(line.find_last_not_of(" \t\r") + 1);
      if (line.empty())
        continue;
      const fs::path p = fs::path(line).is_absolute() ? fs::path(line) : base / line;
      samples.push_back({ sampleName(p), p.string() });
    }
  }
  else
    throw RunError("'" + input + "' is neither a folder of samples nor a list file.");
  std::sort(samples.begin(), samples.end(), [](const Sample& a, const Sample& b) { return a.name < b.name; });
  for (size_t i = 1; i < samples.size(); ++i)
    if (samples[i].name == samples[i - 1].name)
      throw RunError("two samples are named '" + samples[i].name + "' ('" + samples[i - 1].path + "' and '" +
        samples[i].path + "'); sample names must be unique.");
  if (samples.empty())
    throw RunError("'" + input + "' holds no samples (sub-folders of slices or 3D image files).");
  return samples;
}

// "i/n" with 1 <= i <= n.
std::pair<int, int> parseShard(const std::string& text)
{
  const size_t slash = text.find('/');
  int i = 0, n = 0;
  try
  {
    if (slash != std::string::npos)
    {
      size_t used = 0;
      i = std::stoi(text.substr(0, slash), &used);
      n = used == slash ? std::stoi(text.substr(slash + 1)) : 0;
    }
  }
  catch (const std::exception&)
  {
    n = 0;
  }
  if (n < 1 || i < 1 || i > n)
    throw UsageError("--shard must be i/n with 1 <= i <= n (e.g. 3/8), not '" + text + "'.");
  return { i, n };
}

std::string selfExecutable()
{
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec)
    throw RunError("cannot find the toporoot executable to run the samples.");
  return self.string();
}

// The reason a sample failed: the last line of its log that says "error:".
std::string failureReason(const std::string& log, int status)
{
  std::ifstream in(log);
  std::string line, reason;
  while (std::getline(in, line))
    if (line.find("error:") != std::string::npos)
      reason = line.substr(line.find("error:") + 7);
  if (!reason.empty())
    return reason;
  if (WIFSIGNALED(status))
    return "killed by signal " + std::to_string(WTERMSIG(status)) + ".";
  return "exit code " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ".";
}

struct Outcome
{
  std::string status; // done, skipped, failed
  double seconds = 0;
  std::string reason;
};

// One row per finished sample: its name, the whole-system traits, then the
// count and total and average length of each hierarchy group.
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
  const int group = levels.column("group");
  for (const char* g : { "stem", "level 1", "level 2", "level 3", "laterals", "all roots" })
  {
    std::string key = g;
    std::replace(key.begin(), key.end(), ' ', '_');
    const std::vector<std::string>* found = nullptr;
    for (const auto& r : levels.rows)
      if (r[static_cast<size_t>(group)] == g)
        found = &r;
    for (const char* column : { "count", "total_length", "average_length", "average_emergence_angle" })
    {
      row.header.push_back(key + "_" + column);
      const int c = levels.column(column);
      row.rows[0].push_back(found ? (*found)[static_cast<size_t>(c)] : "0");
    }
  }
  return row;
}

// traits.csv of a batch folder: one row per finished sample, in name order.
void writeCombinedTable(const std::string& out, const std::vector<std::pair<std::string, fs::path>>& finished)
{
  CsvTable combined;
  for (const auto& [name, folder] : finished)
  {
    const CsvTable row = sampleRow(name, folder);
    if (combined.header.empty())
      combined.header = row.header;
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
  prepareOutputFolder("", out);
  CsvTable traits, status;
  std::set<std::string> seen;
  for (const std::string& folder : folders)
  {
    const CsvTable t = CsvTable::read((fs::path(folder) / "traits.csv").string());
    const CsvTable s = CsvTable::read((fs::path(folder) / "status.csv").string());
    if (!t.rows.empty())
    {
      if (traits.header.empty())
        traits.header = t.header;
      else if (traits.header != t.header)
        throw RunError("the traits.csv of '" + folder + "' has other columns than the first folder's.");
    }
    if (status.header.empty())
      status.header = s.header;
    for (const auto& row : t.rows)
    {
      if (!seen.insert(row[0]).second)
        throw RunError("sample '" + row[0] + "' is in more than one folder; shards must not overlap.");
      traits.rows.push_back(row);
    }
    for (const auto& row : s.rows)
      status.rows.push_back(row);
  }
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
} // namespace

int runBatch(const Arguments& args)
{
  CommandLine cl("batch",
    "Analyses many scans ('toporoot analyze' on each, in parallel processes) into\n"
    "DIR/samples/<name>/, and keeps DIR/traits.csv (one row per finished sample: its\n"
    "whole-system traits and the count and lengths of each level) and DIR/status.csv\n"
    "(done, skipped, failed with the reason). Samples already finished are skipped, so a\n"
    "killed batch is resumed by running the same command again. --shard i/n takes every\n"
    "n-th sample from the i-th (in name order), for job arrays on a cluster; --merge\n"
    "combines the shards' folders. Samples: the sub-folders (slices) and 3D image files\n"
    "of a folder, or the paths listed in a file, one per line.");
  cl.addPositional("samples", "folder of samples, or a list file", false);
  cl.addOption("out", "DIR", "folder of the results");
  cl.addOption("jobs", "N", "samples analysed at once (also -j N)", "1");
  cl.addOption("shard", "i/n", "analyse only the i-th of n shares of the samples");
  cl.addFlag("merge", "combine the batch folders given after --merge into --out");
  addAnalysisOptions(cl);
  cl.addSummaryOptions();
  Arguments rest;
  std::vector<std::string> mergeFolders;
  bool merging = false;
  for (size_t i = 0; i < args.size(); ++i)
  {
    if (args[i] == "-j" && i + 1 < args.size())
    {
      rest.push_back("--jobs");
      rest.push_back(args[++i]);
    }
    else if (args[i] == "--merge")
    {
      merging = true;
      rest.push_back(args[i]);
      while (i + 1 < args.size() && args[i + 1].compare(0, 2, "--") != 0)
        mergeFolders.push_back(args[++i]);
    }
    else
      rest.push_back(args[i]);
  }
  if (cl.parseOrHelp(rest))
    return 0;
  if (merging)
  {
    if (mergeFolders.empty())
      throw UsageError("--merge needs the batch folders to combine.");
    return runMerge(cl, mergeFolders);
  }
  if (!cl.has("samples"))
    throw UsageError("give a folder of samples or a list file.");
  if (!cl.has("out"))
    throw UsageError("--out DIR is required.");
  const std::string input = cl.text("samples"), out = cl.text("out");
  const int jobs = cl.integer("jobs");
  if (jobs < 1 || jobs > 256)
    throw UsageError("--jobs must be between 1 and 256.");
  {
    vtkNew<vtkRootAnalysis> check; // the options are checked before any sample runs
    configureAnalysis(cl, check);
  }
  std::vector<Sample> all = findSamples(input);
  std::vector<Sample> samples;
  if (cl.has("shard"))
  {
    const auto [i, n] = parseShard(cl.text("shard"));
    for (size_t k = 0; k < all.size(); ++k)
      if (static_cast<int>(k % static_cast<size_t>(n)) == i - 1)
        samples.push_back(all[k]);
  }
  else
    samples = all;
  prepareOutputFolder(input, out);
  prepareOutputFolder(input, (fs::path(out) / "samples").string());
  checkOutputPath(input, (fs::path(out) / "traits.csv").string(), "out", ".csv");
  checkOutputPath(input, (fs::path(out) / "status.csv").string(), "out", ".csv");

  // The options every `analyze` gets: the command line minus the samples
  // (the positional) and the batch's own options.
  Arguments forwarded;
  bool positionalSeen = false;
  for (size_t i = 0; i < rest.size(); ++i)
  {
    const std::string& a = rest[i];
    if (a.compare(0, 2, "--") != 0)
    {
      if (!positionalSeen)
      {
        positionalSeen = true;
        continue;
      }
      forwarded.push_back(a);
      continue;
    }
    const size_t equals = a.find('=');
    const std::string name = a.substr(2, equals == std::string::npos ? std::string::npos : equals - 2);
    const bool value = equals == std::string::npos && cl.takesValue(name) && i + 1 < rest.size();
    if (name == "out" || name == "jobs" || name == "shard" || name == "format" || name == "no-progress")
    {
      i += value ? 1 : 0;
      continue;
    }
    forwarded.push_back(a);
    if (value)
      forwarded.push_back(rest[++i]);
  }
  const std::string self = selfExecutable();
  std::map<std::string, Outcome> outcome;
  std::vector<std::pair<std::string, fs::path>> finished;
  auto folderOf = [&](const Sample& s) { return fs::path(out) / "samples" / s.name; };
  std::vector<const Sample*> queue;
  for (const Sample& s : samples)
  {
    if (fs::exists(folderOf(s) / "summary.json"))
      outcome[s.name] = { "skipped", 0, "already analysed" };
    else
      queue.push_back(&s);
  }
  const bool terminal = cl.progress() && isatty(fileno(stderr));
  std::map<pid_t, std::pair<const Sample*, std::chrono::steady_clock::time_point>> running;
  size_t next = 0, done = samples.size() - queue.size(), failed = 0;
  auto refreshTables = [&] {
    finished.clear();
    for (const Sample& s : samples)
      if (fs::exists(folderOf(s) / "summary.json"))
      {
        // A finished folder whose tables cannot be read (edited, or from
        // another version) is recorded as failed, not fatal to the batch.
        try
        {
          sampleRow(s.name, folderOf(s));
          finished.emplace_back(s.name, folderOf(s));
        }
        catch (const std::exception& e)
        {
          outcome[s.name] = { "failed", outcome[s.name].seconds, e.what() };
        }
      }
    writeCombinedTable(out, finished);
    writeStatus(out, samples, outcome);
  };
  auto drawBar = [&] {
    if (!terminal)
      return;
    const int width = 30, filled = static_cast<int>(width * done / std::max<size_t>(1, samples.size()));
    std::fprintf(stderr, "\r[%s%s] %zu/%zu, %zu failed, %zu running ", std::string(filled, '#').c_str(),
      std::string(width - filled, ' ').c_str(), done, samples.size(), failed, running.size());
    std::fflush(stderr);
  };
  auto report = [&](const std::string& line) {
    if (terminal)
      std::fprintf(stderr, "\r%*s\r", 70, "");
    std::cerr << line << "\n";
  };
  refreshTables();
  for (const auto& [name, o] : outcome)
    report(name + ": skipped (already analysed)");
  drawBar();
  while (next < queue.size() || !running.empty())
  {
    while (next < queue.size() && static_cast<int>(running.size()) < jobs)
    {
      const Sample* s = queue[next++];
      const fs::path folder = folderOf(*s);
      fs::create_directories(folder);
      const std::string log = (folder / "log.txt").string();
      std::vector<std::string> argvText = { self, "analyze", s->path, "--out", folder.string(), "--no-progress",
        "--format", "csv" };
      argvText.insert(argvText.end(), forwarded.begin(), forwarded.end());
      const pid_t pid = fork();
      if (pid < 0)
        throw RunError("cannot start a process for sample '" + s->name + "'.");
      if (pid == 0)
      {
        const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0)
        {
          dup2(fd, 1);
          dup2(fd, 2);
          ::close(fd);
        }
        std::vector<char*> argv;
        for (std::string& a : argvText)
          argv.push_back(a.data());
        argv.push_back(nullptr);
        execv(self.c_str(), argv.data());
        _exit(127);
      }
      running[pid] = { s, std::chrono::steady_clock::now() };
      drawBar();
    }
    int status = 0;
    const pid_t pid = wait(&status);
    if (pid < 0)
      break;
    const auto it = running.find(pid);
    if (it == running.end())
      continue;
    const Sample* s = it->second.first;
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.second).count();
    running.erase(it);
    ++done;
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && fs::exists(folderOf(*s) / "summary.json");
    if (ok)
    {
      outcome[s->name] = { "done", seconds, "" };
      report(s->name + ": done (" + numberText(std::round(seconds * 10) / 10) + " s)");
    }
    else
    {
      ++failed;
      outcome[s->name] = { "failed", seconds, failureReason((folderOf(*s) / "log.txt").string(), status) };
      report(s->name + ": failed: " + outcome[s->name].reason);
    }
    refreshTables();
    drawBar();
  }
  if (terminal)
    std::fprintf(stderr, "\r%*s\r", 70, "");
  size_t skipped = 0;
  failed = 0;
  for (const auto& [name, o] : outcome)
  {
    skipped += o.status == "skipped";
    failed += o.status == "failed";
  }
  std::cerr << "toporoot batch: " << samples.size() << " samples" << (cl.has("shard") ? " in this shard" : "")
            << ": " << samples.size() - skipped - failed << " analysed, " << skipped << " skipped (done before), "
            << failed << " failed; " << out << "/traits.csv has " << finished.size() << " rows.\n";
  return failed ? 1 : 0;
}

} // namespace toporootcli
