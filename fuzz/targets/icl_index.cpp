// Fuzz target: the index files of an ICL-NUIM folder (rgbd.match, trajectory.log).
#include "fuzz_support.hpp"
#include "perspecta/sensors/icl_nuim_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  perspecta::fuzz::either(
      data, size, "rgbd.match", [](const auto& f) { perspecta::sensors::read_icl_match(f); }, "trajectory.log",
      [](const auto& f) { perspecta::sensors::read_log_trajectory(f); });
  return 0;
}
