#include "JsonObject.h"

#include "TraitColumns.h"

#include "vtkAbstractArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include <cmath>
#include <cstdint>

namespace toporootcli
{
namespace
{
// JSON has no NaN or infinity: they become null. Whole numbers (counts,
// dimensions) are written without a fraction.
nlohmann::ordered_json numberJson(double v)
{
  if (!std::isfinite(v))
    return nullptr;
  if (v == std::floor(v) && std::fabs(v) < 9007199254740992.0)
    return static_cast<int64_t>(v);
  return v;
}

// A name read from a file may hold bytes that are not UTF-8: replaced, not thrown on.
std::string dump(const nlohmann::ordered_json& j, int indent)
{
  return j.dump(indent, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}
} // namespace

JsonObject& JsonObject::number(const std::string& key, double value)
{
  this->Value[key] = numberJson(value);
  return *this;
}

JsonObject& JsonObject::text(const std::string& key, const std::string& value)
{
  this->Value[key] = value;
  return *this;
}

JsonObject& JsonObject::numbers(const std::string& key, const std::vector<double>& values)
{
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (double v : values)
    list.push_back(numberJson(v));
  this->Value[key] = std::move(list);
  return *this;
}

JsonObject& JsonObject::texts(const std::string& key, const std::vector<std::string>& values)
{
  this->Value[key] = values;
  return *this;
}

JsonObject& JsonObject::object(const std::string& key, const JsonObject& value)
{
  this->Value[key] = value.Value;
  return *this;
}

JsonObject& JsonObject::objects(const std::string& key, const std::vector<JsonObject>& values)
{
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const JsonObject& v : values)
    list.push_back(v.Value);
  this->Value[key] = std::move(list);
  return *this;
}

namespace
{
nlohmann::ordered_json arrayValue(vtkAbstractArray* a)
{
  if (auto* d = vtkDataArray::SafeDownCast(a))
  {
    const vtkIdType n = d->GetNumberOfTuples() * d->GetNumberOfComponents();
    if (n == 1)
      return numberJson(d->GetComponent(0, 0));
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (vtkIdType t = 0; t < d->GetNumberOfTuples(); ++t)
      for (int c = 0; c < d->GetNumberOfComponents(); ++c)
        list.push_back(numberJson(d->GetComponent(t, c)));
    return list;
  }
  if (auto* s = vtkStringArray::SafeDownCast(a))
    if (s->GetNumberOfValues() > 0)
      return s->GetValue(0);
  return nullptr;
}
} // namespace

JsonObject JsonObject::fromFieldData(vtkFieldData* fd, const std::vector<vtkFieldData*>& upstream)
{
  JsonObject o;
  for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* a = fd->GetAbstractArray(i);
    if (!a || !a->GetName())
      continue;
    const nlohmann::ordered_json value = arrayValue(a);
    if (value.is_null())
      continue;
    bool inherited = false;
    for (vtkFieldData* before : upstream)
      if (vtkAbstractArray* b = before ? before->GetAbstractArray(a->GetName()) : nullptr)
        inherited = inherited || arrayValue(b) == value;
    if (!inherited)
      o.Value[a->GetName()] = value;
  }
  return o;
}

JsonObject JsonObject::fromTraitRow(vtkTable* table, long long row, const std::string& unit)
{
  JsonObject o;
  const std::vector<std::string> names = traitHeader(table, unit);
  for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
  {
    const vtkVariant v = table->GetValue(row, c);
    if (v.IsString())
      o.text(names[static_cast<size_t>(c)], v.ToString());
    else if (traitCellText(table, row, static_cast<int>(c)).empty())
      o.Value[names[static_cast<size_t>(c)]] = nullptr;
    else
      o.number(names[static_cast<size_t>(c)], v.ToDouble());
  }
  return o;
}

std::string JsonObject::str() const
{
  return dump(this->Value, 2);
}

std::string JsonObject::line() const
{
  return dump(this->Value, -1);
}

} // namespace toporootcli
