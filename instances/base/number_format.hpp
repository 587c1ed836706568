// Shortest decimal text that reads back to the same double, so text outputs round-trip exactly.
#pragma once

#include <charconv>
#include <string>

namespace osvp {

inline std::string format_double(double value) {
  char buffer[32];
  auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, ptr);
}

// Fixed number of decimals, for tables meant to be read by people.
inline std::string format_fixed(double value, int decimals) {
  char buffer[64];
  auto [ptr, ec] =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  return std::string(buffer, ptr);
}

}  // namespace osvp
