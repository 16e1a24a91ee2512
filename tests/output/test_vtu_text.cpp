// The encodings of a .vtu file (output/vtu_writer.hpp):
//  - text: numbers formatted with std::to_chars are the text an ostream with the same precision
//    writes (the format of the grid files, read back by later runs);
//  - binary: base64 of the UInt64 byte count and the raw values, decoded here back to the same
//    doubles bit for bit;
//  - raw (the field snapshots' default): the same blocks appended after the XML as they are, each
//    array's bytes the same as binary's, one block after the other to the file's end; a raw file
//    is streamed (test_raw_vtu_stream.cpp), not made in pieces;
//  - arrays formatted on several threads join into the same file as on one;
//  - a VtuText used again for another file (the snapshots of a run) gives that file, as a fresh
//    one does: nothing of the earlier file is left in it.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "mesh/structured_mesh.hpp"
#include "output/vtu_writer.hpp"
#include "vtu_reading.hpp"

namespace wheelsoil {
namespace {

// The values of the single cell array of make_vtu's text (between the array's header and its
// closing tag).
std::string cell_array_text(const std::string& vtu) {
  const std::string open = "Name=\"values\" NumberOfComponents=\"1\" format=\"ascii\">\n";
  const std::size_t begin = vtu.find(open) + open.size();
  return vtu.substr(begin, vtu.find("        </DataArray>", begin) - begin);
}

TEST(VtuText, NumbersAreTheTextOfAnOstreamWithTheSamePrecision) {
  const StructuredMesh mesh = make_rectangular_mesh(1.0, 1.0, 4, 4, 0.0, 0.0);  // 9 cells
  const double values[] = {0.0,
                           -0.0,
                           1.0 / 3.0,
                           -2.5e-7,
                           123456789012.0,
                           1e21,
                           std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::max(),
                           0.1 + 0.2};
  for (int digits : {10, vtu_digits::round_trip}) {
    VtuArray a{.name = "values", .components = 1, .values = {}, .type = VtuType::float64};
    std::ostringstream expected;
    expected.precision(digits);
    for (double v : values) a.values.push_back(v), expected << v << "\n";
    const std::string vtu = make_vtu(mesh, mesh.x, mesh.y, {}, {a}, VtuEncoding::text, digits);
    EXPECT_EQ(cell_array_text(vtu), expected.str()) << digits << " digits";
  }
}

TEST(VtuText, BinaryArraysHoldTheValuesBitForBit) {
  // The values include the extremes of the double range. A block of n doubles is 8 n + 8 bytes:
  // grids of 9, 10 and 11 cells leave 2, 1 and 0 bytes over a multiple of 3, the three cases of
  // base64's padding.
  const std::vector<double> values = {0.0,
                                      -0.0,
                                      1.0 / 3.0,
                                      -2.5e-7,
                                      1e300,
                                      std::numeric_limits<double>::denorm_min(),
                                      std::numeric_limits<double>::max(),
                                      -std::numeric_limits<double>::infinity(),
                                      0.1 + 0.2,
                                      -1.0,
                                      6.02214076e23};
  for (const auto& [nodes_x, nodes_y] : {std::pair{4, 4}, std::pair{6, 3}, std::pair{12, 2}}) {
    const StructuredMesh mesh = make_rectangular_mesh(1.0, 1.0, nodes_x, nodes_y, 0.0, 0.0);
    VtuArray a{.name = "values", .components = 1, .values = {}, .type = VtuType::float64};
    a.values.assign(values.begin(), values.begin() + std::ptrdiff_t(mesh.element_count()));
    const std::string vtu = make_vtu(mesh, mesh.x, mesh.y, {}, {a}, VtuEncoding::binary);
    const std::string open = "Name=\"values\" NumberOfComponents=\"1\" format=\"binary\">\n";
    const std::size_t begin = vtu.find(open) + open.size();
    const std::vector<double> back =
        testing::binary_float64_values(vtu.substr(begin, vtu.find("</DataArray>", begin) - begin));
    ASSERT_EQ(back.size(), a.values.size());
    for (std::size_t k = 0; k < back.size(); ++k)
      EXPECT_EQ(std::memcmp(&back[k], &a.values[k], sizeof(double)), 0) << k;
    // The points: x, y, 0 of every node.
    const std::string points = "NumberOfComponents=\"3\" format=\"binary\">\n";
    const std::size_t p = vtu.find(points) + points.size();
    const std::vector<double> xyz =
        testing::binary_float64_values(vtu.substr(p, vtu.find("</DataArray>", p) - p));
    ASSERT_EQ(xyz.size(), 3 * mesh.node_count());
    for (std::size_t n = 0; n < mesh.node_count(); ++n) {
      EXPECT_EQ(xyz[3 * n], mesh.x[n]);
      EXPECT_EQ(xyz[3 * n + 1], mesh.y[n]);
      EXPECT_EQ(xyz[3 * n + 2], 0.0);
    }
  }
}

TEST(VtuText, RawArraysHoldTheBytesOfTheBinaryOnes) {
  // 5 x 2 cells, 18 nodes: a point array, a Float64 cell array with the extremes of the double
  // range and an Int32 cell array.
  const StructuredMesh mesh = make_rectangular_mesh(1.0, 0.5, 6, 3, 0.25, -0.5);
  VtuArray p{.name = "p", .components = 3, .values = {}, .type = VtuType::float64};
  for (std::size_t n = 0; n < 3 * mesh.node_count(); ++n) p.values.push_back(std::sin(double(n)));
  VtuArray c{.name = "c", .components = 1, .values = {}, .type = VtuType::float64};
  c.values = {0.0,
              -0.0,
              std::numeric_limits<double>::denorm_min(),
              std::numeric_limits<double>::max(),
              -std::numeric_limits<double>::infinity(),
              std::numeric_limits<double>::quiet_NaN(),
              1.0 / 3.0,
              -2.5e-7,
              1e300,
              0.1 + 0.2};
  VtuArray k{.name = "k", .components = 1, .values = {}, .type = VtuType::int32};
  for (std::size_t e = 0; e < mesh.element_count(); ++e) k.values.push_back(double(e) - 4.0);
  const std::string raw = make_vtu(mesh, mesh.x, mesh.y, {p}, {c, k}, VtuEncoding::raw);
  const std::string binary = make_vtu(mesh, mesh.x, mesh.y, {p}, {c, k}, VtuEncoding::binary);
  for (const char* array : {"Name=\"p\"", "Name=\"c\"", "Name=\"k\"", "<Points>",
                            "Name=\"connectivity\"", "Name=\"offsets\"", "Name=\"types\""}) {
    const std::vector<unsigned char> from_raw = testing::array_bytes(raw, array);
    EXPECT_FALSE(from_raw.empty()) << array;
    EXPECT_EQ(from_raw, testing::array_bytes(binary, array)) << array;
  }
  EXPECT_EQ(testing::array_bytes(raw, "Name=\"k\"").size(), 4 * mesh.element_count());  // Int32
  // The blocks follow one another: the last (the types, a byte a cell) ends where the tail starts.
  const std::string tail = "\n  </AppendedData>\n</VTKFile>\n";
  ASSERT_GT(raw.size(), tail.size());
  EXPECT_EQ(raw.substr(raw.size() - tail.size()), tail);
  const std::size_t data = raw.find('_', raw.find("<AppendedData encoding=\"raw\">")) + 1;
  const std::string types = "Name=\"types\" format=\"appended\" offset=\"";
  const std::size_t offset = std::stoull(raw.substr(raw.find(types) + types.size()));
  EXPECT_EQ(data + offset + sizeof(std::uint64_t) + mesh.element_count(), raw.size() - tail.size());
  // A raw file is streamed (raw_vtu_stream.hpp), not made in pieces around a cells section.
  EXPECT_THROW(make_vtu_cells(mesh, VtuEncoding::raw), std::logic_error);
  EXPECT_THROW(make_vtu(mesh, mesh.x, mesh.y, {p}, {c}, VtuEncoding::raw, 0,
                        make_vtu_cells(mesh, VtuEncoding::binary)),
               std::logic_error);
}

TEST(VtuText, TheSameFileOnOneAndOnTwoThreads) {
  // 80 x 60 = 4800 cells: above the size from which the arrays are formatted in parallel.
  const StructuredMesh mesh = make_rectangular_mesh(2.0, 1.5, 81, 61, 0.0, 0.0);
  std::vector<VtuArray> points, cells;
  for (int k = 0; k < 3; ++k) {
    VtuArray p{
        .name = "p" + std::to_string(k), .components = 1, .values = {}, .type = VtuType::float64};
    for (std::size_t n = 0; n < mesh.node_count(); ++n) p.values.push_back(std::sin(double(n + k)));
    points.push_back(p);
    VtuArray c{
        .name = "c" + std::to_string(k), .components = 1, .values = {}, .type = VtuType::int32};
    for (std::size_t e = 0; e < mesh.element_count(); ++e) c.values.push_back(double(e % 7));
    cells.push_back(c);
  }
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const std::string one = make_vtu(mesh, mesh.x, mesh.y, points, cells, VtuEncoding::text, 10);
  const std::string one_binary = make_vtu(mesh, mesh.x, mesh.y, points, cells, VtuEncoding::binary);
  omp_set_num_threads(2);
  const std::string two = make_vtu(mesh, mesh.x, mesh.y, points, cells, VtuEncoding::text, 10);
  const std::string two_binary = make_vtu(mesh, mesh.x, mesh.y, points, cells, VtuEncoding::binary);
  omp_set_num_threads(threads);
  EXPECT_EQ(one, two);
  EXPECT_EQ(one_binary, two_binary);
  EXPECT_NE(one.find("Name=\"c2\""), std::string::npos);
}

TEST(VtuText, TextUsedAgainGivesTheFileOfAFreshOne) {
  // First a larger file with more arrays (a plastic soil's snapshot has seven cell arrays), then
  // a smaller one with fewer: each array's string and the points are shorter the second time.
  const StructuredMesh large = make_rectangular_mesh(2.0, 1.0, 9, 5, 0.0, 0.0);
  const StructuredMesh small = make_rectangular_mesh(1.0, 1.0, 4, 3, 0.5, -1.0);
  auto arrays = [](const StructuredMesh& mesh, int count, double scale) {
    std::vector<VtuArray> a;
    for (int k = 0; k < count; ++k) {
      VtuArray c{.name = "c" + std::to_string(k), .components = 1, .values = {}};
      for (std::size_t e = 0; e < mesh.element_count(); ++e)
        c.values.push_back(scale * double(e + k));
      a.push_back(c);
    }
    return a;
  };
  VtuText text;
  // (A raw file is streamed, its room used again: RawVtuStream.ARoomUsedAgainGivesTheFileOfAFreshOne.)
  for (const VtuEncoding encoding : {VtuEncoding::binary, VtuEncoding::text}) {
    const std::string large_cells = make_vtu_cells(large, encoding);
    const std::vector<VtuArray> large_arrays = arrays(large, 3, 1.5);
    make_vtu(large, large.x, large.y, large_arrays, large_arrays, encoding, 10, large_cells, text);
    EXPECT_EQ(text.joined(),
              make_vtu(large, large.x, large.y, large_arrays, large_arrays, encoding, 10));
    const std::string small_cells = make_vtu_cells(small, encoding);
    const std::vector<VtuArray> small_arrays = arrays(small, 1, -0.25);
    make_vtu(small, small.x, small.y, {}, small_arrays, encoding, 10, small_cells, text);
    EXPECT_EQ(text.joined(), make_vtu(small, small.x, small.y, {}, small_arrays, encoding, 10));
  }
}

}  // namespace
}  // namespace wheelsoil
