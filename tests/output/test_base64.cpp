// Base64 of the binary VTK arrays (output/base64.hpp): the test vectors of RFC 4648 section 10,
// every split of a byte string into the two parts encoded as one (the block's byte count and its
// values), and long strings of every length modulo 6 (the encoder takes six bytes at a time)
// against the definition: each group of six bits, most significant first, is one digit.
#include <gtest/gtest.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "output/base64.hpp"

namespace wheelsoil {
namespace {

std::span<const unsigned char> bytes(const std::string& s) {
  return {reinterpret_cast<const unsigned char*>(s.data()), s.size()};
}

// The definition, bit by bit.
std::string base64_by_definition(const std::vector<unsigned char>& data) {
  static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  const std::size_t bits = 8 * data.size();
  for (std::size_t b = 0; b < bits; b += 6) {
    unsigned v = 0;
    for (std::size_t k = b; k < b + 6; ++k) {
      const unsigned bit = k < bits ? (data[k / 8] >> (7 - k % 8)) & 1u : 0u;
      v = v << 1 | bit;
    }
    out += digits[v];
  }
  while (out.size() % 4 != 0) out += '=';
  return out;
}

TEST(Base64, TestVectorsOfRfc4648) {
  const std::pair<std::string, std::string> vectors[] = {{"", ""},
                                                         {"f", "Zg=="},
                                                         {"fo", "Zm8="},
                                                         {"foo", "Zm9v"},
                                                         {"foob", "Zm9vYg=="},
                                                         {"fooba", "Zm9vYmE="},
                                                         {"foobar", "Zm9vYmFy"}};
  for (const auto& [text, encoded] : vectors) {
    std::string out = "prefix:";
    append_base64(out, bytes(text));
    EXPECT_EQ(out, "prefix:" + encoded) << '"' << text << '"';
  }
}

TEST(Base64, TwoPartsEncodeAsTheirConcatenation) {
  const std::string text = "a binary block: its byte count, then its values";
  for (std::size_t length = 0; length <= text.size(); ++length) {
    const std::string whole = text.substr(0, length);
    std::string expected;
    append_base64(expected, bytes(whole));
    for (std::size_t split = 0; split <= length; ++split) {
      std::string out;
      append_base64(out, bytes(whole).first(split), bytes(whole).subspan(split));
      EXPECT_EQ(out, expected) << "length " << length << ", split at " << split;
    }
  }
}

TEST(Base64, LongStringsAreTheDefinition) {
  std::uint64_t state = 88172645463325252ull;  // xorshift64: every byte value occurs
  for (std::size_t length = 1000; length < 1012; ++length) {
    std::vector<unsigned char> data(length);
    for (unsigned char& c : data) {
      state ^= state << 13, state ^= state >> 7, state ^= state << 17;
      c = static_cast<unsigned char>(state >> 56);
    }
    std::string out;
    append_base64(out, std::span<const unsigned char>(data).first(8),
                  std::span<const unsigned char>(data).subspan(8));
    EXPECT_EQ(out, base64_by_definition(data)) << "length " << length;
  }
}

}  // namespace
}  // namespace wheelsoil
