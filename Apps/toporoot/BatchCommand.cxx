// toporoot batch <dir of samples | list file> --out DIR [-j N] [--shard i/n] [analysis options]
// toporoot batch --merge DIR... --out DIR
#include "AnalysisOptions.h"
#include "BatchSamples.h"
#include "BatchTables.h"
#include "CommandLine.h"
#include "Commands.h"
#include "CsvTable.h"
#include "FieldText.h"
#include "OutputFiles.h"

#include "SampleFingerprint.h"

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
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace toporootcli
{
namespace
{
namespace fs = std::filesystem;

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
  {
    const size_t at = line.find("error:");
    if (at == std::string::npos)
      continue;
    const size_t text = line.find_first_not_of(' ', at + 6);
    if (text != std::string::npos)
      reason = line.substr(text);
  }
  if (!reason.empty())
    return reason;
  if (WIFSIGNALED(status))
    return "killed by signal " + std::to_string(WTERMSIG(status)) + ".";
  return "exit code " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ".";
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
    "of a folder, or the paths listed in a file, one per line. A sample's corrections by\n"
    "hand, <name>.edits.json beside it, are made again (analyze --edits).");
  cl.addPositional("samples", "folder of samples, or a list file", false);
  cl.addOption("out", "DIR", "folder of the results");
  cl.addOption("jobs", "N", "samples analysed at once (also -j N)", "1");
  cl.addOption("shard", "i/n", "analyse only the i-th of n shares of the samples");
  cl.addList("merge", "DIR", "combine these batch folders (the words up to the next option) into --out");
  cl.addShortName('j', "jobs");
  cl.addFlag("ignore-edits", "leave out the samples' edits files (<name>.edits.json beside each)");
  addAnalysisOptions(cl);
  cl.addSummaryOptions();
  if (cl.parseOrHelp(args))
    return 0;
  if (cl.has("merge"))
  {
    const std::vector<std::string> mergeFolders = cl.list("merge");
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

  // The options every `analyze` gets: those given, minus the batch's own.
  const Arguments forwarded =
    cl.givenOptions({ "out", "jobs", "shard", "format", "no-progress", "merge", "ignore-edits" });
  // One batch at a time writes a folder: a second one (or a resumed one
  // while the first still runs) is refused. The lock goes with the process.
  const std::string lockPath = (fs::path(out) / ".batch.lock").string();
  const int lock = ::open(lockPath.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock < 0)
    throw RunError("cannot create the lock file '" + lockPath + "'.");
  if (flock(lock, LOCK_EX | LOCK_NB) != 0)
    throw RunError("another batch is writing '" + out + "'; wait for it to end (or stop it) first.");
  // Each sample's folder records the options it was analysed with: a sample
  // done with other options is analysed again, and said so.
  std::string commonOptions;
  for (const std::string& a : forwarded)
    commonOptions += a + "\n";
  // A sample with an edits file is analysed with it; its options record the
  // file's content, so that a changed file has the sample analysed again.
  const bool useEdits = !cl.has("ignore-edits");
  auto editsOf = [&](const Sample& s) {
    const std::string path = editsFileOf(s);
    std::error_code ec;
    return useEdits && fs::is_regular_file(path, ec) ? path : std::string();
  };
  auto optionsTextOf = [&](const Sample& s) {
    const std::string edits = editsOf(s);
    if (edits.empty())
      return commonOptions;
    // An unreadable file fails its sample (analyze says why), not the batch.
    std::string content = "unreadable";
    try
    {
      const std::string text = readTextFile(edits, "edits file");
      content = toporoot::contentFingerprint(text.data(), text.size());
    }
    catch (const RunError&)
    {
    }
    return commonOptions + "--edits\n" + edits + "\n# edits file content " + content + "\n";
  };
  auto optionsOf = [](const fs::path& folder) {
    std::ifstream in(folder / "options.txt");
    std::stringstream text;
    text << in.rdbuf();
    return in ? text.str() : std::string("(not recorded)\n");
  };
  auto oneLine = [](std::string text) {
    std::replace(text.begin(), text.end(), '\n', ' ');
    while (!text.empty() && text.back() == ' ')
      text.pop_back();
    return text.empty() ? std::string("the defaults") : text;
  };
  const std::string self = selfExecutable();
  std::map<std::string, Outcome> outcome;
  size_t finished = 0; // rows of the combined table
  auto folderOf = [&](const Sample& s) { return fs::path(out) / "samples" / s.name; };
  std::vector<const Sample*> queue;
  std::vector<std::string> redone;
  for (const Sample& s : samples)
  {
    if (!fs::exists(folderOf(s) / "summary.json"))
      queue.push_back(&s);
    else if (optionsOf(folderOf(s)) == optionsTextOf(s))
      outcome[s.name] = { "skipped", 0, "already analysed" };
    else
    {
      redone.push_back(s.name + ": analysed again (its results were made with " + oneLine(optionsOf(folderOf(s))) +
        ", not " + oneLine(optionsTextOf(s)) + ")");
      std::error_code ignored;
      fs::remove(folderOf(s) / "summary.json", ignored); // not done until the new run ends
      queue.push_back(&s);
    }
  }
  const bool terminal = cl.progress() && isatty(fileno(stderr));
  std::map<pid_t, std::pair<const Sample*, std::chrono::steady_clock::time_point>> running;
  size_t next = 0, done = samples.size() - queue.size(), failed = 0;
  // Each finished sample's row, read once from its folder.
  std::map<std::string, CsvTable> rowOf;
  std::set<std::string> unreadable;
  auto refreshTables = [&] {
    std::vector<CsvTable> rows;
    for (const Sample& s : samples)
    {
      if (!rowOf.count(s.name) && !unreadable.count(s.name) && fs::exists(folderOf(s) / "summary.json"))
      {
        // A finished folder whose tables cannot be read (edited, or from
        // another version) is recorded as failed, not fatal to the batch.
        try
        {
          rowOf.emplace(s.name, sampleRow(s.name, folderOf(s)));
        }
        catch (const std::exception& e)
        {
          unreadable.insert(s.name);
          outcome[s.name] = { "failed", outcome[s.name].seconds, e.what() };
        }
      }
      const auto row = rowOf.find(s.name);
      if (row == rowOf.end())
        continue;
      // One table holds one unit: a sample whose columns differ from the
      // first one's (another unit) is failed with the reason, not merged.
      if (!rows.empty() && row->second.header != rows.front().header)
      {
        const std::string first = rows.front().rows[0][0];
        outcome[s.name] = { "failed", outcome[s.name].seconds,
          "its tables have other columns (another unit?) than those of sample '" + first +
            "': its results are in its folder; analyse it in a batch of its own." };
        unreadable.insert(s.name);
        rowOf.erase(row);
        continue;
      }
      rows.push_back(row->second);
    }
    finished = rows.size();
    writeCombinedTable(out, rows);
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
  for (const std::string& line : redone)
    report(line);
  drawBar();
  while (next < queue.size() || !running.empty())
  {
    while (next < queue.size() && static_cast<int>(running.size()) < jobs)
    {
      const Sample* s = queue[next++];
      const fs::path folder = folderOf(*s);
      fs::create_directories(folder);
      writeTextFile((folder / "options.txt").string(), optionsTextOf(*s));
      const std::string log = (folder / "log.txt").string();
      std::vector<std::string> argvText = { self, "analyze", s->path, "--out", folder.string(), "--no-progress",
        "--format", "csv" };
      argvText.insert(argvText.end(), forwarded.begin(), forwarded.end());
      if (const std::string edits = editsOf(*s); !edits.empty())
        argvText.insert(argvText.end(), { "--edits", edits });
      const pid_t parent = getpid();
      const pid_t pid = fork();
      if (pid < 0)
        throw RunError("cannot start a process for sample '" + s->name + "'.");
      if (pid == 0)
      {
        // A sample's process ends with the batch, however the batch ends
        // (kill -9 included): none writes on after it or beside a resumed one.
        prctl(PR_SET_PDEATHSIG, SIGTERM);
        if (getppid() != parent)
          _exit(128 + SIGTERM);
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
            << failed << " failed; " << out << "/traits.csv has " << finished << " rows.\n";
  return failed ? 1 : 0;
}

} // namespace toporootcli
