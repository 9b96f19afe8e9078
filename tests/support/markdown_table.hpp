// The cells of one row of a Markdown table ("| a | b |" -> {"a", "b"}), trimmed, empty cells
// left out: for tests that assert the tables an experiment tool prints.
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace perspecta_test {

inline std::vector<std::string> markdown_cells(const std::string& row) {
  std::vector<std::string> out;
  std::stringstream ss(row);
  std::string c;
  std::getline(ss, c, '|');
  while (std::getline(ss, c, '|')) {
    const auto b = c.find_first_not_of(' '), e = c.find_last_not_of(' ');
    if (b != std::string::npos) out.push_back(c.substr(b, e - b + 1));
  }
  return out;
}

}  // namespace perspecta_test
