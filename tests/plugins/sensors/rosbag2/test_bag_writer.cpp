#include "test_bag_writer.hpp"

#include <sqlite3.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <cmath>
#include <cstring>
#include <functional>
#include <stdexcept>

#include "perspecta/cdr/builtin_definitions.hpp"
#include "perspecta/cdr/cdr_encoder.hpp"
#include "perspecta/mcap/writer.hpp"
#include "perspecta/rosbag2/bag_reader.hpp"
#include "perspecta/sensors/rgbd_frame_assembler.hpp"

namespace perspecta::testing {
namespace {

using namespace perspecta::cdr;

struct Msg {
  std::string topic, type;
  std::uint64_t time_ns;
  std::vector<std::uint8_t> cdr;
};

Value header(double t, const std::string& frame) {
  const auto sec = static_cast<std::int64_t>(t);
  return make_struct({{"stamp", make_struct({{"sec", make_int(sec)}, {"nanosec", make_uint(static_cast<std::uint64_t>(std::llround((t - sec) * 1e9)))}})},
                      {"frame_id", make_string(frame)}});
}

Value transform(const std::string& parent, const std::string& child, double t, const double xyz[3], const double q[4]) {
  return make_struct({{"header", header(t, parent)},
                      {"child_frame_id", make_string(child)},
                      {"transform", make_struct({{"translation", make_struct({{"x", make_float(xyz[0])}, {"y", make_float(xyz[1])}, {"z", make_float(xyz[2])}})},
                                                 {"rotation", make_struct({{"x", make_float(q[0])}, {"y", make_float(q[1])}, {"z", make_float(q[2])}, {"w", make_float(q[3])}})}})}});
}

Value camera_info(double t, int width, int height, const std::vector<double>& k) {
  std::vector<Value> kv;
  for (double x : k) kv.push_back(make_float(x));
  return make_struct({{"header", header(t, "camera_optical")}, {"height", make_uint(height)}, {"width", make_uint(width)},
                      {"distortion_model", make_string("plumb_bob")}, {"d", make_array({})}, {"k", make_array(kv)},
                      {"r", make_array(std::vector<Value>(9, make_float(0)))}, {"p", make_array(std::vector<Value>(12, make_float(0)))},
                      {"binning_x", make_uint(0)}, {"binning_y", make_uint(0)},
                      {"roi", make_struct({{"x_offset", make_uint(0)}, {"y_offset", make_uint(0)}, {"height", make_uint(0)},
                                           {"width", make_uint(0)}, {"do_rectify", make_bool(false)}})}});
}

// Static: camera optical frame 1 m above base_link, looking along base_link's x.
Value camera_mount_tf(double t) {
  const double up[3] = {0.0, 0.0, 1.0};
  const double optical_q[4] = {-0.5, 0.5, -0.5, 0.5};  // R = [0 0 1; -1 0 0; 0 -1 0]: optical -> body
  return make_struct({{"transforms", make_array({transform("base_link", "camera_optical", t, up, optical_q)})}});
}

std::vector<Msg> messages(const TestBag& b, MessageRegistry& reg) {
  for (const char* t : {"sensor_msgs/msg/Image", "sensor_msgs/msg/CameraInfo", "tf2_msgs/msg/TFMessage"}) add_builtin_definition(reg, t);
  reg.add_definition("acme_msgs/msg/Gadget", "int32 value\n");
  std::vector<Msg> out;
  const double t0 = 100.0;
  auto push = [&](const std::string& topic, const std::string& type, double t, const Value& v) {
    out.push_back({topic, type, static_cast<std::uint64_t>(std::llround(t * 1e9)), encode_cdr(reg, type, v)});
  };
  push("/tf_static", "tf2_msgs/msg/TFMessage", t0, camera_mount_tf(t0));
  push("/camera/depth/camera_info", "sensor_msgs/msg/CameraInfo", t0, camera_info(t0, b.width, b.height, {4, 0, 1.5, 0, 5, 1, 0, 0, 1}));
  for (int i = 0; i < b.frames; ++i) {
    const double t = t0 + 0.1 * (i + 1);
    const double odom[3] = {0.5 * i, 0.0, 0.0};
    const double identity_q[4] = {0, 0, 0, 1};
    push("/tf", "tf2_msgs/msg/TFMessage", t, make_struct({{"transforms", make_array({transform("odom", "base_link", t, odom, identity_q)})}}));
    const bool u16 = b.depth_encoding == "16UC1";
    std::vector<std::uint8_t> depth;
    for (int v = 0; v < b.height; ++v)
      for (int u = 0; u < b.width; ++u) {
        const float z = test_depth(i, u, v);
        if (u16) {
          const auto mm = static_cast<std::uint16_t>(std::lround(z * 1000));
          depth.push_back(mm & 0xFF);
          depth.push_back(mm >> 8);
        } else {
          std::uint8_t bytes[4];
          std::memcpy(bytes, &z, 4);
          depth.insert(depth.end(), bytes, bytes + 4);
        }
      }
    push("/camera/depth/image_raw", "sensor_msgs/msg/Image", t,
         make_struct({{"header", header(t, "camera_optical")}, {"height", make_uint(b.height)}, {"width", make_uint(b.width)},
                      {"encoding", make_string(b.depth_encoding)}, {"is_bigendian", make_uint(0)},
                      {"step", make_uint(b.width * (u16 ? 2 : 4))}, {"data", make_bytes(depth)}}));
    const int channels = b.rgb_encoding == "mono8" ? 1 : 3;
    std::vector<std::uint8_t> rgb;
    for (int v = 0; v < b.height; ++v)
      for (int u = 0; u < b.width; ++u)
        for (int c = 0; c < channels; ++c) {
          // BGR value c' of the pixel; rgb8 stores channel order reversed.
          const int bgr_c = b.rgb_encoding == "rgb8" ? 2 - c : c;
          rgb.push_back(test_colour(i, u, v, channels == 1 ? 0 : bgr_c));
        }
    const double tc = t + b.rgb_offset_s;
    push("/camera/color/image_raw", "sensor_msgs/msg/Image", tc,
         make_struct({{"header", header(tc, "camera_optical")}, {"height", make_uint(b.height)}, {"width", make_uint(b.width)},
                      {"encoding", make_string(b.rgb_encoding)}, {"is_bigendian", make_uint(0)},
                      {"step", make_uint(b.width * channels)}, {"data", make_bytes(rgb)}}));
    if (b.with_unknown_topic) push("/gadget", "acme_msgs/msg/Gadget", t, make_struct({{"value", make_int(i)}}));
  }
  return out;
}

Value pattern_image(double t, const char* encoding, int bytes_per_pixel, int frame) {
  std::vector<std::uint8_t> data(640 * 480 * bytes_per_pixel);
  for (std::size_t k = 0; k < data.size(); ++k) data[k] = static_cast<std::uint8_t>(k * 7 + frame);
  return make_struct({{"header", header(t, "camera_optical")}, {"height", make_uint(480)}, {"width", make_uint(640)},
                      {"encoding", make_string(encoding)}, {"is_bigendian", make_uint(0)},
                      {"step", make_uint(640 * bytes_per_pixel)}, {"data", make_bytes(std::move(data))}});
}

}  // namespace

int write_large_bag_mcap(const std::filesystem::path& file, std::uint64_t bytes) {
  MessageRegistry reg;
  for (const char* t : {"sensor_msgs/msg/Image", "sensor_msgs/msg/CameraInfo", "tf2_msgs/msg/TFMessage"}) add_builtin_definition(reg, t);
  mcap::WriterOptions o;
  o.compression = "";  // the file on disk is the size measured
  mcap::Writer w(file.string(), {"ros2", "bench"}, o);
  const std::pair<const char*, const char*> topics[] = {{"/camera/color/image_raw", "sensor_msgs/msg/Image"},
                                                        {"/camera/depth/image_raw", "sensor_msgs/msg/Image"},
                                                        {"/camera/depth/camera_info", "sensor_msgs/msg/CameraInfo"},
                                                        {"/tf_static", "tf2_msgs/msg/TFMessage"}};
  for (std::uint16_t i = 0; i < 4; ++i) {
    const std::string text = builtin_definition_text(topics[i].second);
    w.add_schema({std::uint16_t(i + 1), topics[i].second, "ros2msg", mcap::Bytes(text.begin(), text.end())});
    w.add_channel({std::uint16_t(i + 1), std::uint16_t(i + 1), topics[i].first, "cdr", {}});
  }
  auto put = [&](std::uint16_t channel, double t, const std::vector<std::uint8_t>& cdr) {
    const auto ns = std::uint64_t(t * 1e9);
    w.add_message(channel, 0, ns, ns, cdr.data(), cdr.size());
  };
  put(4, 1.0, encode_cdr(reg, "tf2_msgs/msg/TFMessage", camera_mount_tf(1.0)));
  put(3, 1.0, encode_cdr(reg, "sensor_msgs/msg/CameraInfo", camera_info(1.0, 640, 480, {525, 0, 319.5, 0, 525, 239.5, 0, 0, 1})));
  int frames = 0;
  while (w.bytes_written() < bytes) {
    const double t = 1.0 + frames / 30.0;
    put(1, t, encode_cdr(reg, "sensor_msgs/msg/Image", pattern_image(t, "rgb8", 3, frames)));
    put(2, t, encode_cdr(reg, "sensor_msgs/msg/Image", pattern_image(t, "16UC1", 2, frames)));
    ++frames;
  }
  w.close();
  return frames;
}

namespace {
double resident_mb() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return double(resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}
}  // namespace

double StreamingResult::beyond_one_frame_mb() const {
  const double frame_mb = (640.0 * 480 * 3 + 640.0 * 480 * 4) / (1024.0 * 1024.0);
  return peak_resident_mb - resident_before_mb - frame_mb;
}

StreamingResult stream_large_bag(const std::filesystem::path& file) {
  StreamingResult r;
  r.resident_before_mb = r.peak_resident_mb = resident_mb();
  const auto start = std::chrono::steady_clock::now();
  rosbag2::BagReader reader(file.string());
  sensors::AssemblerOptions o;
  o.rgb_topic = "/camera/color/image_raw";
  o.depth_topic = "/camera/depth/image_raw";
  o.camera_info_topic = "/camera/depth/camera_info";
  sensors::RgbdFrameAssembler assembler(o, file.string());
  std::shared_ptr<RgbdFrame> last;
  while (auto m = reader.next()) {
    if (auto f = assembler.feed(reader.topics()[m->topic].name, reader.decode(*m))) {
      last = std::move(f);
      ++r.frames;
    }
    r.peak_resident_mb = std::max(r.peak_resident_mb, resident_mb());
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

float test_depth(int i, int u, int v) { return u == 0 && v == 0 ? 0.0f : 1.0f + 0.25f * u + 0.5f * v + 0.125f * i; }
std::uint8_t test_colour(int i, int u, int v, int c) { return static_cast<std::uint8_t>(10 * u + 40 * v + c + 3 * i); }

void write_test_bag_mcap(const std::filesystem::path& file, const TestBag& b) {
  MessageRegistry reg;
  const auto msgs = messages(b, reg);
  mcap::Writer w(file.string(), {"ros2", "perspecta-test"}, {});
  std::vector<std::string> topics;
  for (const auto& m : msgs) {
    if (std::find(topics.begin(), topics.end(), m.topic) != topics.end()) continue;
    topics.push_back(m.topic);
    const auto id = static_cast<std::uint16_t>(topics.size());
    const std::string text = m.type == "acme_msgs/msg/Gadget" ? "int32 value\n" : builtin_definition_text(m.type);
    w.add_schema({id, m.type, "ros2msg", mcap::Bytes(text.begin(), text.end())});
    w.add_channel({id, id, m.topic, "cdr", {}});
  }
  std::uint32_t seq = 0;
  for (const auto& m : msgs) {
    const auto id = static_cast<std::uint16_t>(std::find(topics.begin(), topics.end(), m.topic) - topics.begin() + 1);
    w.add_message(id, seq++, m.time_ns, m.time_ns, m.cdr.data(), m.cdr.size());
  }
  w.close();
}

void write_test_bag_db3(const std::filesystem::path& file, const TestBag& b) {
  MessageRegistry reg;
  const auto msgs = messages(b, reg);
  std::filesystem::remove(file);
  sqlite3* db = nullptr;
  if (sqlite3_open(file.c_str(), &db) != SQLITE_OK) throw std::runtime_error("cannot create " + file.string());
  auto exec = [&](const std::string& sql) {
    char* err = nullptr;
    if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
      const std::string e = err ? err : "?";
      sqlite3_free(err);
      throw std::runtime_error(e);
    }
  };
  // The schema rosbag2 Foxy/Galactic wrote: no message_definitions table.
  exec("CREATE TABLE topics(id INTEGER PRIMARY KEY,name TEXT NOT NULL,type TEXT NOT NULL,serialization_format TEXT NOT NULL,offered_qos_profiles TEXT NOT NULL);"
       "CREATE TABLE messages(id INTEGER PRIMARY KEY,topic_id INTEGER NOT NULL,timestamp INTEGER NOT NULL, data BLOB NOT NULL);");
  std::vector<std::string> topics;
  for (const auto& m : msgs) {
    if (std::find(topics.begin(), topics.end(), m.topic) != topics.end()) continue;
    topics.push_back(m.topic);
    exec("INSERT INTO topics VALUES(" + std::to_string(topics.size()) + ",'" + m.topic + "','" + m.type + "','cdr','')");
  }
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(db, "INSERT INTO messages(topic_id, timestamp, data) VALUES(?,?,?)", -1, &s, nullptr);
  for (const auto& m : msgs) {
    sqlite3_bind_int64(s, 1, std::find(topics.begin(), topics.end(), m.topic) - topics.begin() + 1);
    sqlite3_bind_int64(s, 2, static_cast<sqlite3_int64>(m.time_ns));
    sqlite3_bind_blob(s, 3, m.cdr.data(), static_cast<int>(m.cdr.size()), SQLITE_TRANSIENT);
    sqlite3_step(s);
    sqlite3_reset(s);
  }
  sqlite3_finalize(s);
  sqlite3_close(db);
}

}  // namespace perspecta::testing
