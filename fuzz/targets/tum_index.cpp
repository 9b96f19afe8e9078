// Fuzz target: the index files of a TUM RGB-D folder (rgb.txt / depth.txt, groundtruth.txt).
#include "fuzz_support.hpp"
#include "perspecta/sensors/tum_rgbd_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  perspecta::fuzz::either(
      data, size, "rgb.txt", [](const auto& f) { perspecta::sensors::read_tum_file_list(f); }, "groundtruth.txt",
      [](const auto& f) { perspecta::sensors::read_tum_groundtruth(f); });
  return 0;
}
