#include "perspecta/mcap/error.hpp"

namespace perspecta::mcap {

McapError::McapError(const std::string& file, std::uint64_t offset, const std::string& what)
    : std::runtime_error(file + ": offset " + std::to_string(offset) + ": " + what),
      file_(file),
      offset_(offset),
      reason_(what) {}

}  // namespace perspecta::mcap
