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

  /// Reads a file with a header line (RFC 4180: quoted cells may hold
  /// commas, doubled quotes and line breaks). Throws RunError when it cannot
  /// be read or a row has the wrong number of cells.
  static CsvTable read(const std::string& path);
  /// Writes it atomically (temporary, then rename).
  void write(const std::string& path) const;
  /// Index of a column; throws RunError when there is none of that name.
  int column(const std::string& name) const;

  /// One line of cells as RFC 4180 has it, ended by "\n": a cell holding a
  /// comma, a quote, a carriage return or a newline is quoted, its quotes
  /// doubled. The one CSV writer of the program.
  static std::string line(const std::vector<std::string>& cells);
};

} // namespace toporootcli
