#include "perspecta/dds/domain.hpp"

#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "perspecta/errors.hpp"

namespace perspecta::dds {

void check(dds_return_t rc, const std::string& what) {
  if (rc < 0) throw RuntimeFailure(what + ": " + dds_strretcode(rc));
}

std::string NetworkSettings::cyclone_xml() const {
  std::ostringstream x;
  x << "<CycloneDDS><Domain id=\"any\"><General>";
  if (!interface.empty()) x << "<Interfaces><NetworkInterface name=\"" << interface << "\"/></Interfaces>";
  x << "<AllowMulticast>" << (multicast ? "true" : "false") << "</AllowMulticast>"
    << "<MaxMessageSize>" << max_message_kb << "KiB</MaxMessageSize>"
    << "<FragmentSize>" << fragment_kb << "KiB</FragmentSize>"
    << "</General><Discovery>";
  if (!peers.empty()) {
    x << "<Peers>";
    for (const auto& p : peers) x << "<Peer address=\"" << p << "\"/>";
    x << "</Peers>";
  }
  // Without multicast, peers are found by probing the ports of participant indices.
  x << "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>50</MaxAutoParticipantIndex>"
    << "<LeaseDuration>" << lease_s << "s</LeaseDuration>"
    << "</Discovery><Internal>"
    << "<SocketReceiveBufferSize min=\"default\" max=\"" << socket_buffer_kb << "KiB\"/>"
    << "<SocketSendBufferSize min=\"default\" max=\"" << socket_buffer_kb / 4 << "KiB\"/>"
    << "<Watermarks><WhcHigh>" << socket_buffer_kb / 2 << "KiB</WhcHigh></Watermarks>"
    << "</Internal></Domain></CycloneDDS>";
  return x.str();
}

std::shared_ptr<Participant> Participant::get(const NetworkSettings& s, std::string* note) {
  static std::mutex m;
  static std::map<int, std::string> configured;   // domain id -> the XML it was created with
  std::lock_guard<std::mutex> lock(m);
  std::string xml;
  if (!s.config_file.empty()) {
    std::ifstream in(s.config_file);
    if (!in) throw InvalidInput("Cyclone DDS config file '" + s.config_file + "' cannot be read");
    std::stringstream ss;
    ss << in.rdbuf();
    xml = ss.str();
  } else {
    xml = s.cyclone_xml();
  }
  auto it = configured.find(s.domain_id);
  if (it == configured.end()) {
    const dds_entity_t d = dds_create_domain(dds_domainid_t(s.domain_id), xml.c_str());
    if (d < 0 && d != DDS_RETCODE_PRECONDITION_NOT_MET)
      throw InvalidInput("DDS domain " + std::to_string(s.domain_id) + ": Cyclone refused the configuration (" +
                         dds_strretcode(d) + "): " + xml);
    configured[s.domain_id] = xml;
  } else if (it->second != xml && note) {
    *note = "DDS domain " + std::to_string(s.domain_id) +
            " already runs in this process with another configuration; that one is used";
  }
  const dds_entity_t p = dds_create_participant(dds_domainid_t(s.domain_id), nullptr, nullptr);
  if (p < 0)
    throw RuntimeFailure("DDS domain " + std::to_string(s.domain_id) + ": cannot create a participant: " +
                         dds_strretcode(p));
  return std::shared_ptr<Participant>(new Participant(p));
}

Participant::~Participant() { dds_delete(participant_); }

}  // namespace perspecta::dds
