// "line:column" (1-based) of the first occurrence of `needle` in a config's text, so tests
// state where a diagnostic must point without counting columns by hand.
#pragma once

#include <string>

namespace perspecta_test {

inline std::string place_of(const std::string& text, const std::string& needle, std::size_t occurrence = 0) {
  std::size_t pos = text.find(needle);
  for (std::size_t i = 0; i < occurrence && pos != std::string::npos; ++i) pos = text.find(needle, pos + 1);
  if (pos == std::string::npos) return "<" + needle + " not in the text>";
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < pos; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace perspecta_test
