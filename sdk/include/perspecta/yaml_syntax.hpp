// A yaml-cpp parser exception as a located message: one wording ("YAML syntax error: ...") for
// every reader of YAML (graph configs, their lint, scenes), with the parser's text made safe to
// quote (yaml-cpp quotes the offending bytes, which need not be UTF-8). Header-only: include it
// where yaml-cpp is already used.
#pragma once

#include <string>

#include <yaml-cpp/exceptions.h>

#include "perspecta/data_text.hpp"

namespace perspecta {

struct YamlSyntaxError {
  int line = 0;     // 1-based, 0 = unknown
  int column = 0;   // 1-based
  std::string message;

  // "file:line:column: message" (the place left out when unknown).
  std::string located(const std::string& file) const {
    return file + (line > 0 ? ":" + std::to_string(line) + ":" + std::to_string(column) : std::string()) + ": " +
           message;
  }
};

inline YamlSyntaxError yaml_syntax_error(const YAML::Exception& e) {
  YamlSyntaxError out;
  if (!e.mark.is_null()) {
    out.line = e.mark.line + 1;
    out.column = e.mark.column + 1;
  }
  out.message = "YAML syntax error: " + escape_invalid_utf8(e.msg);
  return out;
}

}  // namespace perspecta
