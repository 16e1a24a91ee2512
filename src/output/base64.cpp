#include "output/base64.hpp"

#include <array>
#include <cstdint>
#include <cstring>

namespace wheelsoil {

namespace {

constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

// The two digits of every 12-bit group: a triple of bytes (24 bits) is two lookups.
constexpr std::array<std::array<char, 2>, 4096> kPairs = [] {
  std::array<std::array<char, 2>, 4096> pairs{};
  for (std::size_t v = 0; v < pairs.size(); ++v) pairs[v] = {kDigits[v >> 6], kDigits[v & 63]};
  return pairs;
}();

void put_pair(char* o, std::uint64_t twelve_bits) {
  std::memcpy(o, kPairs[twelve_bits].data(), 2);
}

// The four digits of the bytes p[0..2].
void encode_triple(const unsigned char* p, char* o) {
  const std::uint32_t v = std::uint32_t(p[0]) << 16 | std::uint32_t(p[1]) << 8 | p[2];
  put_pair(o, v >> 12);
  put_pair(o + 2, v & 4095);
}

// The 4 n digits of the 3 n bytes at p. Six bytes at a time (an 8-byte load, of which the first
// six are encoded) while the load stays inside the 3 n bytes, then triple by triple.
void encode_triples(const unsigned char* p, std::size_t n, char* o) {
  std::size_t k = 0;
  for (; k + 3 <= n; k += 2, p += 6, o += 8) {  // reads bytes 3 k .. 3 k + 7 < 3 n
    std::uint64_t w;
    std::memcpy(&w, p, 8);
    w = __builtin_bswap64(w);  // the bytes in reading order, most significant first
    put_pair(o, (w >> 52) & 4095);
    put_pair(o + 2, (w >> 40) & 4095);
    put_pair(o + 4, (w >> 28) & 4095);
    put_pair(o + 6, (w >> 16) & 4095);
  }
  for (; k < n; ++k, p += 3, o += 4) encode_triple(p, o);
}

// The last one or two bytes, with padding.
void encode_rest(const unsigned char* p, std::size_t n, char* o) {
  const std::uint32_t v = std::uint32_t(p[0]) << 16 | (n > 1 ? std::uint32_t(p[1]) << 8 : 0);
  o[0] = kDigits[v >> 18], o[1] = kDigits[(v >> 12) & 63];
  o[2] = n > 1 ? kDigits[(v >> 6) & 63] : '=';
  o[3] = '=';
}

}  // namespace

void append_base64(std::string& out, std::span<const unsigned char> head,
                   std::span<const unsigned char> tail) {
  const std::size_t n = head.size() + tail.size();
  const std::size_t start = out.size();
  out.resize(start + 4 * ((n + 2) / 3));
  char* o = out.data() + start;
  // The whole triples of head, then the triple across the seam, then those of tail.
  const std::size_t head_triples = head.size() / 3;
  encode_triples(head.data(), head_triples, o);
  o += 4 * head_triples;
  unsigned char seam[3];
  std::size_t in_seam = head.size() - 3 * head_triples;
  std::memcpy(seam, head.data() + 3 * head_triples, in_seam);
  std::size_t from_tail = 0;
  while (in_seam > 0 && in_seam < 3 && from_tail < tail.size()) seam[in_seam++] = tail[from_tail++];
  if (in_seam == 3) {
    encode_triple(seam, o);
    o += 4;
    in_seam = 0;
  }
  const std::span<const unsigned char> rest = tail.subspan(from_tail);
  const std::size_t tail_triples = rest.size() / 3;
  encode_triples(rest.data(), tail_triples, o);
  o += 4 * tail_triples;
  if (in_seam > 0) {
    encode_rest(seam, in_seam, o);  // head ran out inside its last triple and tail was empty
  } else if (const std::size_t left = rest.size() - 3 * tail_triples; left > 0) {
    encode_rest(rest.data() + 3 * tail_triples, left, o);
  }
}

}  // namespace wheelsoil
