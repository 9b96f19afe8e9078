// Writes a seeded random table scene (scene YAML, docs/synthetic_world.md) to a file or
// stdout: scene_generator --seed N --out file.yaml [--kind people|clutter] [--frames N].
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>

#include "perspecta/errors.hpp"
#include "perspecta/synthetic/scene_generator.hpp"
#include "perspecta/synthetic/scene_parser.hpp"

int main(int argc, char** argv) {
  using namespace perspecta::synthetic;
  CLI::App app{"Seeded random table scenes (people around a table, or cluttered tables) as scene YAML"};
  std::uint64_t seed = 1;
  std::string out, kind = "people_around_table";
  int frames = 0;
  app.add_option("--seed", seed, "random seed (the same seed gives the same scene)")->required();
  app.add_option("--out", out, "scene file to write (- or absent: stdout)");
  app.add_option("--kind", kind, "people_around_table (people) or cluttered_table (clutter)");
  app.add_option("--frames", frames, "number of frames (default: 90 for people, 3 for clutter)")
      ->check(CLI::Range(1, 100000));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    SceneGeneratorOptions o = SceneGeneratorOptions::defaults(scene_kind_from_string(kind));
    if (frames > 0) o.frames = frames;
    const std::string yaml = generate_table_scene(seed, o);
    parse_scene(yaml, out.empty() || out == "-" ? "generated.yaml" : out);   // never writes an invalid scene
    if (out.empty() || out == "-") {
      std::cout << yaml;
      return 0;
    }
    std::ofstream f(out);
    if (!(f << yaml)) {
      std::cerr << "scene_generator: cannot write '" << out << "'\n";
      return 1;
    }
  } catch (const perspecta::InvalidInput& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
