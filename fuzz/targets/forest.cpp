// Fuzz target: the project's own forest file (.forest, e.g. models/heads.forest).
#include "fuzz_support.hpp"
#include "perspecta/head_pose/forest_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto f = perspecta::fuzz::input_file(data, size, "fuzz.forest");
  perspecta::fuzz::expect_clean([&] { perspecta::head_pose::read_forest(f); }, f.string());
  return 0;
}
