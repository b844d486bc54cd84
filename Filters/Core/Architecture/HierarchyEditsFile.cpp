#include "HierarchyEditsFile.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>

namespace toporoot
{

namespace
{
using Json = nlohmann::json;

Point3 pointOf(const Json& edit, const char* key, size_t index)
{
  const std::string where = "edit " + std::to_string(index + 1) + "'s '" + key + "'";
  if (!edit.contains(key))
    throw std::invalid_argument("edit " + std::to_string(index + 1) + " (" + edit.value("action", "") +
      ") has no '" + key + "' point");
  const Json& p = edit.at(key);
  if (!p.is_array() || p.size() != 3)
    throw std::invalid_argument(where + " is not three numbers [x, y, z]");
  Point3 out{};
  for (size_t a = 0; a < 3; ++a)
  {
    if (!p[a].is_number() || !std::isfinite(p[a].get<double>()))
      throw std::invalid_argument(where + " is not three finite numbers [x, y, z]");
    out[a] = p[a].get<double>();
  }
  return out;
}

const char* otherKeyOf(EditAction action)
{
  return action == EditAction::Attach ? "to" : action == EditAction::Join ? "with" : nullptr;
}
} // namespace

namespace
{
EditsFile parseDocument(const std::string& text);
} // namespace

EditsFile parseEditsFile(const std::string& text)
{
  try
  {
    return parseDocument(text);
  }
  catch (const Json::exception& e)
  {
    // Past the parser: a value of the wrong type, or a number out of range.
    std::string what = e.what();
    const size_t end = what.find("] ");
    if (what.rfind("[json.exception.", 0) == 0 && end != std::string::npos)
      what = what.substr(end + 2);
    throw std::invalid_argument("it is not an edits file (" + what + ")");
  }
}

namespace
{
EditsFile parseDocument(const std::string& text)
{
  Json doc;
  try
  {
    doc = Json::parse(text);
  }
  catch (const Json::exception& e) // parse_error, or out_of_range for a number like 1e999
  {
    // nlohmann's text less its "[json.exception.parse_error.101] " prefix.
    std::string what = e.what();
    const size_t end = what.find("] ");
    if (what.rfind("[json.exception.", 0) == 0 && end != std::string::npos)
      what = what.substr(end + 2);
    throw std::invalid_argument("it is not JSON (" + what + ")");
  }
  if (!doc.is_object() || !doc.contains("format") || !doc["format"].is_string() ||
    doc["format"].get<std::string>() != "toporoot-edits")
    throw std::invalid_argument("it is not a TopoRoot edits file (its \"format\" must be \"toporoot-edits\")");
  if (!doc.contains("version") || !doc["version"].is_number_integer() || doc["version"].get<int>() != 1)
    throw std::invalid_argument("its \"version\" must be 1, the only version this TopoRoot reads");
  EditsFile file;
  try
  {
    file.sample = doc.value("sample", std::string());
    file.fingerprint = doc.value("fingerprint", std::string());
    file.unit = doc.value("unit", std::string());
    file.tolerance = doc.value("tolerance", 0.0);
  }
  catch (const Json::exception&)
  {
    throw std::invalid_argument("\"sample\", \"fingerprint\" and \"unit\" must be strings and \"tolerance\" a number");
  }
  if (!std::isfinite(file.tolerance) || file.tolerance < 0)
    throw std::invalid_argument("its \"tolerance\" must be a number >= 0 (0: automatic)");
  if (!doc.contains("edits") || !doc["edits"].is_array())
    throw std::invalid_argument("it has no \"edits\" list");
  const Json& edits = doc["edits"];
  for (size_t i = 0; i < edits.size(); ++i)
  {
    const Json& e = edits[i];
    if (!e.is_object() || !e.contains("action") || !e["action"].is_string())
      throw std::invalid_argument("edit " + std::to_string(i + 1) + " has no \"action\"");
    HierarchyEdit edit;
    try
    {
      edit.action = editActionFromName(e["action"].get<std::string>());
    }
    catch (const std::invalid_argument& bad)
    {
      throw std::invalid_argument("edit " + std::to_string(i + 1) + ": " + bad.what());
    }
    edit.tip = pointOf(e, "tip", i);
    if (const char* key = otherKeyOf(edit.action))
      edit.other = pointOf(e, key, i);
    file.edits.push_back(edit);
  }
  return file;
}
} // namespace

std::string formatEditsFile(const EditsFile& file)
{
  Json doc;
  doc["format"] = "toporoot-edits";
  doc["version"] = 1;
  doc["sample"] = file.sample;
  doc["fingerprint"] = file.fingerprint;
  doc["unit"] = file.unit;
  doc["tolerance"] = file.tolerance;
  Json edits = Json::array();
  for (const HierarchyEdit& edit : file.edits)
  {
    Json e;
    e["action"] = editActionName(edit.action);
    e["tip"] = { edit.tip[0], edit.tip[1], edit.tip[2] };
    if (const char* key = otherKeyOf(edit.action))
      e[key] = { edit.other[0], edit.other[1], edit.other[2] };
    edits.push_back(e);
  }
  doc["edits"] = edits;
  return doc.dump(2) + "\n";
}

} // namespace toporoot
