// Fuzz target: the samples of one message as dds.subscribe receives them. The first input byte
// chooses the perspecta type among those with a DDS mapping (codec_types()); then, for each of
// its parts (e.g. colour, depth, camera info, TF and frame info of an RgbdFrame), a 4-byte
// little-endian length and that many bytes of CDR as on the wire (encapsulation header first),
// length 0 for a part left out. Cyclone checks and deserialises each part (what it refuses, a
// reader never takes); the codec's decode must answer what Cyclone accepts with the message or
// an InvalidInput naming the topic: never a crash, a read past a sequence or a corrupt-length
// allocation. Seeds: fuzz_dds_sample_seeds (every mapped type, real encodings).
#include "dds_local.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static perspecta::fuzz::LocalDds local;
  perspecta::fuzz::with_samples(local, data, size, [](const perspecta::dds::Codec& codec, const std::vector<const void*>& s) {
    perspecta::fuzz::expect_clean([&] { codec.decode(s, "/fuzz/topic"); }, "/fuzz/topic");
  });
  return 0;
}
