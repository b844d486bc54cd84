// A JSON object built key by key, in insertion order (summary.json).
#pragma once

#include <string>
#include <utility>
#include <vector>

class vtkFieldData;
class vtkTable;

namespace toporootcli
{

class JsonObject
{
public:
  JsonObject& number(const std::string& key, double value);
  JsonObject& text(const std::string& key, const std::string& value);
  JsonObject& numbers(const std::string& key, const std::vector<double>& values);
  JsonObject& texts(const std::string& key, const std::vector<std::string>& values);
  JsonObject& object(const std::string& key, const JsonObject& value);
  JsonObject& objects(const std::string& key, const std::vector<JsonObject>& values);

  /// Every numeric array of `fd` (one value, or a list for several
  /// components or tuples) and every string array (its first value).
  static JsonObject fromFieldData(vtkFieldData* fd);
  /// Row `row` of a table: column name -> value.
  static JsonObject fromTableRow(vtkTable* table, long long row);

  /// Indented text, ending without a newline.
  std::string str(int indent = 0) const;

private:
  // key -> JSON text, or a marker ("\x01 i", "\x02 i") of Nested[i] / Lists[i].
  std::vector<std::pair<std::string, std::string>> Members;
  std::vector<JsonObject> Nested;
  std::vector<std::vector<JsonObject>> Lists;
};

} // namespace toporootcli
