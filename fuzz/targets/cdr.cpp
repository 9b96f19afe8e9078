// Fuzz target: one CDR-serialised ROS 2 message: the first input byte chooses the type among the
// built-in definitions sensor.rosbag2 uses for .db3 bags without schemas, the rest is the
// message (encapsulation header first). decode_cdr must answer with a std::runtime_error naming
// the type and the byte offset, never read past the end or allocate a corrupt length.
#include <array>

#include "fuzz_support.hpp"
#include "perspecta/cdr/builtin_definitions.hpp"
#include "perspecta/cdr/cdr_decoder.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace cdr = perspecta::cdr;
  static const std::array<const char*, 6> kTypes = {"sensor_msgs/msg/Image",      "sensor_msgs/msg/CameraInfo",
                                                    "sensor_msgs/msg/PointCloud2", "tf2_msgs/msg/TFMessage",
                                                    "geometry_msgs/msg/TransformStamped", "std_msgs/msg/Header"};
  static const cdr::MessageRegistry registry = [] {
    cdr::MessageRegistry r;
    for (const char* t : kTypes) cdr::add_builtin_definition(r, t);
    return r;
  }();
  if (size == 0) return 0;
  const std::string type = kTypes[data[0] % kTypes.size()];
  perspecta::fuzz::expect_clean_as<std::runtime_error>(
      [&] { cdr::decode_cdr(registry, type, data + 1, size - 1); }, type);
  return 0;
}
