// sink.mcap: writes a run into one MCAP file Foxglove opens as it is, its channels in Foxglove's
// JSON encoding or as ROS 2 messages in CDR (node class; the plugin export is in node.cpp so
// that tests can drive the class directly).
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "perspecta/mcap/writer.hpp"
#include "perspecta/messages.hpp"
#include "perspecta/roles/sink.hpp"
#include "perspecta/sinks/foxglove_channels.hpp"
#include "perspecta/sinks/ros2_messages.hpp"

namespace perspecta::sinks {

class McapSink : public Sink {
 public:
  ~McapSink() override;

  void setup(Spec& s) override;
  void open(Context& c) override;
  void process(Context& c) override;
  void finish(Context& c) override;
  void close() override;

  // Topic -> schema name of every channel written so far (after finish() when threaded).
  const std::map<std::string, std::string>& channels() const { return schema_of_topic_; }

 private:
  // One tick's inputs; messages are immutable, so the writer thread may read them later.
  struct Tick {
    double stamp = 0;
    FoxgloveTick in;
  };

  void write_tick(const Tick& t);
  void write_json(const FoxgloveMessage& m, double stamp);
  // The message the ros2:: encoder last wrote into cdr_.
  void write_cdr(const std::string& topic, const std::string& type, double stamp);
  // A message of `size` bytes that `fill` writes in place (mcap::Writer::add_message).
  void write_bytes(const std::string& topic, const std::string& schema, const std::string& schema_encoding,
                   const std::string& message_encoding, std::size_t size, const std::function<void(std::uint8_t*)>& fill,
                   double stamp);
  void writer_loop();
  void stop_thread();
  void rethrow_writer_error(Context& c);

  // The parameters, bound in setup (their defaults are the declarations).
  std::string path_, compression_, encoding_, depth_encoding_name_;
  int chunk_kb_{}, queue_ticks_{}, cloud_stride_{};
  bool threaded_{};
  ros2::DepthEncoding depth_encoding_ = ros2::DepthEncoding::Float32;   // from depth_encoding_name_ at open
  std::filesystem::path file_;
  std::unique_ptr<mcap::Writer> writer_;
  std::map<std::string, std::uint16_t> channel_of_topic_;
  std::map<std::string, std::uint16_t> schema_ids_;
  std::map<std::string, std::string> schema_of_topic_;
  std::uint32_t sequence_ = 0;
  std::int64_t ticks_ = 0;
  cdr::CdrWriter cdr_;  // reused for every ROS 2 message (by the writer thread when threaded)

  // The writer thread: ticks queue up to queue_ticks_; process() waits while the queue is full.
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Tick> queue_;
  bool stopping_ = false;
  std::exception_ptr writer_error_;
};

}  // namespace perspecta::sinks
