// Cyclone DDS inside this process alone, for the DDS decoders' fuzz target and its seeds: a
// participant on loopback with multicast off and no peers (nothing leaves the process), and
// per message type the serialised form a reader receives (the 4-byte CDR encapsulation header
// first) and the sertype Cyclone deserialises it with.
#pragma once

#include <cstdint>
#include <cstring>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>

#include "perspecta/dds/codec.hpp"
#include "perspecta/dds/domain.hpp"

namespace perspecta::fuzz {

class LocalDds {
 public:
  LocalDds() {
    // The bridges' own configuration (domain.hpp), on loopback without multicast or peers.
    dds::NetworkSettings n;
    n.domain_id = int(kDomain);
    n.interface = "lo";
    n.multicast = false;
    domain_ = dds_create_domain(kDomain, n.cyclone_xml().c_str());
    participant_ = dds_create_participant(kDomain, nullptr, nullptr);
    if (participant_ < 0) throw std::runtime_error(std::string("local DDS participant: ") + dds_strretcode(participant_));
  }

  // The serialised form of `sample` (a C sample of type `d`), as a local reader takes it.
  std::vector<std::uint8_t> serialise(const dds_topic_descriptor_t* d, const void* sample) {
    Endpoints& e = endpoints(d);
    if (dds_write(e.writer, sample) < 0) throw std::runtime_error(std::string("dds_write of ") + d->m_typename);
    ddsi_serdata* sd = nullptr;
    dds_sample_info_t info;
    if (dds_takecdr(e.reader, &sd, 1, &info, DDS_ANY_STATE) != 1 || !sd)
      throw std::runtime_error(std::string("dds_takecdr of ") + d->m_typename);
    if (!e.type) e.type = sd->type;   // the topic keeps it alive
    std::vector<std::uint8_t> bytes(ddsi_serdata_size(sd));
    ddsi_serdata_to_ser(sd, 0, bytes.size(), bytes.data());
    ddsi_serdata_unref(sd);
    return bytes;
  }

  // Cyclone's sertype for `d` (learnt from one zeroed sample written and taken back).
  const ddsi_sertype* sertype(const dds_topic_descriptor_t* d) {
    Endpoints& e = endpoints(d);
    if (!e.type) {
      void* zero = std::calloc(1, d->m_size);
      serialise(d, zero);
      std::free(zero);
    }
    return e.type;
  }

 private:
  static constexpr dds_domainid_t kDomain = 231;
  struct Endpoints {
    dds_entity_t topic = 0, writer = 0, reader = 0;
    const ddsi_sertype* type = nullptr;
  };

  Endpoints& endpoints(const dds_topic_descriptor_t* d) {
    auto it = endpoints_.find(d);
    if (it != endpoints_.end()) return it->second;
    Endpoints e;
    const std::string name = std::string("fuzz_") + std::to_string(endpoints_.size());
    e.topic = dds_create_topic(participant_, d, name.c_str(), nullptr, nullptr);
    dds_qos_t* q = dds_create_qos();
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
    e.writer = dds_create_writer(participant_, e.topic, q, nullptr);
    e.reader = dds_create_reader(participant_, e.topic, q, nullptr);
    dds_delete_qos(q);
    if (e.topic < 0 || e.writer < 0 || e.reader < 0)
      throw std::runtime_error(std::string("local DDS endpoints for ") + d->m_typename);
    return endpoints_.emplace(d, e).first->second;
  }

  dds_entity_t domain_ = 0, participant_ = 0;
  std::map<const dds_topic_descriptor_t*, Endpoints> endpoints_;
};

// The dds_sample target's input (fuzz/targets/dds_sample.cpp): a byte choosing the type among
// dds::codec_types(), then per part a 4-byte little-endian length and that many bytes of CDR
// (0: the part left out). Each part is checked and deserialised by Cyclone as a reader's take
// does; when Cyclone accepted every part given and every required part is there, `decode` is
// called with the codec and one sample per part (nullptr where left out), as dds.subscribe
// calls the codec. Returns whether it was called.
template <class F>
bool with_samples(LocalDds& local, const std::uint8_t* data, std::size_t size, F&& decode) {
  static const std::vector<std::string> types = dds::codec_types();
  if (size == 0 || types.empty()) return false;
  const dds::Codec& codec = *dds::find_codec(types[data[0] % types.size()]);
  const std::vector<dds::Part>& parts = codec.parts();
  std::vector<void*> samples(parts.size(), nullptr);
  std::size_t at = 1;
  bool taken = true;   // every part Cyclone was given, it accepted
  for (std::size_t k = 0; k < parts.size() && taken && at + 4 <= size; ++k) {
    std::uint32_t n;
    std::memcpy(&n, data + at, 4);
    at += 4;
    if (n == 0) continue;
    if (n > size - at) {
      taken = false;
      break;
    }
    const dds_topic_descriptor_t* d = parts[k].descriptor;
    ddsrt_iovec_t iov;
    iov.iov_base = const_cast<std::uint8_t*>(data + at);
    iov.iov_len = n;
    at += n;
    ddsi_serdata* sd = ddsi_serdata_from_ser_iov(local.sertype(d), SDK_DATA, 1, &iov, n);
    if (!sd) {
      taken = false;   // refused by Cyclone's own checks (normalisation): a reader never takes it
      break;
    }
    samples[k] = std::calloc(1, d->m_size);
    taken = ddsi_serdata_to_sample(sd, samples[k], nullptr, nullptr);
    ddsi_serdata_unref(sd);
  }
  // The reader hands a codec every required part (it waits for them): only such sets are decoded.
  for (std::size_t k = 0; k < parts.size(); ++k) taken = taken && (samples[k] || !parts[k].required);
  struct Release {
    const std::vector<dds::Part>& parts;
    std::vector<void*>& samples;
    ~Release() {
      for (std::size_t k = 0; k < parts.size(); ++k)
        if (samples[k]) dds_sample_free(samples[k], parts[k].descriptor, DDS_FREE_ALL);
    }
  } release{parts, samples};
  if (taken) decode(codec, std::vector<const void*>(samples.begin(), samples.end()));
  return taken;
}

}  // namespace perspecta::fuzz
