#include "JsonObject.h"

#include "ResultTable.h"

#include "vtkAbstractArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include <cmath>
#include <sstream>

namespace toporootcli
{
namespace
{
// JSON has no NaN or infinity: they become null.
std::string numberJson(double v)
{
  if (!std::isfinite(v))
    return "null";
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}
} // namespace

JsonObject& JsonObject::number(const std::string& key, double value)
{
  this->Members.emplace_back(key, numberJson(value));
  return *this;
}

JsonObject& JsonObject::text(const std::string& key, const std::string& value)
{
  this->Members.emplace_back(key, jsonString(value));
  return *this;
}

JsonObject& JsonObject::numbers(const std::string& key, const std::vector<double>& values)
{
  std::string s = "[";
  for (size_t i = 0; i < values.size(); ++i)
    s += (i ? ", " : "") + numberJson(values[i]);
  this->Members.emplace_back(key, s + "]");
  return *this;
}

JsonObject& JsonObject::texts(const std::string& key, const std::vector<std::string>& values)
{
  std::string s = "[";
  for (size_t i = 0; i < values.size(); ++i)
    s += (i ? ", " : "") + jsonString(values[i]);
  this->Members.emplace_back(key, s + "]");
  return *this;
}

JsonObject& JsonObject::object(const std::string& key, const JsonObject& value)
{
  // Nested objects are indented when printed: keep the object, mark it.
  this->Members.emplace_back(key, "\x01" + std::to_string(this->Nested.size()));
  this->Nested.push_back(value);
  return *this;
}

JsonObject& JsonObject::objects(const std::string& key, const std::vector<JsonObject>& values)
{
  this->Members.emplace_back(key, "\x02" + std::to_string(this->Lists.size()));
  this->Lists.push_back(values);
  return *this;
}

JsonObject JsonObject::fromFieldData(vtkFieldData* fd)
{
  JsonObject o;
  for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* a = fd->GetAbstractArray(i);
    if (!a || !a->GetName())
      continue;
    if (auto* d = vtkDataArray::SafeDownCast(a))
    {
      const vtkIdType n = d->GetNumberOfTuples() * d->GetNumberOfComponents();
      if (n == 1)
        o.number(a->GetName(), d->GetComponent(0, 0));
      else
      {
        std::vector<double> values;
        for (vtkIdType t = 0; t < d->GetNumberOfTuples(); ++t)
          for (int c = 0; c < d->GetNumberOfComponents(); ++c)
            values.push_back(d->GetComponent(t, c));
        o.numbers(a->GetName(), values);
      }
    }
    else if (auto* s = vtkStringArray::SafeDownCast(a))
    {
      if (s->GetNumberOfValues() > 0)
        o.text(a->GetName(), s->GetValue(0));
    }
  }
  return o;
}

JsonObject JsonObject::fromTableRow(vtkTable* table, long long row)
{
  JsonObject o;
  for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
  {
    const vtkVariant v = table->GetValue(row, c);
    if (v.IsString())
      o.text(table->GetColumnName(c), v.ToString());
    else
      o.number(table->GetColumnName(c), v.ToDouble());
  }
  return o;
}

std::string JsonObject::str(int indent) const
{
  if (this->Members.empty())
    return "{}";
  const std::string pad(static_cast<size_t>(indent + 2), ' '), end(static_cast<size_t>(indent), ' ');
  std::string s = "{\n";
  for (size_t i = 0; i < this->Members.size(); ++i)
  {
    const auto& [key, value] = this->Members[i];
    s += pad + jsonString(key) + ": ";
    if (!value.empty() && value[0] == '\x01')
      s += this->Nested[std::stoul(value.substr(1))].str(indent + 2);
    else if (!value.empty() && value[0] == '\x02')
    {
      const auto& list = this->Lists[std::stoul(value.substr(1))];
      s += "[";
      for (size_t k = 0; k < list.size(); ++k)
        s += (k ? ", " : "") + list[k].str(indent + 2);
      s += "]";
    }
    else
      s += value;
    s += i + 1 < this->Members.size() ? ",\n" : "\n";
  }
  return s + end + "}";
}

} // namespace toporootcli
