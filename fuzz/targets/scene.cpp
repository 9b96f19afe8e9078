// Fuzz target: a synthetic-world scene (YAML) through the scene parser and its checks.
#include <string>

#include "fuzz_support.hpp"
#include "perspecta/synthetic/scene_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  perspecta::synthetic::SceneLoadOptions options;
  options.makehuman_dir = "/nonexistent/makehuman";  // MakeHuman heads fail fast instead of loading meshes
  const std::string text(reinterpret_cast<const char*>(data), size);
  perspecta::fuzz::expect_clean([&] { perspecta::synthetic::parse_scene(text, "fuzz_scene.yaml", options); },
                                "fuzz_scene.yaml");
  return 0;
}
