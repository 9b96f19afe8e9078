// A ROS 2-style peer on another DDS implementation (eProsima Fast DDS 2.9 + Fast CDR, as
// ROS 2's default middleware): subscribes to sensor_msgs/msg/Image on rt/<in>, prints the
// image's FNV-1a hash, and publishes the same pixels back on rt/<out> with its own header.
// The type support is written by hand from the ROS 2 message definition (no fastddsgen).
//
//   fastdds_image_peer <in topic> <out topic> <timeout s>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

// In the sanitizer build (scripts/test --sanitize) this program's operator delete is ASan's, and
// Debian's libfastrtps 2.9 (not instrumented, not ours) deletes its StatisticsReaderImpl (64
// bytes) through a 56-byte RTPSReader when the participant's entities are deleted: ASan's
// new-delete-type-mismatch, inside Fast DDS. That one check is off for this peer only (every
// other ASan check stays on, and nothing of perspecta runs in this process).
#if defined(__SANITIZE_ADDRESS__)
extern "C" const char* __asan_default_options() { return "new_delete_type_mismatch=0"; }
#endif

using namespace eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::SerializedPayload_t;

// sensor_msgs/msg/Image (ROS 2): std_msgs/Header header, uint32 height, uint32 width,
// string encoding, uint8 is_bigendian, uint32 step, uint8[] data.
struct Image {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
  std::string frame_id, encoding;
  std::uint32_t height = 0, width = 0, step = 0;
  std::uint8_t is_bigendian = 0;
  std::vector<std::uint8_t> data;
};

class ImageType : public TopicDataType {
 public:
  ImageType() {
    setName("sensor_msgs::msg::dds_::Image_");
    m_typeSize = 4 + 16 * 1024 * 1024;   // encapsulation + the largest image this peer accepts
    m_isGetKeyDefined = false;
  }
  bool serialize(void* data, SerializedPayload_t* payload) override {
    const auto* img = static_cast<const Image*>(data);
    eprosima::fastcdr::FastBuffer fb(reinterpret_cast<char*>(payload->data), payload->max_size);
    eprosima::fastcdr::Cdr ser(fb, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
    payload->encapsulation = ser.endianness() == eprosima::fastcdr::Cdr::BIG_ENDIANNESS ? CDR_BE : CDR_LE;
    try {
      ser.serialize_encapsulation();
      ser << img->sec << img->nanosec << img->frame_id << img->height << img->width << img->encoding
          << img->is_bigendian << img->step << img->data;
    } catch (const std::exception&) {
      return false;
    }
    payload->length = std::uint32_t(ser.getSerializedDataLength());
    return true;
  }
  bool deserialize(SerializedPayload_t* payload, void* data) override {
    auto* img = static_cast<Image*>(data);
    eprosima::fastcdr::FastBuffer fb(reinterpret_cast<char*>(payload->data), payload->length);
    eprosima::fastcdr::Cdr deser(fb, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
    try {
      deser.read_encapsulation();
      payload->encapsulation = deser.endianness() == eprosima::fastcdr::Cdr::BIG_ENDIANNESS ? CDR_BE : CDR_LE;
      deser >> img->sec >> img->nanosec >> img->frame_id >> img->height >> img->width >> img->encoding >>
          img->is_bigendian >> img->step >> img->data;
    } catch (const std::exception&) {
      return false;
    }
    return true;
  }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] {
      const auto* img = static_cast<const Image*>(data);
      return std::uint32_t(4 + 8 + 4 + img->frame_id.size() + 1 + 8 + 4 + 8 + img->encoding.size() + 1 + 4 + 8 + 4 +
                           img->data.size() + 16);
    };
  }
  void* createData() override { return new Image(); }
  void deleteData(void* data) override { delete static_cast<Image*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

std::uint64_t fnv1a(const std::vector<std::uint8_t>& d) {
  std::uint64_t h = 14695981039346656037ULL;
  for (std::uint8_t b : d) {
    h ^= b;
    h *= 1099511628211ULL;
  }
  return h;
}

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: fastdds_image_peer <in topic> <out topic> <timeout s>\n";
    return 2;
  }
  const std::string in_topic = std::string("rt") + argv[1], out_topic = std::string("rt") + argv[2];
  const double timeout_s = std::stod(argv[3]);

  // Loopback only, no multicast: discovery through the peer 127.0.0.1 (Cyclone does the same).
  DomainParticipantQos pq;
  pq.name("fastdds_image_peer");
  pq.transport().use_builtin_transports = false;
  pq.transport().user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
  // Cyclone's participant index is not known in advance: look at the ports of the first 20.
  pq.wire_protocol().builtin.initialPeersList.clear();
  eprosima::fastrtps::rtps::Locator_t peer;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(peer, 127, 0, 0, 1);
  for (std::uint32_t id = 0; id < 20; ++id) {
    eprosima::fastrtps::rtps::Locator_t l = peer;
    l.port = 7400 + 10 + 2 * id;   // RTPS: PB + d0 + 2 * participant id (metatraffic unicast, domain 0)
    pq.wire_protocol().builtin.initialPeersList.push_back(l);
  }
  pq.wire_protocol().builtin.discovery_config.leaseDuration = {5, 0};
  pq.wire_protocol().builtin.discovery_config.leaseDuration_announcementperiod = {1, 0};
  DomainParticipant* participant = DomainParticipantFactory::get_instance()->create_participant(0, pq);
  if (!participant) {
    std::cerr << "fastdds_image_peer: cannot create a participant\n";
    return 1;
  }
  TypeSupport type(new ImageType());
  type.register_type(participant);
  Topic* tin = participant->create_topic(in_topic, type.get_type_name(), TOPIC_QOS_DEFAULT);
  Topic* tout = participant->create_topic(out_topic, type.get_type_name(), TOPIC_QOS_DEFAULT);
  Subscriber* sub = participant->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
  Publisher* pub = participant->create_publisher(PUBLISHER_QOS_DEFAULT);
  DataReaderQos rq = DATAREADER_QOS_DEFAULT;
  rq.reliability().kind = RELIABLE_RELIABILITY_QOS;
  DataReader* reader = sub->create_datareader(tin, rq);
  DataWriterQos wq = DATAWRITER_QOS_DEFAULT;
  wq.reliability().kind = RELIABLE_RELIABILITY_QOS;
  DataWriter* writer = pub->create_datawriter(tout, wq);
  if (!reader || !writer) {
    std::cerr << "fastdds_image_peer: cannot create the reader or the writer\n";
    return 1;
  }
  std::cout << "{\"event\":\"ready\"}" << std::endl;

  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  Image img;
  SampleInfo info;
  bool got = false;
  while (!got && std::chrono::steady_clock::now() < deadline) {
    if (reader->take_next_sample(&img, &info) == ReturnCode_t::RETCODE_OK && info.valid_data) got = true;
    else std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!got) {
    std::cout << "{\"event\":\"error\",\"message\":\"no image on " << in_topic << "\"}" << std::endl;
    return 1;
  }
  std::printf("{\"event\":\"received\",\"width\":%u,\"height\":%u,\"encoding\":\"%s\",\"step\":%u,\"bytes\":%zu,"
              "\"hash\":\"%016llx\",\"frame_id\":\"%s\"}\n",
              img.width, img.height, img.encoding.c_str(), img.step, img.data.size(),
              static_cast<unsigned long long>(fnv1a(img.data)), img.frame_id.c_str());
  std::fflush(stdout);

  // Publish the pixels back once perspecta's reader is there, and again whenever it is matched
  // anew: a participant this peer forgot (its lease ran out on a loaded machine) and found again
  // has a new reader here, and a volatile sample written to the forgotten one is gone. Done when
  // a write was acknowledged with the same reader still matched (an acknowledgement also
  // "arrives" when the reader was dropped).
  img.frame_id = "fastdds_echo";
  img.sec = 42;
  img.nanosec = 7;
  std::int32_t written_for = -1;   // total_count of the matching the last write went to
  bool delivered = false;
  while (!delivered && std::chrono::steady_clock::now() < deadline) {
    PublicationMatchedStatus st;
    writer->get_publication_matched_status(st);
    if (st.current_count > 0 && st.total_count != written_for) {
      if (written_for >= 0) std::cout << "{\"event\":\"rematched\",\"total\":" << st.total_count << "}" << std::endl;
      writer->write(&img);
      const bool acked = writer->wait_for_acknowledgments({5, 0}) == ReturnCode_t::RETCODE_OK;
      written_for = st.total_count;
      writer->get_publication_matched_status(st);
      delivered = acked && st.current_count > 0 && st.total_count == written_for;
      std::cout << "{\"event\":\"published\",\"acknowledged\":" << (delivered ? "true" : "false") << "}" << std::endl;
      continue;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (!delivered) {
    std::cout << "{\"event\":\"error\",\"message\":\"the echo on " << out_topic << " was not acknowledged\"}" << std::endl;
    return 1;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  participant->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(participant);
  return 0;
}
