// Tests of DDS run in a network namespace of their own (loopback only, no other traffic),
// created by the test process itself: ctest runs each case in its own process.
#pragma once

#include <net/if.h>
#include <sched.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

namespace perspecta::dds::testing {

// Moves this process into a new network namespace with `lo` up. Returns "" or why not.
inline std::string enter_private_network() {
  static std::string result = [] {
    // Already inside a namespace made for it (e.g. `unshare -n` with a packet capture on its lo).
    if (const char* e = std::getenv("PERSPECTA_DDS_NETNS_READY"); e && std::string(e) == "1") return std::string();
    if (::unshare(CLONE_NEWNET) != 0)
      return std::string("cannot create a network namespace (unshare(CLONE_NEWNET): ") + std::strerror(errno) +
             "; needs root or CAP_SYS_ADMIN)";
    const int s = ::socket(AF_INET, SOCK_DGRAM, 0);
    ifreq ifr{};
    std::strncpy(ifr.ifr_name, "lo", IFNAMSIZ - 1);
    if (s < 0 || ::ioctl(s, SIOCGIFFLAGS, &ifr) != 0) return std::string("cannot read the flags of lo");
    ifr.ifr_flags |= IFF_UP;
    const bool ok = ::ioctl(s, SIOCSIFFLAGS, &ifr) == 0;
    ::close(s);
    return ok ? std::string() : std::string("cannot bring lo up in the new namespace");
  }();
  return result;
}

}  // namespace perspecta::dds::testing

// Skips the test (with the reason) where no namespace can be made.
#define PERSPECTA_REQUIRE_PRIVATE_NETWORK()                                             \
  do {                                                                                  \
    const std::string why_ = ::perspecta::dds::testing::enter_private_network();        \
    if (!why_.empty()) GTEST_SKIP() << "DDS test skipped: " << why_;                    \
  } while (0)
