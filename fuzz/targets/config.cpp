// Fuzz target: a graph config (YAML) through the loader and the validator, as
// `perspecta validate` runs them. Plugins are loaded from $PERSPECTA_FUZZ_PLUGIN_DIR when set
// (ctest sets the build's plugin folder), so the parameter and port passes run too.
#include <cstdlib>
#include <string>

#include "fuzz_support.hpp"
#include "perspecta/core/graph.hpp"
#include "perspecta/core/plugin_registry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static perspecta::core::PluginRegistry* registry = [] {
    auto* r = new perspecta::core::PluginRegistry();
    if (const char* dir = std::getenv("PERSPECTA_FUZZ_PLUGIN_DIR"); dir && *dir) r->add_path(dir);
    return r;
  }();
  const std::string text(reinterpret_cast<const char*>(data), size);
  perspecta::fuzz::expect_clean(
      [&] {
        const auto g = perspecta::core::parse_graph(text, "fuzz.yaml");
        perspecta::core::build_graph(g, *registry);
        int variants = 0;
        for (const std::string& v : perspecta::core::variant_names(g)) {
          if (++variants > 8) break;
          perspecta::core::build_graph(perspecta::core::apply_variant(g, v), *registry);
        }
      },
      "fuzz.yaml");
  return 0;
}
