// How one perspecta message type travels: the DDS topics ("parts") it becomes and the
// conversion in both directions. A frame is four ROS 2 messages plus perspecta's extras.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <dds/dds.h>

#include "perspecta/dds/owned_sample.hpp"
#include "perspecta/message.hpp"

namespace perspecta::dds {

struct Part {
  std::string suffix;                          // appended to the node's topic ("" = the topic itself)
  std::string ros_type;                        // e.g. "sensor_msgs/msg/Image"
  const dds_topic_descriptor_t* descriptor;    // idlc's
  bool required = true;                        // false: used when a publisher sends it (perspecta's
                                               // extras, TF), else the message is made without it
};

struct EncodeOptions {
  std::string color_encoding = "bgr8";   // or rgb8
  std::string depth_encoding = "32FC1";  // metres, exact; or 16UC1 (millimetres, rounded)
};

class Codec {
 public:
  virtual ~Codec() = default;
  virtual std::string_view perspecta_type() const = 0;
  virtual const std::vector<Part>& parts() const = 0;
  // Fills one C sample per part, borrowing the message's buffers (an image is not
  // copied before serialisation), and hands each to `write(part index, sample)`.
  virtual void encode(const Message& m, const EncodeOptions& o,
                      const std::function<void(std::size_t, const void*)>& write) const = 0;
  // The message from one sample per part (nullptr where an optional part is absent).
  // Throws InvalidInput naming `topic` for a malformed sample.
  virtual MessagePtr decode(const std::vector<const void*>& samples, const std::string& topic) const = 0;
  // The same from the reader's own samples (nullptr where absent); codecs with images override it
  // to take over pixels deserialised into the samples' PixelBuffers instead of copying them.
  virtual MessagePtr decode_owned(const std::vector<OwnedSample*>& samples, const std::string& topic) const;
  // Before a take: points part `part`'s pixel sequence in `s` at `s.pixels()`, sized like `last`
  // (the part's previous sample), so that Cyclone deserialises into it. No-op for parts without
  // pixels and before the first sample.
  virtual void prime(std::size_t part, OwnedSample& s, PixelSize last) const {}
  // Gives the pixel storage of a message this codec decoded back (its images' vectors, moved
  // into `into[part]`, which has one entry per part), for the next samples of those parts to be
  // deserialised into. Called only when the reader holds the message's last reference. No-op
  // for types without images.
  virtual void reclaim(Message& m, std::vector<PixelBuffer>& into) const {}
  // After a take into primed storage: true when part `part`'s pixels did not fit (a larger image
  // than the last), with the sample detached from the storage so that deserialising it again
  // reads them whole (image_encoding.hpp, unprime_if_cut_short). False for parts without pixels.
  virtual bool unprime_if_cut_short(std::size_t part, OwnedSample& s) const { return false; }
  // The pixel data size of a taken sample of part `part` (the next prime's size); 0 without pixels.
  virtual PixelSize pixel_size(std::size_t part, const void* sample) const { return {}; }
  // Header stamp of a part's sample in nanoseconds (time matching of ROS 2 peers' parts).
  virtual std::int64_t stamp_ns(std::size_t part, const void* sample) const { return 0; }
  // The message's frame / tick index (gap counting), -1 if it has none.
  virtual std::int64_t index_of(const Message& m) const = 0;
};

// nullptr if the type has no DDS mapping.
const Codec* find_codec(std::string_view perspecta_type);
std::vector<std::string> codec_types();

}  // namespace perspecta::dds
