#include "perspecta/core/diagnostics.hpp"

namespace perspecta::core {

std::string Diagnostic::str() const {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line) + ":" + std::to_string(column);
  s += ": ";
  if (!variant.empty()) s += "variant '" + variant + "': ";
  if (!path.empty()) s += path + ": ";
  return s + message;
}

namespace {
std::string join(const std::vector<Diagnostic>& d) {
  std::string s;
  for (std::size_t i = 0; i < d.size(); ++i) s += (i ? "\n" : "") + d[i].str();
  return s;
}
}  // namespace

ConfigErrors::ConfigErrors(std::vector<Diagnostic> d) : InvalidInput(join(d)), diagnostics(std::move(d)) {}

}  // namespace perspecta::core
