// A CSV file as rows of text cells: the tables `batch` reads back and combines.
#pragma once

#include <string>
#include <vector>

namespace toporootcli
{

struct CsvTable
{
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows; // each as long as the header

  /// Reads a file with a header line (cells quoted with "" when they hold a
  /// comma or a quote). Throws RunError when it cannot be read or a row has
  /// the wrong number of cells.
  static CsvTable read(const std::string& path);
  /// Writes it atomically (temporary, then rename).
  void write(const std::string& path) const;
  /// Index of a column; throws RunError when there is none of that name.
  int column(const std::string& name) const;
};

} // namespace toporootcli
