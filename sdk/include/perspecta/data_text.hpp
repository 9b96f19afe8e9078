// Text read from data files (calibration, index and header files), handled so that it can
// never break an error message: readers check that each line is UTF-8 (`invalid_utf8_at`)
// and quote what they complain about with `quoted_text`, which keeps printable ASCII and writes
// every other byte as \xNN. Messages end up in run.json, and a JSON writer refuses
// invalid UTF-8 (issue 16, item 3).
#pragma once

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>

#include "perspecta/errors.hpp"

namespace perspecta {

// Offset of the first byte of `s` that is not part of a well-formed UTF-8 sequence
// (overlong forms, surrogates and code points above U+10FFFF are ill-formed), or nullopt.
inline std::optional<std::size_t> invalid_utf8_at(std::string_view s) {
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = p[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t len = 0;
    unsigned char lo = 0x80, hi = 0xbf;  // allowed range of the second byte
    if (c >= 0xc2 && c <= 0xdf) {
      len = 2;
    } else if (c >= 0xe0 && c <= 0xef) {
      len = 3;
      if (c == 0xe0) lo = 0xa0;
      if (c == 0xed) hi = 0x9f;
    } else if (c >= 0xf0 && c <= 0xf4) {
      len = 4;
      if (c == 0xf0) lo = 0x90;
      if (c == 0xf4) hi = 0x8f;
    } else {
      return i;
    }
    if (i + len > n || p[i + 1] < lo || p[i + 1] > hi) return i;
    for (std::size_t k = 2; k < len; ++k)
      if (p[i + k] < 0x80 || p[i + k] > 0xbf) return i;
    i += len;
  }
  return std::nullopt;
}

// `s` with every byte that is not part of well-formed UTF-8 written as \xNN and the rest as is:
// for text from a file that goes into a message as it stands (a topic name, a definition line).
inline std::string escape_invalid_utf8(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  while (!s.empty()) {
    const auto bad = invalid_utf8_at(s);
    if (!bad) {
      out += s;
      break;
    }
    out += s.substr(0, *bad);
    char hex[8];
    std::snprintf(hex, sizeof(hex), "\\x%02X", static_cast<unsigned char>(s[*bad]));
    out += hex;
    s.remove_prefix(*bad + 1);
  }
  return out;
}

// `s` in single quotes for an error message: printable ASCII as is, other bytes as \xNN,
// cut after `max_chars` characters of `s` (then "...").
inline std::string quoted_text(std::string_view s, std::size_t max_chars = 80) {
  std::string out = "'";
  for (std::size_t i = 0; i < s.size() && i < max_chars; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x7f && c != '\\') {
      out += char(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof(hex), "\\x%02X", c);
      out += hex;
    }
  }
  if (s.size() > max_chars) out += "...";
  return out + "'";
}

// The lines of a text data file (index, trajectory, calibration files), each checked to be
// UTF-8 and at most `max_line_bytes` long, with the line number for messages.
class TextLines {
 public:
  // Throws InvalidInput "<file>: missing (<what>)" when the file is not a readable regular file.
  TextLines(const std::filesystem::path& file, const std::string& what, std::size_t max_line_bytes = 1 << 20)
      : file_(file), max_(max_line_bytes) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) throw InvalidInput(file.string() + ": missing (" + what + ")");
    in_.open(file, std::ios::binary);
    if (!in_) throw InvalidInput(file.string() + ": cannot open for reading");
  }
  // The next line without its line break (and without a trailing '\r'); false at the end.
  // Throws InvalidInput "<file>:<line>: ..." for a line that is not UTF-8 or too long.
  bool next(std::string& line) {
    line.clear();
    bool any = false;
    for (int c; (c = in_.get()) != EOF;) {
      any = true;
      if (c == '\n') break;
      if (line.size() >= max_)
        throw InvalidInput(file_.string() + ":" + std::to_string(number_ + 1) + ": line longer than " + std::to_string(max_) + " bytes (not a text file?)");
      line += char(c);
    }
    if (!any) return false;
    ++number_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (const auto at = invalid_utf8_at(line))
      throw InvalidInput(where() + ": column " + std::to_string(*at + 1) + ": invalid UTF-8 (byte " +
                         quoted_text(line.substr(*at, 1)) + "); the file must be UTF-8 text");
    return true;
  }
  int number() const { return number_; }
  // "<file>:<line>" of the line last returned.
  std::string where() const { return file_.string() + ":" + std::to_string(number_); }

 private:
  std::filesystem::path file_;
  std::size_t max_;
  std::ifstream in_;
  int number_ = 0;
};

}  // namespace perspecta
