#pragma once
// ROS 2 message definitions in the `ros2msg` text form rosbag2 embeds in MCAP schemas and in
// .db3 `message_definitions`: the root type's fields, then each dependency after a line of '='
// and "MSG: pkg/Type". Constants are skipped, default values ignored.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace perspecta::cdr {

enum class Primitive {
  None,  // a nested message
  Bool, Byte, Char, Int8, Uint8, Int16, Uint16, Int32, Uint32, Int64, Uint64, Float32, Float64,
  String, WString,
};

struct FieldDef {
  std::string name;
  Primitive primitive = Primitive::None;
  std::string type;  // full nested type name "pkg/msg/Name" when primitive == None
  enum class Array { None, Fixed, Bounded, Unbounded } array = Array::None;
  std::uint64_t array_size = 0;  // Fixed: the size; Bounded: the bound
};

struct MessageDef {
  std::string name;  // "pkg/msg/Name"
  std::vector<FieldDef> fields;
};

// Every message type a definition text declares, by full name.
class MessageRegistry {
 public:
  // Parses `text` (the definition of `root_type` and its dependencies) and adds its types.
  // Throws std::invalid_argument naming the type, line and text when a line does not parse.
  void add_definition(const std::string& root_type, const std::string& text);
  bool has(const std::string& type) const { return types_.count(normalise_type(type)) > 0; }
  // Throws std::out_of_range naming the type when it is unknown.
  const MessageDef& get(const std::string& type) const;
  // Names of nested types some field refers to that no definition declares.
  std::vector<std::string> missing_types() const;

  // "pkg/Name" and "pkg/msg/Name" -> "pkg/msg/Name".
  static std::string normalise_type(const std::string& type);

 private:
  std::map<std::string, MessageDef> types_;
};

}  // namespace perspecta::cdr
