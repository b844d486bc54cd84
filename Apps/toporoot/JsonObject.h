// A JSON object built key by key, in insertion order (summary.json), over
// nlohmann::ordered_json: strings are escaped per RFC 8259 (control
// characters as \u00XX, invalid UTF-8 replaced), non-finite numbers are null.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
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

  /// Indented text (two spaces), ending without a newline.
  std::string str() const;

  /// The same on one line (JSON Lines).
  std::string line() const;

private:
  nlohmann::ordered_json Value = nlohmann::ordered_json::object();
};

} // namespace toporootcli
