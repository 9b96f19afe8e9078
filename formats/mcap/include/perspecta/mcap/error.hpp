#pragma once
// The one error type of the MCAP library: names the file and the byte offset of the damage.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace perspecta::mcap {

class McapError : public std::runtime_error {
 public:
  McapError(const std::string& file, std::uint64_t offset, const std::string& what);
  const std::string& file() const { return file_; }
  std::uint64_t offset() const { return offset_; }
  // The message without "file: offset N: " in front.
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  std::uint64_t offset_;
  std::string reason_;
};

}  // namespace perspecta::mcap
