// Fuzz target: a LASA handwriting .mat file (the bounded MAT-file reader and read_lasa).
#include "fuzz_support.hpp"
#include "perspecta/learning/lasa.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto f = perspecta::fuzz::input_file(data, size, "fuzz.mat");
  perspecta::fuzz::expect_clean([&] { perspecta::learning::read_lasa(f); }, f.string());
  return 0;
}
