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
  /// components or tuples) and every string array (its first value), except
  /// those an upstream step's field data (`upstream`) already holds with the
  /// same value: field data flows down a pipeline, and each step's section of
  /// summary.json holds that step's own figures once.
  static JsonObject fromFieldData(vtkFieldData* fd, const std::vector<vtkFieldData*>& upstream = {});
  /// Row `row` of a trait table: the column names of the CSV files (with
  /// their units, TraitColumns.h) -> value (null where it has no meaning).
  static JsonObject fromTraitRow(vtkTable* table, long long row, const std::string& unit);

  /// Indented text (two spaces), ending without a newline.
  std::string str() const;

  /// The same on one line (JSON Lines).
  std::string line() const;

private:
  nlohmann::ordered_json Value = nlohmann::ordered_json::object();
};

} // namespace toporootcli
