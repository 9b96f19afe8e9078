// Fuzz target: a PCD file (header checks, ascii checks, PCL's binary and LZF decoding).
#include "fuzz_support.hpp"
#include "perspecta/sensors/pcd_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto f = perspecta::fuzz::input_file(data, size, "fuzz.pcd");
  perspecta::fuzz::expect_clean([&] { perspecta::sensors::load_pcd_cloud(f); }, f.string());
  return 0;
}
