// Must NOT compile: emitting an Objects through an Out<Metrics> port (ctest checks that
// the compiler stops with the SDK's message; see tests/sdk/CMakeLists.txt).
#include "perspecta/messages.hpp"
#include "perspecta/node.hpp"

class Wrong : public perspecta::Node {
 public:
  static constexpr perspecta::Out<perspecta::Metrics> kOut{"out"};
  void setup(perspecta::Spec& s) override { s.output(kOut); }
  void process(perspecta::Context& c) override { c.emit(kOut, perspecta::Objects{}); }
};
