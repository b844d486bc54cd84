#include "OutputFiles.h"

#include "CommandLine.h"
#include "Excerpt.h"
#include "vtkTopoRootFieldData.h"
#include "CsvTable.h"
#include "FieldText.h"
#include "Pipeline.h"
#include "TraitColumns.h"

#include "vtkDataObject.h"
#include "vtkNew.h"
#include "vtkFieldData.h"
#include "vtkStringArray.h"
#include "vtkImageData.h"
#include "vtkPolyData.h"
#include "vtkRSMLWriter.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkVariant.h"
#include "vtkXMLImageDataWriter.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkXMLWriter.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

namespace toporootcli
{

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
  takeCapturedError();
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
  const std::string error = takeCapturedError();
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

void setSpatialUnit(vtkDataObject* data, const std::string& unit)
{
  if (!unit.empty())
    vtkTopoRootFieldData::SetString(data->GetFieldData(), "SpatialUnit", unit);
}

std::string imageUnit(const std::string& fileUnit, const double spacing[3])
{
  if (!fileUnit.empty())
    return fileUnit;
  return spacing[0] == 1 && spacing[1] == 1 && spacing[2] == 1 ? "pixel" : "";
}

std::string spatialUnitOf(vtkDataObject* data)
{
  return toporoot::excerpt(vtkTopoRootFieldData::GetString(data->GetFieldData(), "SpatialUnit"), 32);
}

void writeTableCsv(vtkTable* table, const std::string& path)
{
  CsvTable csv;
  for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
    csv.header.push_back(table->GetColumnName(c) ? table->GetColumnName(c) : "");
  for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
  {
    std::vector<std::string> cells;
    for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
    {
      const vtkVariant v = table->GetValue(r, c);
      cells.push_back(v.IsString() ? v.ToString() : numberText(v.ToDouble()));
    }
    csv.rows.push_back(std::move(cells));
  }
  csv.write(path);
}

void writeTraitTables(
  vtkTable* levels, vtkTable* roots, vtkTable* system, const std::string& folder, const std::string& unit)
{
  const std::filesystem::path f(folder);
  writeTraitCsv(levels, (f / "traits.csv").string(), unit);
  writeTraitCsv(roots, (f / "roots.csv").string(), unit);
  writeTraitCsv(system, (f / "system.csv").string(), unit);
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

std::string readTextFile(const std::string& path, const std::string& what)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  if (in)
    text << in.rdbuf();
  if (!in || std::filesystem::is_directory(path))
    throw RunError("cannot read the " + what + " '" + path + "'.");
  return text.str();
}

} // namespace toporootcli
