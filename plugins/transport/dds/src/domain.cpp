#include "perspecta/dds/domain.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "perspecta/errors.hpp"
#include "perspecta/heap.hpp"

namespace perspecta::dds {

void check(dds_return_t rc, const std::string& what) {
  if (rc < 0) throw RuntimeFailure(what + ": " + dds_strretcode(rc));
}

long NetworkSettings::spdp_interval_ms() const { return std::max(10L, std::lround(lease_s * 250.0)); }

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
    // Cyclone re-announces a participant at 80% of its lease (0.8 s of a 1 s lease): one
    // announcement delayed 0.2 s on a loaded machine and the peers forget this process, and a
    // volatile sample written meanwhile is lost (a Fast DDS peer dropped the test's reader in
    // CI, 2026-12-22). Four announcements a lease leave room for three to be late or lost.
    << "<SPDPInterval>" << spdp_interval_ms() << "ms</SPDPInterval>"
    << "</Discovery><Internal>"
    << "<SocketReceiveBufferSize min=\"default\" max=\"" << socket_buffer_kb << "KiB\"/>"
    << "<SocketSendBufferSize min=\"default\" max=\"" << socket_buffer_kb / 4 << "KiB\"/>"
    // A reliable writer blocks (waits for an ACK round trip) when it holds more unacknowledged
    // bytes than its high watermark. Cyclone's adaptive watermark starts at WhcHighInit (30 kB by
    // default) and grows only after a write blocked, so at 30 Hz about half the writes of a
    // 1.2 MB depth image waited for the previous one's ACK (bench_dds_latency, 2026-12-22: 45 of
    // 90). It starts here at a quarter of the receive buffer (2 MiB: one unacknowledged image
    // never blocks the next) and stays adaptive up to half of it: Cyclone lowers it again when a
    // reader asks for retransmits, the flow control that keeps the image writers from overrunning
    // the reader's socket: fixed (not adaptive) at 4 or 2 MiB, 0.6-29 MB were retransmitted at
    // 30 Hz in 6 of 13 runs on the loaded machine, adaptive from 2 MiB none in 7
    // (docs/benchmarks/transport.md).
    << "<Watermarks><WhcHigh>" << socket_buffer_kb / 2 << "KiB</WhcHigh><WhcHighInit>" << socket_buffer_kb / 4
    << "KiB</WhcHighInit></Watermarks>"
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
  static bool heap_set = false;
  if (!heap_set) {
    heap_set = true;
    const std::string what = keep_freed_memory(s.heap_keep_mb);
    if (note) *note = what;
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
