// Fuzz target: a ROS 2 bag's storage file as sensor.rosbag2 reads it: the first input byte
// chooses .mcap (even) or .db3 (odd; SQLite), the rest is the file. Every topic and message is
// read, the definitions the file carries are parsed (ros2msg schemas, message_definitions), and
// every message is decoded by the generic CDR decoder from its topic's type.
#include "fuzz_support.hpp"
#include "perspecta/cdr/builtin_definitions.hpp"
#include "perspecta/cdr/cdr_decoder.hpp"
#include "perspecta/rosbag2/storage.hpp"

namespace {

void read_bag(const std::filesystem::path& f) {
  namespace rosbag2 = perspecta::rosbag2;
  namespace cdr = perspecta::cdr;
  const auto storage = rosbag2::open_storage(f.string());
  cdr::MessageRegistry registry;
  storage->add_definitions(registry);
  while (const auto m = storage->next()) {
    const auto& topics = storage->topics();
    if (m->topic >= topics.size()) {
      std::fprintf(stderr, "finding: message of topic %zu, %zu topics known\n", m->topic, topics.size());
      std::abort();
    }
    const std::string& type = topics[m->topic].type;
    if (!registry.has(type) && !cdr::add_builtin_definition(registry, type)) continue;  // listed, skipped
    if (!registry.missing_types().empty()) continue;
    // A message that does not decode is the decoder's clean answer (std::runtime_error naming
    // the type, the field and the offset), not the file's end: go on with the next.
    perspecta::fuzz::expect_clean_as<std::runtime_error>(
        [&] { cdr::decode_cdr(registry, type, m->data.data(), m->data.size()); }, "CDR");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool mcap = data[0] % 2 == 0;
  const auto f = perspecta::fuzz::input_file(data + 1, size - 1, mcap ? "fuzz_0.mcap" : "fuzz_0.db3");
  // Documented errors: std::runtime_error (McapError among them) for a damaged file,
  // std::invalid_argument for a definition that does not parse; both name the file.
  perspecta::fuzz::expect_clean_as<std::runtime_error, std::invalid_argument>([&] { read_bag(f); }, f.string());
  return 0;
}
