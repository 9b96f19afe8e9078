// Structural checks on a config's YAML text, made on the parser's events before the text
// becomes a tree: linear in the text (aliases are not expanded), so hostile input stays cheap.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "perspecta/core/diagnostics.hpp"

namespace perspecta::core {

// Longest name (key, node name, plugin kind, port) a config may use, in bytes.
inline constexpr std::size_t kMaxNameBytes = 256;

// Every problem found, each at its line:column with its key path:
// - a key that is not a plain name (a map, a list, nothing, an alias of a map or list),
// - a key written twice in one map,
// - a key longer than kMaxNameBytes,
// - a name or value that is not valid UTF-8,
// - a second YAML document in the file,
// - a YAML syntax error.
std::vector<Diagnostic> lint_yaml(const std::string& text, const std::string& file);

// True when `s` is valid UTF-8 (no overlong forms, no surrogates, at most U+10FFFF).
bool valid_utf8(const std::string& s);
// `s` with every invalid UTF-8 byte replaced by U+FFFD (for messages and run.json).
std::string printable_utf8(const std::string& s);

}  // namespace perspecta::core
