#include "perspecta/cdr/builtin_definitions.hpp"

#include <map>
#include <set>
#include <stdexcept>
#include <vector>

namespace perspecta::cdr {
namespace {

// Written from the ROS 2 interface definitions (common_interfaces, rcl_interfaces), fields only.
const char* const kTime = "int32 sec\nuint32 nanosec\n";
const char* const kHeader = "builtin_interfaces/Time stamp\nstring frame_id\n";
const char* const kVector3 = "float64 x\nfloat64 y\nfloat64 z\n";
const char* const kQuaternion = "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n";
const char* const kTransform = "Vector3 translation\nQuaternion rotation\n";
const char* const kTransformStamped = "std_msgs/Header header\nstring child_frame_id\nTransform transform\n";
const char* const kImage =
    "std_msgs/Header header\nuint32 height\nuint32 width\nstring encoding\nuint8 is_bigendian\n"
    "uint32 step\nuint8[] data\n";
const char* const kRoi = "uint32 x_offset\nuint32 y_offset\nuint32 height\nuint32 width\nbool do_rectify\n";
const char* const kCameraInfo =
    "std_msgs/Header header\nuint32 height\nuint32 width\nstring distortion_model\nfloat64[] d\n"
    "float64[9] k\nfloat64[9] r\nfloat64[12] p\nuint32 binning_x\nuint32 binning_y\nRegionOfInterest roi\n";
const char* const kPointField =
    "uint8 INT8=1\nuint8 UINT8=2\nuint8 INT16=3\nuint8 UINT16=4\nuint8 INT32=5\nuint8 UINT32=6\n"
    "uint8 FLOAT32=7\nuint8 FLOAT64=8\nstring name\nuint32 offset\nuint8 datatype\nuint32 count\n";
const char* const kPointCloud2 =
    "std_msgs/Header header\nuint32 height\nuint32 width\nPointField[] fields\nbool is_bigendian\n"
    "uint32 point_step\nuint32 row_step\nuint8[] data\nbool is_dense\n";
const char* const kTfMessage = "geometry_msgs/TransformStamped[] transforms\n";

// Type -> (fields, the types the fields name as they spell them: "pkg/Name", sorted).
const std::map<std::string, std::pair<const char*, std::vector<std::string>>>& table() {
  static const std::map<std::string, std::pair<const char*, std::vector<std::string>>> t = {
      {"builtin_interfaces/msg/Time", {kTime, {}}},
      {"std_msgs/msg/Header", {kHeader, {"builtin_interfaces/Time"}}},
      {"geometry_msgs/msg/Vector3", {kVector3, {}}},
      {"geometry_msgs/msg/Quaternion", {kQuaternion, {}}},
      {"geometry_msgs/msg/Transform", {kTransform, {"geometry_msgs/Quaternion", "geometry_msgs/Vector3"}}},
      {"geometry_msgs/msg/TransformStamped", {kTransformStamped, {"geometry_msgs/Transform", "std_msgs/Header"}}},
      {"sensor_msgs/msg/Image", {kImage, {"std_msgs/Header"}}},
      {"sensor_msgs/msg/RegionOfInterest", {kRoi, {}}},
      {"sensor_msgs/msg/CameraInfo", {kCameraInfo, {"sensor_msgs/RegionOfInterest", "std_msgs/Header"}}},
      {"sensor_msgs/msg/PointField", {kPointField, {}}},
      {"sensor_msgs/msg/PointCloud2", {kPointCloud2, {"sensor_msgs/PointField", "std_msgs/Header"}}},
      {"tf2_msgs/msg/TFMessage", {kTfMessage, {"geometry_msgs/TransformStamped"}}},
  };
  return t;
}

// rosbag2's complete definition (rosbag2_cpp LocalMessageDefinitionSource::get_full_text, see
// rosbag2's docs/message_definition_encoding.md): a type's text, then depth first each type it
// names (in sorted order) that was not written yet, after "\n", a line of 80 '=' and
// "MSG: pkg/Name".
void append_dependencies(const std::string& type, std::set<std::string>& seen, std::string& text) {
  for (const auto& dep : table().at(type).second) {
    if (!seen.insert(dep).second) continue;
    const std::string name = MessageRegistry::normalise_type(dep);
    text += "\n" + std::string(80, '=') + "\nMSG: " + dep + "\n" + table().at(name).first;
    append_dependencies(name, seen, text);
  }
}

}  // namespace

std::string builtin_definition_text(const std::string& type) {
  const std::string name = MessageRegistry::normalise_type(type);
  const auto it = table().find(name);
  if (it == table().end()) throw std::out_of_range("no built-in message definition for '" + type + "'");
  std::string text = it->second.first;
  std::set<std::string> seen;
  append_dependencies(name, seen, text);
  return text;
}

bool add_builtin_definition(MessageRegistry& registry, const std::string& type) {
  const auto it = table().find(MessageRegistry::normalise_type(type));
  if (it == table().end()) return false;
  registry.add_definition(it->first, it->second.first);
  for (const auto& dep : it->second.second) add_builtin_definition(registry, dep);
  return true;
}

}  // namespace perspecta::cdr
