// Numbers read from files and options: the whole text must be one number,
// in the C locale whatever the application set (std::from_chars), so that
// "abc", "1.5" for an id, "3 x" or a decimal comma are refused instead of
// read as 0 or as their first digits.
#pragma once

#include <cstdint>
#include <string_view>

namespace toporoot
{

/// A decimal floating-point number (an optional sign, digits, a point, an
/// exponent; "inf" and "nan" too), surrounding blanks allowed. False on
/// anything else.
bool parseDouble(std::string_view text, double& value);

/// As parseDouble, refusing NaN and infinities.
bool parseFiniteDouble(std::string_view text, double& value);

/// A decimal integer (an optional sign, digits) that fits int64_t,
/// surrounding blanks allowed. False on anything else ("1.5", "1e3", "").
bool parseInteger(std::string_view text, int64_t& value);

} // namespace toporoot
