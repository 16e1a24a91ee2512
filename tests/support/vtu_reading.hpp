#pragma once
// Reading the data arrays of a .vtu file in tests (output/vtu_writer.hpp):
//  - binary: each array is base64 of its UInt64 byte count followed by its little-endian values;
//  - raw: each array's DataArray element gives the offset of its block in <AppendedData
//    encoding="raw">, counted from the byte after the "_" mark; the block is the UInt64 byte count
//    followed by the little-endian values.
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

// The values of a block: its UInt64 byte count, then the values; `size`: the bytes that the block
// may take (its count must fit). Empty if it does not.
inline std::vector<unsigned char> block_values(const unsigned char* block, std::size_t size) {
  std::uint64_t count = 0;
  if (size < sizeof count) return {};
  std::memcpy(&count, block, sizeof count);
  EXPECT_LE(count + sizeof count, size) << "byte count of the block";
  if (count + sizeof count > size) return {};
  return {block + sizeof count, block + sizeof count + count};
}

inline std::vector<double> as_doubles(const std::vector<unsigned char>& bytes) {
  std::vector<double> values(bytes.size() / sizeof(double));
  std::memcpy(values.data(), bytes.data(), values.size() * sizeof(double));
  return values;
}

// The doubles of one binary Float64 block (the text between a DataArray's tags).
inline std::vector<double> binary_float64_values(const std::string& block) {
  const std::vector<unsigned char> bytes = from_base64(block);
  const std::vector<unsigned char> values = block_values(bytes.data(), bytes.size());
  EXPECT_EQ(values.size() + sizeof(std::uint64_t), bytes.size()) << "byte count of the block";
  return as_doubles(values);
}

// The bytes of the values of the first DataArray of `vtu` (a whole file) from `attribute` on
// (such as `Name="velocity"`, or `<Points>` for the points), binary or raw; empty if there is
// none.
inline std::vector<unsigned char> array_bytes(const std::string& vtu,
                                              const std::string& attribute) {
  const std::size_t at = vtu.find(attribute);
  if (at == std::string::npos) return {};
  const std::size_t close = vtu.find('>', at + attribute.size());
  const std::string element = vtu.substr(at, close - at);
  if (element.find("format=\"binary\"") != std::string::npos) {
    const std::vector<unsigned char> bytes =
        from_base64(vtu.substr(close + 1, vtu.find("</DataArray>", close) - close - 1));
    return block_values(bytes.data(), bytes.size());
  }
  const std::string key = "offset=\"";
  const std::size_t o = element.find(key);
  const std::size_t mark = vtu.find("<AppendedData encoding=\"raw\">");
  if (o == std::string::npos || mark == std::string::npos) return {};
  const std::size_t data = vtu.find('_', mark) + 1;
  const std::size_t offset = std::stoull(element.substr(o + key.size()));
  if (data + offset > vtu.size()) return {};
  return block_values(reinterpret_cast<const unsigned char*>(vtu.data()) + data + offset,
                      vtu.size() - data - offset);
}

// The doubles of the Float64 DataArray that array_bytes finds.
inline std::vector<double> float64_array(const std::string& vtu, const std::string& attribute) {
  return as_doubles(array_bytes(vtu, attribute));
}

}  // namespace wheelsoil::testing
