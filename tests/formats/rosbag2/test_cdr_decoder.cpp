// ros2msg definitions and the generic CDR decoder on hand-built messages.
#include <gtest/gtest.h>

#include "perspecta/cdr/builtin_definitions.hpp"
#include "perspecta/cdr/cdr_decoder.hpp"

using namespace perspecta::cdr;

namespace {

// Little-endian CDR writer for the test messages (alignment from after the 4-byte header).
struct CdrBuilder {
  std::vector<std::uint8_t> b{0, 1, 0, 0};
  void align(std::size_t n) {
    while ((b.size() - 4) % n) b.push_back(0);
  }
  template <class T>
  void put(T v) {
    align(sizeof(T));
    const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
    b.insert(b.end(), p, p + sizeof(T));
  }
  void str(const std::string& s) {
    put<std::uint32_t>(static_cast<std::uint32_t>(s.size() + 1));
    b.insert(b.end(), s.begin(), s.end());
    b.push_back(0);
  }
};

}  // namespace

TEST(Ros2Msg, ParsesFieldsArraysConstantsDefaultsAndDependencies) {
  MessageRegistry r;
  r.add_definition("pkg/msg/Outer",
                   "# comment\nint32 A_CONST=5\nstring S = 'x'\nuint8[] data\nfloat64[9] k\nint16[<=3] small\n"
                   "string<=10 bounded_name\nInner inner  # trailing comment\nbool flag true\n"
                   "================================================================================\n"
                   "MSG: pkg/Inner\nHeader header\n"
                   "================================================================================\n"
                   "MSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n");
  const auto& outer = r.get("pkg/Outer");
  ASSERT_EQ(outer.fields.size(), 6u);
  EXPECT_EQ(outer.fields[0].name, "data");
  EXPECT_EQ(outer.fields[0].array, FieldDef::Array::Unbounded);
  EXPECT_EQ(outer.fields[1].array, FieldDef::Array::Fixed);
  EXPECT_EQ(outer.fields[1].array_size, 9u);
  EXPECT_EQ(outer.fields[2].array, FieldDef::Array::Bounded);
  EXPECT_EQ(outer.fields[3].primitive, Primitive::String);
  EXPECT_EQ(outer.fields[4].type, "pkg/msg/Inner");
  EXPECT_EQ(outer.fields[5].primitive, Primitive::Bool);
  EXPECT_EQ(r.get("pkg/msg/Inner").fields[0].type, "std_msgs/msg/Header");
  EXPECT_EQ(r.missing_types(), std::vector<std::string>{"builtin_interfaces/msg/Time"});
  EXPECT_THROW(r.get("pkg/msg/Nope"), std::out_of_range);
}

TEST(Ros2Msg, BadLineIsNamed) {
  MessageRegistry r;
  try {
    r.add_definition("pkg/msg/Bad", "uint8[x] data\n");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pkg/msg/Bad definition line 1"), std::string::npos) << e.what();
  }
}

TEST(Cdr, DecodesABuiltInImageAndTransforms) {
  MessageRegistry r;
  ASSERT_TRUE(add_builtin_definition(r, "sensor_msgs/msg/Image"));
  ASSERT_TRUE(add_builtin_definition(r, "tf2_msgs/msg/TFMessage"));
  EXPECT_TRUE(r.missing_types().empty());
  CdrBuilder c;
  c.put<std::int32_t>(12);
  c.put<std::uint32_t>(500);
  c.str("camera");
  c.put<std::uint32_t>(2);  // height
  c.put<std::uint32_t>(3);  // width
  c.str("rgb8");
  c.put<std::uint8_t>(0);
  c.put<std::uint32_t>(9);  // step
  c.put<std::uint32_t>(18);
  for (int i = 0; i < 18; ++i) c.b.push_back(static_cast<std::uint8_t>(i));
  const Value img = decode_cdr(r, "sensor_msgs/msg/Image", c.b.data(), c.b.size());
  EXPECT_EQ(img["header"]["stamp"]["sec"].integer(), 12);
  EXPECT_EQ(img["header"]["frame_id"].text(), "camera");
  EXPECT_EQ(img["encoding"].text(), "rgb8");
  ASSERT_EQ(img["data"].kind, Value::Kind::Bytes);
  EXPECT_EQ(img["data"].bytes.size(), 18u);
  EXPECT_EQ(img["data"].bytes[17], 17);
  EXPECT_EQ(cdr_consumed(r, "sensor_msgs/msg/Image", c.b.data(), c.b.size()), c.b.size());

  CdrBuilder t;
  t.put<std::uint32_t>(1);  // one transform
  t.put<std::int32_t>(1);
  t.put<std::uint32_t>(2);
  t.str("world");
  t.str("robot");
  for (double v : {1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 1.0}) t.put<double>(v);
  const Value tf = decode_cdr(r, "tf2_msgs/msg/TFMessage", t.b.data(), t.b.size());
  ASSERT_EQ(tf["transforms"].items.size(), 1u);
  EXPECT_EQ(tf["transforms"].items[0]["child_frame_id"].text(), "robot");
  EXPECT_DOUBLE_EQ(tf["transforms"].items[0]["transform"]["translation"]["z"].number(), 3.0);
  EXPECT_DOUBLE_EQ(tf["transforms"].items[0]["transform"]["rotation"]["w"].number(), 1.0);
}

TEST(Cdr, TruncatedDataNameTheFieldAndImpossibleCountsDoNotAllocate) {
  MessageRegistry r;
  add_builtin_definition(r, "sensor_msgs/msg/Image");
  CdrBuilder c;
  c.put<std::int32_t>(1);
  c.put<std::uint32_t>(0);
  c.str("cam");
  c.put<std::uint32_t>(1);
  try {
    decode_cdr(r, "sensor_msgs/msg/Image", c.b.data(), c.b.size());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("field 'width'"), std::string::npos) << e.what();
  }
  CdrBuilder d;
  d.put<std::uint32_t>(0xFFFFFFF0u);  // TFMessage with 4 billion transforms
  add_builtin_definition(r, "tf2_msgs/msg/TFMessage");
  EXPECT_THROW(decode_cdr(r, "tf2_msgs/msg/TFMessage", d.b.data(), d.b.size()), std::runtime_error);
  const std::uint8_t bad_header[] = {7, 7, 0, 0, 1};
  EXPECT_THROW(decode_cdr(r, "tf2_msgs/msg/TFMessage", bad_header, sizeof bad_header), std::runtime_error);
}

TEST(Cdr, SelfReferencingDefinitionIsAnErrorNotARecursion) {
  MessageRegistry r;
  r.add_definition("pkg/msg/Loop", "Loop next\n");
  const std::uint8_t data[64] = {0, 1};
  EXPECT_THROW(decode_cdr(r, "pkg/msg/Loop", data, sizeof data), std::runtime_error);
}
