// Fuzz target: a Biwi pose file (frame_NNNNN_pose.bin) or calibration (depth.cal).
#include "fuzz_support.hpp"
#include "perspecta/sensors/biwi_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  perspecta::fuzz::either(
      data, size, "frame_00001_pose.bin", [](const auto& f) { perspecta::sensors::read_biwi_pose(f); }, "depth.cal",
      [](const auto& f) { perspecta::sensors::read_biwi_calibration(f); });
  return 0;
}
