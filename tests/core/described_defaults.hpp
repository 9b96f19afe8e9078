// The defaults `perspecta describe <kind>` shows, read back from its text (the defaults tests).
#pragma once

#include <map>
#include <sstream>
#include <string>

namespace perspecta_test {

// name -> default text, from the "parameters:" part of `perspecta describe <kind>`
// ("  name : type = default  [constraints]"); required parameters have none.
inline std::map<std::string, std::string> described_defaults(const std::string& text) {
  std::map<std::string, std::string> out;
  std::istringstream in(text.substr(text.find("\nparameters:\n") + 13));
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("  ", 0) != 0 || line.rfind("      ", 0) == 0 || line == "  (none)") continue;
    const std::size_t colon = line.find(" : "), eq = line.find(" = ");
    if (colon == std::string::npos || eq == std::string::npos) continue;
    std::string def = line.substr(eq + 3);
    if (const std::size_t c = def.rfind("  ["); c != std::string::npos) def.resize(c);
    if (def == "(required)") continue;
    out[line.substr(2, colon - 2)] = def == "\"\"" ? "" : def;
  }
  return out;
}

}  // namespace perspecta_test
