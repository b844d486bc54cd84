// Strict number parsing (options, PLY, RSML, headers): whole tokens only,
// and every number accepted reads back from its shortest text.
#include "StrictNumbers.h"

#include <charconv>
#include <cmath>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  double d = 0, again = 0;
  if (toporoot::parseFiniteDouble(text, d))
  {
    char buffer[64];
    const auto [end, error] = std::to_chars(buffer, buffer + sizeof(buffer), d);
    if (error != std::errc() || !toporoot::parseFiniteDouble(std::string_view(buffer, end - buffer), again) ||
      again != d)
      __builtin_trap();
  }
  int64_t i = 0, back = 0;
  if (toporoot::parseInteger(text, i))
  {
    const std::string shown = std::to_string(i);
    if (!toporoot::parseInteger(shown, back) || back != i || !toporoot::parseDouble(shown, d))
      __builtin_trap();
  }
  return 0;
}
