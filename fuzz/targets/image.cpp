// Fuzz target: a PNG or JPEG of an RGB-D data set, read as colour and as 16-bit depth.
#include "fuzz_support.hpp"
#include "perspecta/sensors/image_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto f = perspecta::fuzz::input_file(data, size, "fuzz.img");
  perspecta::fuzz::expect_clean([&] { perspecta::sensors::read_color_image(f); }, f.string());
  perspecta::fuzz::expect_clean([&] { perspecta::sensors::read_depth_png(f, 1000.0); }, f.string());
  return 0;
}
