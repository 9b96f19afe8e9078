// Seeds of the dds_sample fuzz target (fuzz/targets/dds_sample.cpp): every perspecta type with a
// DDS mapping, encoded by its codec as dds.publish sends it and serialised by Cyclone as a reader
// receives it, one file per message and encoding, in the target's input layout (a byte choosing
// the type, then per part a 4-byte little-endian length and the CDR; 0 for a part left out).
//   fuzz_dds_sample_seeds <folder>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "dds_local.hpp"
#include "perspecta/dds/codec.hpp"
#include "test_messages.hpp"

int main(int argc, char** argv) {
  namespace dds = perspecta::dds;
  namespace fs = std::filesystem;
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_dds_sample_seeds <folder>\n");
    return 2;
  }
  const fs::path dir = argv[1];
  fs::create_directories(dir);
  perspecta::fuzz::LocalDds local;
  const std::vector<std::string> types = dds::codec_types();
  std::vector<std::pair<perspecta::MessagePtr, dds::EncodeOptions>> messages;
  // Small frames (a seed is at most 256 KB), in both encodings of each image kind.
  for (int i = 0; i < 2; ++i) {
    dds::EncodeOptions ros;
    ros.color_encoding = "rgb8";
    ros.depth_encoding = "16UC1";
    messages.push_back({dds::testing::test_frame(i, 16, 12), i == 0 ? dds::EncodeOptions{} : ros});
  }
  messages.push_back({dds::testing::test_perception(), {}});
  for (const auto& m : dds::testing::every_other_mapped_message()) messages.push_back({m, {}});
  int written = 0;
  for (const auto& [m, options] : messages) {
    const auto at = std::find(types.begin(), types.end(), std::string(m->type_name()));
    if (at == types.end()) continue;   // a type the test messages have but no codec maps
    const dds::Codec& codec = *dds::find_codec(*at);
    std::vector<std::vector<std::uint8_t>> parts(codec.parts().size());
    codec.encode(*m, options, [&](std::size_t k, const void* sample) {
      parts[k] = local.serialise(codec.parts()[k].descriptor, sample);
    });
    std::vector<std::uint8_t> input = {std::uint8_t(at - types.begin())};
    for (const auto& p : parts) {
      const std::uint32_t n = std::uint32_t(p.size());
      for (int b = 0; b < 4; ++b) input.push_back(std::uint8_t(n >> (8 * b)));
      input.insert(input.end(), p.begin(), p.end());
    }
    // A seed must reach the codec and come back as the message (16UC1 depth is rounded to the
    // millimetre: its frame is compared by type), or the target would fuzz only Cyclone's checks.
    perspecta::MessagePtr back;
    perspecta::fuzz::with_samples(local, input.data(), input.size(),
                                  [&](const dds::Codec& c, const std::vector<const void*>& s) { back = c.decode(s, "/seed"); });
    const bool exact = options.depth_encoding == "32FC1";
    if (!back || back->type_name() != m->type_name() || (exact && back->content_hash() != m->content_hash())) {
      std::fprintf(stderr, "fuzz_dds_sample_seeds: the seed of %s does not decode back to the message\n", m->type_name().data());
      return 1;
    }
    const fs::path f = dir / (std::string(m->type_name()) + "_" + std::to_string(written++) + ".bin");
    std::ofstream(f, std::ios::binary).write(reinterpret_cast<const char*>(input.data()), std::streamsize(input.size()));
  }
  std::printf("fuzz_dds_sample_seeds: %d seeds in %s\n", written, dir.string().c_str());
  return written > 0 ? 0 : 1;
}
