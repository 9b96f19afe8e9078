// perspecta.Image <-> sensor_msgs/msg/Image (colour), plus FrameInfo for the index.
#include "perspecta/dds/codec.hpp"
#include "perspecta/dds/image_encoding.hpp"
#include "perspecta/dds/received_text.hpp"
#include "perspecta/dds/ros_time.hpp"
#include "perspecta/messages/image_message.hpp"
#include "perspecta_msgs.h"

namespace perspecta::dds {

namespace {

class ImageCodec final : public Codec {
 public:
  std::string_view perspecta_type() const override { return ImageMessage::kType; }
  const std::vector<Part>& parts() const override {
    static const std::vector<Part> p = {
        {"", "sensor_msgs/msg/Image", &sensor_msgs_msg_dds__Image__desc, true},
        {"/frame_info", "perspecta_msgs/msg/FrameInfo", &perspecta_msgs_msg_dds__FrameInfo__desc, false}};
    return p;
  }
  void encode(const Message& m, const EncodeOptions& o,
              const std::function<void(std::size_t, const void*)>& write) const override {
    const auto& im = static_cast<const ImageMessage&>(m);
    Arena arena;
    sensor_msgs_msg_dds__Image_ img{};
    img.header.frame_id = borrow(im.name);
    fill_color(img, im.image, o.color_encoding, arena);
    perspecta_msgs_msg_dds__FrameInfo_ fi{};
    fi.header = img.header;
    fi.index = im.index;
    fi.source = borrow(im.name);
    put_pose(fi.t_r_k, Eigen::Isometry3d::Identity());
    put_pose(fi.t_w_r, Eigen::Isometry3d::Identity());
    write(0, &img);
    write(1, &fi);
  }
  MessagePtr decode(const std::vector<const void*>& s, const std::string& topic) const override {
    return decode_with(s, topic, nullptr);
  }
  MessagePtr decode_owned(const std::vector<OwnedSample*>& s, const std::string& topic) const override {
    std::vector<const void*> raw(s.size(), nullptr);
    for (std::size_t k = 0; k < s.size(); ++k)
      if (s[k]) raw[k] = s[k]->get();
    return decode_with(raw, topic, s[0] ? &s[0]->pixels() : nullptr);
  }
  void prime(std::size_t part, OwnedSample& s, PixelSize last) const override {
    if (part == 0) prime_color(*static_cast<sensor_msgs_msg_dds__Image_*>(s.get()), s.pixels(), last);
  }
  bool unprime_if_cut_short(std::size_t part, OwnedSample& s) const override {
    return part == 0 && dds::unprime_if_cut_short(*static_cast<sensor_msgs_msg_dds__Image_*>(s.get()), s.pixels());
  }
  void reclaim(Message& m, std::vector<PixelBuffer>& into) const override {
    into[0].bytes = std::move(static_cast<ImageMessage&>(m).image.data);
  }
  PixelSize pixel_size(std::size_t part, const void* sample) const override {
    return part == 0 ? dds::pixel_size(*static_cast<const sensor_msgs_msg_dds__Image_*>(sample)) : PixelSize{};
  }
  MessagePtr decode_with(const std::vector<const void*>& s, const std::string& topic, PixelBuffer* pixels) const {
    const auto& img = *static_cast<const sensor_msgs_msg_dds__Image_*>(s[0]);
    auto out = std::make_shared<ImageMessage>();
    out->image = read_color(img, topic, pixels);
    out->name = received_text(img.header.frame_id);
    if (s[1]) out->index = static_cast<const perspecta_msgs_msg_dds__FrameInfo_*>(s[1])->index;
    return out;
  }
  std::int64_t stamp_ns(std::size_t part, const void* sample) const override {
    if (part == 0) return nanoseconds_of(static_cast<const sensor_msgs_msg_dds__Image_*>(sample)->header.stamp);
    return nanoseconds_of(static_cast<const perspecta_msgs_msg_dds__FrameInfo_*>(sample)->header.stamp);
  }
  std::int64_t index_of(const Message& m) const override { return static_cast<const ImageMessage&>(m).index; }
};

}  // namespace

const Codec& image_codec() {
  static const ImageCodec c;
  return c;
}

}  // namespace perspecta::dds
