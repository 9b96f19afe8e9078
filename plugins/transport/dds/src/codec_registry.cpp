// Every perspecta message type with a DDS mapping.
#include "perspecta/dds/codec.hpp"

namespace perspecta::dds {

const Codec& rgbd_frame_codec();
const Codec& image_codec();
const Codec& point_cloud_codec();
std::vector<const Codec*> perspecta_msgs_codecs();

namespace {

const std::vector<const Codec*>& all_codecs() {
  static const std::vector<const Codec*> all = [] {
    std::vector<const Codec*> v = {&rgbd_frame_codec(), &image_codec(), &point_cloud_codec()};
    for (const Codec* c : perspecta_msgs_codecs()) v.push_back(c);
    return v;
  }();
  return all;
}

}  // namespace

MessagePtr Codec::decode_owned(const std::vector<OwnedSample*>& samples, const std::string& topic) const {
  std::vector<const void*> raw(samples.size(), nullptr);
  for (std::size_t k = 0; k < samples.size(); ++k)
    if (samples[k]) raw[k] = samples[k]->get();
  return decode(raw, topic);
}

const Codec* find_codec(std::string_view type) {
  for (const Codec* c : all_codecs())
    if (c->perspecta_type() == type) return c;
  return nullptr;
}

std::vector<std::string> codec_types() {
  std::vector<std::string> out;
  for (const Codec* c : all_codecs()) out.emplace_back(c->perspecta_type());
  return out;
}

}  // namespace perspecta::dds
