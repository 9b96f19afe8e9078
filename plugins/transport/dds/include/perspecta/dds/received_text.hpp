// A string of a received sample, as perspecta keeps it: the peer's bytes, with every byte that is
// not well-formed UTF-8 written as \xNN. A peer may send any bytes in a CDR string; unescaped they
// would reach error messages and JSON sinks (metrics.jsonl), which need UTF-8 (issue 16).
#pragma once

#include <string>

#include "perspecta/data_text.hpp"

namespace perspecta::dds {

inline std::string received_text(const char* s) { return escape_invalid_utf8(s ? s : ""); }

}  // namespace perspecta::dds
