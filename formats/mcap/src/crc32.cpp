#include "perspecta/mcap/crc32.hpp"

#include <zlib.h>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define PERSPECTA_CRC32_CLMUL 1
#endif

namespace perspecta::mcap {

namespace {

// zlib's crc32_z computes the same CRC-32 (it takes and returns the finished value, so the
// running state is its complement); its braided implementation is several times faster than
// a table-driven loop.
std::uint32_t crc32_zlib(std::uint32_t state, const std::uint8_t* p, std::size_t size) {
  return static_cast<std::uint32_t>(crc32_z(state ^ 0xFFFFFFFFu, p, size)) ^ 0xFFFFFFFFu;
}

#ifdef PERSPECTA_CRC32_CLMUL
// CRC-32 by folding with carry-less multiplication: V. Gopal, E. Ozturk, J. Guilford et al.,
// "Fast CRC Computation for Generic Polynomials Using PCLMULQDQ Instruction" (Intel, 2009).
// Four 128-bit lanes are folded 64 bytes ahead (x^(512±64) mod P, k1 / k2), folded into one
// lane (x^(128±64) mod P, k3 / k4), reduced to 64 bits (k5) and by Barrett reduction to 32
// (P(x) and u = floor(x^64 / P(x))), all in the bit-reflected domain of the polynomial
// 0xEDB88320 (the constants of the paper's appendix for the reflected CRC-32, as zlib's and
// Linux's folding implementations use them). `size` >= 64 and a multiple of 16; takes and
// returns the running state.
#define PERSPECTA_CLMUL_TARGET __attribute__((target("pclmul,sse4.1")))
PERSPECTA_CLMUL_TARGET inline __m128i load(const std::uint8_t* p) {
  return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
}
// fold(x, k) = x.lo * k.lo ^ x.hi * k.hi: x moved 128 (or 512) bits on, modulo P.
PERSPECTA_CLMUL_TARGET inline __m128i fold(__m128i x, __m128i k) {
  return _mm_xor_si128(_mm_clmulepi64_si128(x, k, 0x00), _mm_clmulepi64_si128(x, k, 0x11));
}
PERSPECTA_CLMUL_TARGET std::uint32_t crc32_clmul(std::uint32_t state, const std::uint8_t* buf, std::size_t size) {
  const __m128i k1k2 = _mm_set_epi64x(0x01c6e41596, 0x0154442bd4);
  const __m128i k3k4 = _mm_set_epi64x(0x00ccaa009e, 0x01751997d0);
  const __m128i k5k0 = _mm_set_epi64x(0, 0x0163cd6124);
  const __m128i poly = _mm_set_epi64x(0x01f7011641, 0x01db710641);
  __m128i x1 = _mm_xor_si128(load(buf), _mm_cvtsi32_si128(static_cast<int>(state)));
  __m128i x2 = load(buf + 16), x3 = load(buf + 32), x4 = load(buf + 48);
  buf += 64;
  size -= 64;
  for (; size >= 64; buf += 64, size -= 64) {
    x1 = _mm_xor_si128(fold(x1, k1k2), load(buf));
    x2 = _mm_xor_si128(fold(x2, k1k2), load(buf + 16));
    x3 = _mm_xor_si128(fold(x3, k1k2), load(buf + 32));
    x4 = _mm_xor_si128(fold(x4, k1k2), load(buf + 48));
  }
  x1 = _mm_xor_si128(fold(x1, k3k4), x2);
  x1 = _mm_xor_si128(fold(x1, k3k4), x3);
  x1 = _mm_xor_si128(fold(x1, k3k4), x4);
  for (; size >= 16; buf += 16, size -= 16) x1 = _mm_xor_si128(fold(x1, k3k4), load(buf));
  // 128 -> 64 bits.
  const __m128i mask32 = _mm_setr_epi32(~0, 0, ~0, 0);
  x1 = _mm_xor_si128(_mm_srli_si128(x1, 8), _mm_clmulepi64_si128(x1, k3k4, 0x10));
  x1 = _mm_xor_si128(_mm_clmulepi64_si128(_mm_and_si128(x1, mask32), k5k0, 0x00), _mm_srli_si128(x1, 4));
  // Barrett reduction to 32 bits.
  __m128i t = _mm_clmulepi64_si128(_mm_and_si128(x1, mask32), poly, 0x10);
  t = _mm_clmulepi64_si128(_mm_and_si128(t, mask32), poly, 0x00);
  return static_cast<std::uint32_t>(_mm_extract_epi32(_mm_xor_si128(x1, t), 1));
}

bool has_clmul() {
  static const bool yes = __builtin_cpu_supports("pclmul") && __builtin_cpu_supports("sse4.1");
  return yes;
}
#endif

}  // namespace

// The sink checksums every byte it records (chunk and data CRCs): with PCLMULQDQ the bulk is
// folded, the last bytes (under 16) go through zlib.
std::uint32_t crc32_update(std::uint32_t state, const void* data, std::size_t size) {
  const auto* p = static_cast<const std::uint8_t*>(data);
#ifdef PERSPECTA_CRC32_CLMUL
  if (size >= 64 && has_clmul()) {
    const std::size_t bulk = size & ~std::size_t(15);
    state = crc32_clmul(state, p, bulk);
    p += bulk;
    size -= bulk;
  }
#endif
  return size > 0 ? crc32_zlib(state, p, size) : state;
}

}  // namespace perspecta::mcap
