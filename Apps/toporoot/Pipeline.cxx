#include "Pipeline.h"

#include "CsvTable.h"

#include "CommandLine.h"

#include "vtkTopoRootProgress.h"

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkPolyData.h"
#include "vtkRSMLWriter.h"
#include "vtkTable.h"
#include "vtkVariant.h"
#include "vtkSmartPointer.h"
#include "vtkXMLImageDataWriter.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <iostream>
#include <map>
#include <algorithm>
#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>
#include <vector>

namespace toporootcli
{
namespace
{
// A reader's message may quote the file ("Unrecognized keyword: dimen\x06"):
// its control bytes are shown as '?', never sent to the terminal.
std::string plainMessage(const char* text)
{
  std::string message = vtkTopoRootProgress::MessageText(text ? text : "");
  for (char& c : message)
    if (c == '\t')
      c = ' ';
    else if ((static_cast<unsigned char>(c) < 0x20 && c != '\n') || c == 0x7f)
      c = '?';
  return message;
}

class CapturingOutputWindow : public vtkOutputWindow
{
public:
  static CapturingOutputWindow* New();
  vtkTypeMacro(CapturingOutputWindow, vtkOutputWindow);

  void DisplayErrorText(const char* text) override
  {
    // The executive's "returned failure for request: vtkInformation (0x...)"
    // dump is only kept when no algorithm said why it failed.
    const std::string message = plainMessage(text);
    if (message.find("returned failure for request") != std::string::npos)
    {
      if (this->Fallback.empty())
        this->Fallback = "the computation failed (" + message.substr(0, message.find(" returned failure")) + ").";
      return;
    }
    if (this->FirstError.empty())
      this->FirstError = message;
  }
  void DisplayWarningText(const char* text) override
  {
    const std::string line = "toporoot: warning: " + plainMessage(text) + "\n";
    if (this->Holding)
      this->Held += line;
    else
      std::cerr << line;
  }
  /// Warnings during a pipeline run are held: printed if it succeeds, dropped
  /// if it fails (its error is then the one sentence the user sees).
  void HoldWarnings() { this->Holding = true; }
  void ReleaseWarnings(bool print)
  {
    if (print)
      std::cerr << this->Held;
    this->Held.clear();
    this->Holding = false;
  }
  void DisplayGenericWarningText(const char* text) override { this->DisplayWarningText(text); }
  void DisplayText(const char* text) override { std::cerr << text; }
  void DisplayDebugText(const char*) override {}

  std::string TakeError()
  {
    std::string e;
    e.swap(this->FirstError);
    if (e.empty())
      e.swap(this->Fallback);
    this->Fallback.clear();
    return e;
  }

private:
  std::string FirstError;
  std::string Fallback;
  std::string Held;
  bool Holding = false;
};
vtkStandardNewMacro(CapturingOutputWindow);

CapturingOutputWindow* captureWindow = nullptr;

struct ProgressState
{
  bool Terminal = false;
  int LastPercent = -1;
  std::string Label;
};

void onProgress(vtkObject* caller, unsigned long, void* clientData, void* callData)
{
  auto* state = static_cast<ProgressState*>(clientData);
  const double fraction = *static_cast<double*>(callData);
  const int percent = static_cast<int>(fraction * 100.0 + 0.5);
  auto* algorithm = static_cast<vtkAlgorithm*>(caller);
  // A step's name, not its class: the analysis says which of its steps runs.
  static const std::map<std::string, std::string> kSteps = { { "vtkImageStackReader", "reading" },
    { "vtkTopoRootPLYReader", "reading" }, { "vtkRSMLReader", "reading" }, { "vtkXMLPolyDataReader", "reading" },
    { "vtkHollowStemFill", "hollow-stem filling" }, { "vtkTopologicalSimplification", "topological simplification" },
    { "vtkNestedTopologicalSimplification", "nested simplification" }, { "vtkBettiNumbers", "Betti numbers" },
    { "vtkRootSkeleton", "skeleton" }, { "vtkRootCycleBreaking", "cycle breaking" },
    { "vtkRootHierarchy", "hierarchy" }, { "vtkRootTraits", "traits" }, { "vtkRootPhantomSource", "phantom" },
    { "vtkRootAnalysis", "analysis" } };
  const char* text = algorithm->GetProgressText();
  const auto known = kSteps.find(algorithm->GetClassName());
  std::string label = text && *text ? text : known != kSteps.end() ? known->second : algorithm->GetClassName();
  if (percent == state->LastPercent && label == state->Label)
    return;
  state->LastPercent = percent;
  state->Label = label;
  const int width = 30;
  const int filled = percent * width / 100;
  std::fprintf(stderr, "\r%-26s [%s%s] %3d%%", label.c_str(), std::string(filled, '#').c_str(),
    std::string(width - filled, ' ').c_str(), percent);
  std::fflush(stderr);
}

void collectUpstream(vtkAlgorithm* algorithm, std::vector<vtkAlgorithm*>& all)
{
  for (vtkAlgorithm* a : all)
    if (a == algorithm)
      return;
  all.push_back(algorithm);
  for (int port = 0; port < algorithm->GetNumberOfInputPorts(); ++port)
    for (int c = 0; c < algorithm->GetNumberOfInputConnections(port); ++c)
      if (vtkAlgorithm* up = algorithm->GetInputAlgorithm(port, c))
        collectUpstream(up, all);
}
} // namespace

void installMessageCapture()
{
  if (!captureWindow)
  {
    // VTK also logs errors to stderr through vtkLogger; the CLI prints its own sentence.
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    captureWindow = CapturingOutputWindow::New();
    vtkOutputWindow::SetInstance(captureWindow);
  }
}

void runPipeline(vtkAlgorithm* algorithm, bool showProgress)
{
  installMessageCapture();
  captureWindow->TakeError();
  captureWindow->HoldWarnings();
  ProgressState state;
  state.Terminal = showProgress && isatty(fileno(stderr));
  std::vector<vtkAlgorithm*> stages;
  collectUpstream(algorithm, stages);
  vtkNew<vtkCallbackCommand> progress;
  progress->SetCallback(onProgress);
  progress->SetClientData(&state);
  std::vector<unsigned long> tags;
  if (state.Terminal)
    for (vtkAlgorithm* a : stages)
      tags.push_back(a->AddObserver(vtkCommand::ProgressEvent, progress));

  bool updated = false;
  try
  {
    updated = algorithm->GetExecutive()->Update() != 0;
  }
  catch (...)
  {
    captureWindow->ReleaseWarnings(false);
    throw;
  }
  if (state.Terminal)
  {
    std::fprintf(stderr, "\r%*s\r", 26 + 40, "");
    std::fflush(stderr);
    for (size_t i = 0; i < stages.size(); ++i)
      stages[i]->RemoveObserver(tags[i]);
  }
  const std::string error = captureWindow->TakeError();
  captureWindow->ReleaseWarnings(updated && error.empty());
  if (!updated || !error.empty())
    throw RunError(error.empty() ? std::string("the computation failed.") : error);
}

void checkOutputPath(
  const std::string& input, const std::string& output, const char* option, const char* extension)
{
  namespace fs = std::filesystem;
  if (fs::path(output).extension() != extension)
    throw UsageError(std::string("--") + option + " must name a " + extension + " file, not '" +
      output + "'.");
  std::error_code ec;
  const fs::path a = fs::weakly_canonical(input, ec), b = fs::weakly_canonical(output, ec);
  if (!ec && a == b)
    throw UsageError(std::string("--") + option + " is the input file; refusing to overwrite it.");
  const fs::path parent = fs::path(output).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec))
    throw UsageError(std::string("the folder of --") + option + " ('" + parent.string() + "') does not exist.");
  // Before any computing: a file can be created there (and an existing
  // output replaced), or the run stops now rather than after minutes.
  const fs::path folder = parent.empty() ? fs::path(".") : parent;
  const std::string what = std::string("--") + option + " '" + output + "'";
  requireWritableFolder(folder.string(), what);
  if (fs::exists(output, ec) && ::access(output.c_str(), W_OK) != 0)
    throw RunError("cannot write " + what + ": the file is not writable.");
}

void requireWritableFolder(const std::string& folder, const std::string& what)
{
  // A probe file, not access(): root passes access() on a read-only mount.
  const std::filesystem::path probe =
    std::filesystem::path(folder) / (".toporoot-write-test-" + std::to_string(getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0)
  {
    const std::string why = errno == EROFS ? "'" + folder + "' is on a read-only file system"
      : errno == ENOSPC                    ? "the disk is full"
                                           : "'" + folder + "' is not writable";
    throw RunError("cannot write " + what + ": " + why + ".");
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

void writeData(vtkDataObject* data, const std::string& path)
{
  captureWindow->TakeError();
  vtkSmartPointer<vtkXMLWriter> writer;
  if (vtkImageData::SafeDownCast(data))
    writer = vtkSmartPointer<vtkXMLImageDataWriter>::New();
  else if (vtkPolyData::SafeDownCast(data))
    writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  else
    throw RunError("cannot write a " + std::string(data->GetClassName()) + ".");
  const std::string temporary = temporaryPathFor(path);
  writer->SetInputDataObject(data);
  writer->SetFileName(temporary.c_str());
  writer->SetCompressorTypeToLZ4();
  // Inline binary, not appended: Debian 12's expat (2.5.0 with the 2.6
  // reparse-deferral backport) breaks VTK's reader of appended data.
  writer->SetDataModeToBinary();
  const int ok = writer->Write();
  const std::string error = captureWindow->TakeError();
  if (!ok || !error.empty())
  {
    std::remove(temporary.c_str());
    throw RunError("cannot write '" + path + "': " + whyWritingFailed(path, error));
  }
  commitTemporary(temporary, path);
}

std::string whyWritingFailed(const std::string& path, const std::string& error)
{
  std::error_code ec;
  const auto folder = std::filesystem::absolute(path, ec).parent_path();
  const auto space = std::filesystem::space(folder, ec);
  if (!ec && space.available < (64u << 20))
    return "the disk is full (" + std::to_string(space.available >> 20) + " MB left in '" + folder.string() + "').";
  rlimit limit{};
  if (getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
    return "the file would pass the size limit of this process (ulimit -f: " +
      std::to_string(static_cast<unsigned long long>(limit.rlim_cur)) + " bytes).";
  return error.empty() || error.find("the computation failed") == 0 ? "the writer failed." : error;
}

void prepareOutputFolder(const std::string& input, const std::string& dir)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path in = input.empty() ? fs::path() : fs::weakly_canonical(input, ec);
  const fs::path out = fs::weakly_canonical(dir, ec);
  if (!input.empty() && !ec && fs::is_directory(in, ec))
  {
    // A slice directory: results written into it would be read as slices
    // by the next run.
    const auto mismatch = std::mismatch(in.begin(), in.end(), out.begin(), out.end());
    if (mismatch.first == in.end())
      throw UsageError("--out must not be the input folder or a folder inside it ('" + dir + "').");
  }
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw UsageError("--out '" + dir + "' is a file, not a folder.");
  if (!fs::exists(dir, ec))
  {
    fs::path path(dir);
    if (!path.has_filename()) // "crown/": the folder is crown, its parent the current one
      path = path.parent_path();
    const fs::path parent = path.parent_path();
    if (!parent.empty() && !fs::is_directory(parent, ec))
      throw UsageError("the folder above --out ('" + parent.string() + "') does not exist.");
    if (!fs::create_directory(dir, ec) || ec)
      throw RunError("cannot create the folder '" + dir + "': " + ec.message() + ".");
  }
  requireWritableFolder(dir, "into --out '" + dir + "'");
}

void writeTextFile(const std::string& path, const std::string& text)
{
  const std::string temporary = temporaryPathFor(path);
  {
    std::ofstream out(temporary);
    out << text;
    out.close();
    if (!out)
    {
      std::remove(temporary.c_str());
      throw RunError("cannot write '" + path + "': " + whyWritingFailed(path, ""));
    }
  }
  commitTemporary(temporary, path);
}

std::string temporaryPathFor(const std::string& path)
{
  return path + ".tmp-" + std::to_string(getpid());
}

void commitTemporary(const std::string& temporary, const std::string& path)
{
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
  {
    std::remove(temporary.c_str());
    throw RunError("cannot write '" + path + "'.");
  }
}

void writeTableCsv(vtkTable* table, const std::string& path)
{
  const std::string temporary = temporaryPathFor(path);
  {
    std::ofstream out(temporary);
    const vtkIdType columns = table->GetNumberOfColumns();
    std::vector<std::string> cells;
    for (vtkIdType c = 0; c < columns; ++c)
      cells.push_back(table->GetColumnName(c) ? table->GetColumnName(c) : "");
    out << CsvTable::line(cells);
    for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
    {
      cells.clear();
      for (vtkIdType c = 0; c < columns; ++c)
      {
        const vtkVariant v = table->GetValue(r, c);
        cells.push_back(v.IsString() ? v.ToString() : numberText(v.ToDouble()));
      }
      out << CsvTable::line(cells);
    }
    out.close();
    if (!out)
    {
      std::remove(temporary.c_str());
      throw RunError("cannot write '" + path + "': " + whyWritingFailed(path, ""));
    }
  }
  commitTemporary(temporary, path);
}

void writeTraitTables(vtkTable* levels, vtkTable* roots, vtkTable* system, const std::string& folder)
{
  const std::filesystem::path f(folder);
  writeTableCsv(levels, (f / "traits.csv").string());
  writeTableCsv(roots, (f / "roots.csv").string());
  writeTableCsv(system, (f / "system.csv").string());
}

void writeRsml(vtkPolyData* hierarchy, const std::string& path, const std::string& unit)
{
  vtkNew<vtkRSMLWriter> rsml;
  rsml->SetInputData(hierarchy);
  rsml->SetFileName(path.c_str());
  rsml->SetUnit(unit.c_str());
  rsml->Write();
  if (!rsml->GetSucceeded())
    throw RunError("cannot write '" + path + "': " + whyWritingFailed(path, ""));
}

double fieldValue(vtkDataObject* data, const char* name, int c)
{
  vtkDataArray* a = data->GetFieldData()->GetArray(name);
  if (!a || c >= a->GetNumberOfComponents() || a->GetNumberOfTuples() < 1)
    throw RunError(std::string("the result lacks its field '") + name +
      "' (a bug: please report it).");
  return a->GetComponent(0, c);
}

std::string numberText(double value)
{
  std::ostringstream s;
  s.precision(10);
  s << value;
  return s.str();
}

std::string bettiText(vtkDataObject* data, const char* name)
{
  return numberText(fieldValue(data, name, 0)) + "/" + numberText(fieldValue(data, name, 1)) + "/" +
    numberText(fieldValue(data, name, 2));
}

} // namespace toporootcli
