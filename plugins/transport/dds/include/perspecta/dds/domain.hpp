// One Cyclone DDS domain and participant per process and domain id, configured for
// large messages (640x480 RGB-D at 30 Hz) and for networks without multicast.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <dds/dds.h>

namespace perspecta::dds {

struct NetworkSettings {
  int domain_id = 0;
  std::string interface;            // e.g. "lo"; empty = Cyclone's choice
  bool multicast = true;            // off: discovery only through `peers`
  std::vector<std::string> peers;   // unicast discovery addresses, e.g. 127.0.0.1
  int socket_buffer_kb = 8192;      // receive buffer: a 1.5 MB frame must fit several times
  int max_message_kb = 62;          // UDP payload per RTPS message (loopback MTU is 64 KiB)
  int fragment_kb = 60;             // DATA_FRAG size within it
  double lease_s = 2.0;             // participant lease: a killed process is forgotten after this
  std::string config_file;          // a Cyclone XML file of the user's instead of all the above
  // Process-wide, applied once with the first participant (glibc only): malloc keeps up to this
  // much freed memory (M_TRIM_THRESHOLD) and serves blocks below 32 MiB from its heap instead of
  // mmap (M_MMAP_THRESHOLD). With glibc's defaults the 1-2 MB samples of a frame (Cyclone's
  // serialised data on both sides, the pixels) were mapped and unmapped, or the heap trimmed,
  // for every frame: fresh pages faulted in and zeroed each time. 0 asks for nothing (glibc's
  // defaults, unless the process asked for more already: perspecta run keeps 512 MiB for its
  // nodes' buffers; perspecta/heap.hpp never lowers the setting).
  int heap_keep_mb = 256;

  // The Cyclone XML these settings stand for (what `domain()` passes to dds_create_domain).
  std::string cyclone_xml() const;
  // How often this participant announces itself (SPDP): a quarter of the lease, at least 10 ms.
  long spdp_interval_ms() const;
};

// A participant on the settings' domain. The first call in a process creates the domain
// with the generated configuration; later calls with other settings get the first
// configuration (Cyclone allows one per domain and process) and `note` says so.
class Participant {
 public:
  static std::shared_ptr<Participant> get(const NetworkSettings& s, std::string* note);
  ~Participant();
  dds_entity_t handle() const { return participant_; }

 private:
  explicit Participant(dds_entity_t p) : participant_(p) {}
  dds_entity_t participant_;
};

// "topic 'x': <dds_strretcode>" when rc < 0.
void check(dds_return_t rc, const std::string& what);

}  // namespace perspecta::dds
