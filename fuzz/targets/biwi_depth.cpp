// Fuzz target: a Biwi compressed depth frame (frame_NNNNN_depth.bin).
#include "fuzz_support.hpp"
#include "perspecta/sensors/biwi_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto f = perspecta::fuzz::input_file(data, size, "frame_00001_depth.bin");
  perspecta::fuzz::expect_clean([&] { perspecta::sensors::read_biwi_depth_mm(f); }, f.string());
  return 0;
}
