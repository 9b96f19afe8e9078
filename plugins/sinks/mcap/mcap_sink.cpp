#include "perspecta/sinks/mcap_sink.hpp"

#include <cstring>
#include <map>

#include <nlohmann/json.hpp>

#include "perspecta/errors.hpp"
#include "perspecta/messages.hpp"
#include "perspecta/sinks/foxglove_channels.hpp"
#include "perspecta/sinks/foxglove_json.hpp"
#include "perspecta/sinks/ros2_messages.hpp"

namespace perspecta::sinks {

McapSink::~McapSink() { stop_thread(); }

void McapSink::setup(Spec& s) {
  s.describe(
      "Writes a run into one MCAP file (chunked, lz4 or zstd, with message indexes and summary) that Foxglove "
      "opens as it is. encoding json: colour and depth (foxglove.RawImage), calibration "
      "(foxglove.CameraCalibration), the frames W, R, K, K_optical and every H_j (foxglove.FrameTransforms), the "
      "cloud (foxglove.PointCloud). encoding ros2 (profile ros2, message encoding cdr, ros2msg schemas as rosbag2 "
      "writes them, so sensor.rosbag2 plays the file): sensor_msgs/msg/Image (rgb8; depth 32FC1 or 16UC1), "
      "CameraInfo, PointCloud2 and tf2_msgs/msg/TFMessage. Both: heads with gaze arrows, objects and lines of "
      "sight green / red (foxglove.SceneUpdate), each person's rendered view (an image), P and metrics (JSON). "
      "See docs/foxglove.md.");
  declare_foxglove_inputs(s);
  s.param(path_, "path", "output file (default: run.mcap in the node's run folder)", "").output_path();
  s.param(encoding_, "encoding",
          "message encoding of images, calibration, cloud and TF: Foxglove JSON, or ROS 2 CDR (a ROS 2 bag)", "json")
      .choices({"json", "ros2"});
  s.param(depth_encoding_name_, "depth_encoding",
          "encoding ros2: depth as 32FC1 (metres, exact) or 16UC1 (millimetres, 0 = invalid)", "32FC1")
      .choices({"32FC1", "16UC1"});
  s.param(cloud_stride_, "cloud_stride", "record every n-th point of the cloud (1 = all): /cloud is most of the bytes", 1)
      .range(1, 1024);
  s.param(compression_, "compression", "chunk compression", "zstd").choices({"zstd", "lz4", "none"});
  s.param(chunk_kb_, "chunk_kb", "uncompressed chunk size (KiB)", 1024).range(1, 1 << 20);
  s.param(threaded_, "threaded",
          "encode, compress and write on a thread of the sink's own, so that the graph goes on meanwhile", true);
  s.param(queue_ticks_, "queue_ticks", "threaded: ticks waiting to be written before the graph waits for the writer", 4)
      .range(1, 1000);
}

void McapSink::open(Context& c) {
  close();
  file_ = path_.empty() ? c.output_dir() / "run.mcap" : std::filesystem::path(path_);
  std::error_code ec;
  if (file_.has_parent_path()) std::filesystem::create_directories(file_.parent_path(), ec);
  depth_encoding_ = ros2::depth_encoding(depth_encoding_name_);
  mcap::WriterOptions o;
  o.compression = compression_ == "none" ? "" : compression_;
  o.chunk_size = std::uint64_t(chunk_kb_) * 1024;
  // Profile "ros2" (MCAP's well-known profiles): a rosbag2 reader takes the file as a bag.
  const mcap::Header header{encoding_ == "ros2" ? "ros2" : "", "perspecta sink.mcap"};
  try {
    writer_ = std::make_unique<mcap::Writer>(file_.string(), header, o);
  } catch (const std::exception& e) {
    throw InvalidInput(c.node_name() + ": " + e.what());
  }
  channel_of_topic_.clear();
  schema_ids_.clear();
  schema_of_topic_.clear();
  sequence_ = 0;
  ticks_ = 0;
  stopping_ = false;
  writer_error_ = nullptr;
  queue_.clear();
  if (threaded_) thread_ = std::thread([this] { writer_loop(); });
}

void McapSink::write_json(const FoxgloveMessage& m, double stamp) {
  // The text goes straight into the chunk: the base64 of megabytes is written once, in place.
  const JsonText text = m.json();
  write_bytes(m.topic, m.schema, "jsonschema", "json", text.size(),
              [&text](std::uint8_t* out) { text.write(reinterpret_cast<char*>(out)); }, stamp);
}

void McapSink::write_cdr(const std::string& topic, const std::string& type, double stamp) {
  const std::uint8_t* data = cdr_.bytes().data();
  const std::size_t size = cdr_.size();
  write_bytes(topic, type, "ros2msg", "cdr", size, [data, size](std::uint8_t* out) { std::memcpy(out, data, size); },
              stamp);
}

void McapSink::write_bytes(const std::string& topic, const std::string& schema, const std::string& schema_encoding,
                           const std::string& message_encoding, std::size_t size,
                           const std::function<void(std::uint8_t*)>& fill, double stamp) {
  auto channel = channel_of_topic_.find(topic);
  if (channel == channel_of_topic_.end()) {
    auto schema_id = schema_ids_.find(schema);
    if (schema_id == schema_ids_.end()) {
      const auto id = static_cast<std::uint16_t>(schema_ids_.size() + 1);
      const std::string text = schema_encoding == "ros2msg" ? ros2::definition(schema) : channel_schema(schema);
      writer_->add_schema({id, schema, schema_encoding, mcap::Bytes(text.begin(), text.end())});
      schema_id = schema_ids_.emplace(schema, id).first;
    }
    const auto id = static_cast<std::uint16_t>(channel_of_topic_.size() + 1);
    // ROS 2 channels carry their QoS, as rosbag2's own MCAP storage writes them.
    std::map<std::string, std::string> metadata;
    if (message_encoding == "cdr") metadata["offered_qos_profiles"] = ros2::offered_qos_profiles();
    writer_->add_channel({id, schema_id->second, topic, message_encoding, std::move(metadata)});
    channel = channel_of_topic_.emplace(topic, id).first;
    schema_of_topic_[topic] = schema;
  }
  const auto ns = static_cast<std::uint64_t>(std::max(0.0, stamp) * 1e9 + 0.5);
  writer_->add_message(channel->second, sequence_++, ns, ns, size, fill);
}

void McapSink::write_tick(const Tick& t) {
  const double stamp = t.stamp;
  const FoxgloveTick& in = t.in;
  if (encoding_ != "ros2") {
    // Foxglove JSON: the channel list sink.foxglove serves too.
    for (const FoxgloveMessage& m : foxglove_messages(in, stamp, cloud_stride_)) write_json(m, stamp);
    return;
  }
  // ROS 2: TF and the calibration first, since a player (sensor.rosbag2) pairs the images of a
  // tick with the transforms and intrinsics it has read before them.
  if (in.frame || in.heads) {
    ros2::tf_message(cdr_, in.frame.get(), in.heads.get(), stamp);
    write_cdr("/tf", ros2::kTfMessage, stamp);
  }
  if (const RgbdFrame* frame = in.frame.get()) {
    ros2::camera_info(cdr_, frame->intrinsics, stamp, "K_optical");
    write_cdr("/camera/calibration", ros2::kCameraInfo, stamp);
    if (!frame->rgb.empty()) {
      ros2::image(cdr_, frame->rgb, stamp, "K_optical");
      write_cdr("/camera/rgb", ros2::kImage, stamp);
    }
    if (!frame->depth.empty()) {
      ros2::depth_image(cdr_, frame->depth, stamp, "K_optical", depth_encoding_);
      write_cdr("/camera/depth", ros2::kImage, stamp);
    }
  }
  if (in.cloud) {
    ros2::point_cloud2(cdr_, *in.cloud, stamp, cloud_stride_);
    write_cdr("/cloud", ros2::kPointCloud2, stamp);
  }
  if (const ImageSet* views = in.views.get()) {
    for (std::size_t k = 0; k < views->images.size() && k < views->names.size(); ++k) {
      ros2::image(cdr_, views->images[k], stamp, "K_optical");
      write_cdr("/views/" + views->names[k], ros2::kImage, stamp);
    }
  }
  // What ROS 2 has no message for stays Foxglove JSON in the same file: the scene, P, metrics.
  for (const FoxgloveMessage& m : foxglove_messages(in, stamp, cloud_stride_)) {
    const bool as_cdr = m.topic == "/tf" || m.topic == "/camera/calibration" || m.topic == "/camera/rgb" ||
                        m.topic == "/camera/depth" || m.topic == "/cloud" || m.topic.rfind("/views/", 0) == 0;
    if (!as_cdr) write_json(m, stamp);
  }
}

void McapSink::writer_loop() {
  for (;;) {
    Tick tick;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping, everything written
      tick = std::move(queue_.front());
    }
    try {
      if (!writer_error_) write_tick(tick);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      writer_error_ = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      queue_.pop_front();  // popped after writing, so that a full queue bounds the ticks held
    }
    changed_.notify_all();
  }
}

void McapSink::stop_thread() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void McapSink::rethrow_writer_error(Context& c) {
  std::exception_ptr error;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    error = writer_error_;
  }
  if (!error) return;
  try {
    std::rethrow_exception(error);
  } catch (const std::exception& e) {
    throw RuntimeFailure(c.node_name() + ": writing " + file_.string() + ": " + e.what());
  }
}

void McapSink::process(Context& c) {
  Tick t;
  t.in = foxglove_tick(c);
  t.stamp = foxglove_stamp(t.in, ticks_++);
  if (!threaded_) {
    try {
      write_tick(t);
    } catch (const std::exception& e) {
      throw RuntimeFailure(c.node_name() + ": writing " + file_.string() + ": " + e.what());
    }
    return;
  }
  rethrow_writer_error(c);
  {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return queue_.size() < std::size_t(queue_ticks_) || writer_error_; });
    queue_.push_back(std::move(t));
  }
  changed_.notify_all();
}

void McapSink::finish(Context& c) {
  stop_thread();  // writes what is queued
  rethrow_writer_error(c);
  try {
    if (writer_) writer_->close();
  } catch (const std::exception& e) {
    throw RuntimeFailure(c.node_name() + ": " + e.what());
  }
  c.log("sink.mcap: wrote " + file_.string() + " (" + std::to_string(sequence_) + " messages on " +
        std::to_string(channel_of_topic_.size()) + " channels, " + encoding_ + " encoding)");
}

void McapSink::close() {
  stop_thread();
  writer_.reset();
}

}  // namespace perspecta::sinks
