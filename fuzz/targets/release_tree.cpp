// Fuzz target: a tree of Fanelli et al.'s released head-pose forest (treeNNN.bin).
#include "fuzz_support.hpp"
#include "perspecta/head_pose/forest_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto f = perspecta::fuzz::input_file(data, size, "tree000.bin");
  perspecta::fuzz::expect_clean([&] { perspecta::head_pose::read_release_tree(f); }, f.string());
  return 0;
}
