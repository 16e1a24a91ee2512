#pragma once
// Reading the binary data arrays of a .vtu file in tests (output/vtu_writer.hpp): each array is
// base64 of its UInt64 byte count followed by its little-endian values.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace wheelsoil::testing {

// Base64 (RFC 4648) decoding; whitespace and padding are skipped.
inline std::vector<unsigned char> from_base64(const std::string& text) {
  const std::string digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<unsigned char> out;
  std::uint32_t bits = 0;
  int count = 0;
  for (char c : text) {
    const std::size_t v = digits.find(c);
    if (v == std::string::npos) continue;
    bits = bits << 6 | std::uint32_t(v), count += 6;
    if (count >= 8) count -= 8, out.push_back(static_cast<unsigned char>(bits >> count));
  }
  return out;
}

// The doubles of one binary Float64 block (the text between a DataArray's tags).
inline std::vector<double> binary_float64_values(const std::string& block) {
  const std::vector<unsigned char> bytes = from_base64(block);
  std::uint64_t count = 0;
  if (bytes.size() < sizeof count) return {};
  std::memcpy(&count, bytes.data(), sizeof count);
  EXPECT_EQ(count + sizeof count, bytes.size()) << "byte count of the block";
  std::vector<double> values(std::size_t(count) / sizeof(double));
  std::memcpy(values.data(), bytes.data() + sizeof count, values.size() * sizeof(double));
  return values;
}

}  // namespace wheelsoil::testing
