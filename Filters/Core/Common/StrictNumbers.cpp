#include "StrictNumbers.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace toporoot
{
namespace
{
std::string_view trimmed(std::string_view text)
{
  const char* blanks = " \t\r\n\v\f";
  const size_t first = text.find_first_not_of(blanks);
  if (first == std::string_view::npos)
    return {};
  return text.substr(first, text.find_last_not_of(blanks) - first + 1);
}

// from_chars takes no leading '+'; a number written "+1.5" is still one.
std::string_view unsigned_(std::string_view text)
{
  if (text.size() > 1 && text[0] == '+' && text[1] != '-' && text[1] != '+')
    return text.substr(1);
  return text;
}
} // namespace

bool parseDouble(std::string_view text, double& value)
{
  const std::string_view t = unsigned_(trimmed(text));
  if (t.empty())
    return false;
  double v = 0;
  const auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), v, std::chars_format::general);
  if (error != std::errc() || end != t.data() + t.size())
    return false;
  value = v;
  return true;
}

bool parseFiniteDouble(std::string_view text, double& value)
{
  double v = 0;
  if (!parseDouble(text, v) || !std::isfinite(v))
    return false;
  value = v;
  return true;
}

bool parseInteger(std::string_view text, int64_t& value)
{
  const std::string_view t = unsigned_(trimmed(text));
  if (t.empty())
    return false;
  int64_t v = 0;
  const auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), v, 10);
  if (error != std::errc() || end != t.data() + t.size())
    return false;
  value = v;
  return true;
}

} // namespace toporoot
