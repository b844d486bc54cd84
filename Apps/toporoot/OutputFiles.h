// Where the CLI writes: output paths checked before any work, atomic files
// (a temporary, then rename), VTK XML, CSV tables and RSML.
#pragma once

#include <string>

class vtkDataObject;
class vtkPolyData;
class vtkTable;

namespace toporootcli
{

/// Throws UsageError unless `output` ends with `extension` (".vti", ".vtp"),
/// is not the input and its folder exists, and RunError unless a file can be
/// written there (checked by creating and removing a probe file).
void checkOutputPath(const std::string& input, const std::string& output, const char* option,
  const char* extension = ".vti");

/// Writes an image (.vti) or polydata (.vtp) as VTK XML, LZ4-compressed,
/// inline binary, to a temporary name then renamed (no half-written file).
/// Throws RunError on failure.
void writeData(vtkDataObject* data, const std::string& path);

/// The unit of a data set's coordinates, as field data "SpatialUnit" (the
/// image reader's name for it), so that a segmentation, skeleton or hierarchy
/// file says it to the next command. Nothing for an empty unit.
void setSpatialUnit(vtkDataObject* data, const std::string& unit);
/// The unit of an image as read: the file's, else "pixel" for a voxel size
/// of 1 (slices), else "" (not known).
std::string imageUnit(const std::string& fileUnit, const double spacing[3]);
/// That field, or "" when the data does not say its unit.
std::string spatialUnitOf(vtkDataObject* data);

/// A table as CSV (header of column names), written the same way.
void writeTableCsv(vtkTable* table, const std::string& path);

/// The three tables of vtkRootTraits as `folder`/traits.csv, roots.csv and
/// system.csv (the names analyze and phantom share), with units in their
/// headers (TraitColumns.h).
void writeTraitTables(
  vtkTable* levels, vtkTable* roots, vtkTable* system, const std::string& folder, const std::string& unit);

/// A hierarchy as RSML (vtkRSMLWriter writes it atomically); RunError on failure.
void writeRsml(vtkPolyData* hierarchy, const std::string& path, const std::string& unit);

/// Makes `dir` (its parent must exist) unless it is there, and refuses the
/// input itself, a folder inside a slice-directory input (`input` may be
/// empty) and a folder where no file can be created (read-only, full).
void prepareOutputFolder(const std::string& input, const std::string& dir);

/// RunError ("cannot write <what>: its folder is on a read-only file
/// system.") unless a file can be created in `folder`: before any work.
void requireWritableFolder(const std::string& folder, const std::string& what);

/// Writes `text` to `path` atomically (temporary, then rename).
void writeTextFile(const std::string& path, const std::string& text);

/// The whole of a text file; RunError "cannot read the <what> 'path'." otherwise.
std::string readTextFile(const std::string& path, const std::string& what);
/// Why writing `path` failed, as the end of a sentence: a full disk, a file
/// size limit, else the writer's own `error`.
std::string whyWritingFailed(const std::string& path, const std::string& error);

/// "path.tmp-<pid>", and its rename to `path` (RunError on failure).
std::string temporaryPathFor(const std::string& path);
void commitTemporary(const std::string& temporary, const std::string& path);

} // namespace toporootcli
