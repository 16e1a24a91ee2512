// Raw .vtu files written as a stream (output/raw_vtu_stream.hpp) and the atomic file they are
// written to (output/output_files.hpp):
//  - the file does not depend on the size of the room it is streamed through: a room of one
//    value, of a few values (chunks that end inside an array, that hold one tuple of a tensor)
//    and of 64 KiB (8192 values) give the same bytes, and each array's bytes are those of the
//    binary file of the same values;
//  - a source is asked for whole tuples, each exactly once and in order, never more than the
//    room holds;
//  - a source with the wrong number of tuples, or with no components, is refused;
//  - a file not committed (an exception while it was written) leaves the previous file as it was
//    and no temporary file behind.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "mesh/structured_mesh.hpp"
#include "output/output_files.hpp"
#include "output/raw_vtu_stream.hpp"
#include "output/vtu_writer.hpp"
#include "vtu_reading.hpp"

namespace wheelsoil {
namespace {

// 7 x 3 cells, 32 nodes unless told; the arrays' values differ from array to array and from
// tuple to tuple.
struct StreamCase {
  StructuredMesh mesh;
  std::vector<VtuArray> point_arrays, cell_arrays;
  explicit StreamCase(int nodes_x = 8, int nodes_y = 4)
      : mesh(make_rectangular_mesh(1.4, 0.6, nodes_x, nodes_y, 0.0, -0.6)) {
    const std::size_t nn = mesh.node_count(), ne = mesh.element_count();
    point_arrays.push_back({"v", 3, {}, VtuType::float64});
    for (std::size_t k = 0; k < 3 * nn; ++k)
      point_arrays[0].values.push_back(std::sin(0.7 * double(k)));
    point_arrays.push_back({"s", 1, {}, VtuType::float64});
    for (std::size_t n = 0; n < nn; ++n) point_arrays[1].values.push_back(1.0 / (1.0 + double(n)));
    cell_arrays.push_back({"t", 6, {}, VtuType::float64});
    for (std::size_t k = 0; k < 6 * ne; ++k)
      cell_arrays[0].values.push_back(std::cos(1.3 * double(k)));
    cell_arrays.push_back({"i", 1, {}, VtuType::int32});
    for (std::size_t e = 0; e < ne; ++e) cell_arrays[1].values.push_back(double(e) - 10.0);
  }
};

// The sources of `arrays`; each records the (first, count) it was asked for into `asked`.
std::vector<VtuArraySource> sources_of(
    const std::vector<VtuArray>& arrays,
    std::vector<std::vector<std::pair<std::size_t, std::size_t>>>& asked) {
  std::vector<VtuArraySource> sources;
  for (const VtuArray& a : arrays) {
    const std::size_t index = asked.size();
    asked.emplace_back();
    const std::size_t c = std::size_t(a.components);
    sources.push_back({a.name, a.components, a.values.size() / c, a.type,
                       [&a, &asked, index, c](std::size_t first, std::size_t count, double* out) {
                         asked[index].emplace_back(first, count);
                         for (std::size_t k = 0; k < count * c; ++k)
                           out[k] = a.values[first * c + k];
                       }});
  }
  return sources;
}

VtuArraySource points_of(const StructuredMesh& mesh) {
  return {"points", 3, mesh.node_count(), VtuType::float64,
          [&mesh](std::size_t first, std::size_t count, double* out) {
            for (std::size_t n = first; n < first + count; ++n, out += 3)
              out[0] = mesh.x[n], out[1] = mesh.y[n], out[2] = 0.0;
          }};
}

std::string streamed(const StreamCase& c, RawVtuRoom& room,
                     std::vector<std::vector<std::pair<std::size_t, std::size_t>>>& asked) {
  const std::vector<VtuArraySource> points = sources_of(c.point_arrays, asked),
                                    cells = sources_of(c.cell_arrays, asked);
  std::string file;
  stream_raw_vtu(c.mesh, points_of(c.mesh), points, cells, room,
                 [&file](std::string_view bytes) { file += bytes; });
  return file;
}
std::string streamed(const StreamCase& c, std::size_t room_values,
                     std::vector<std::vector<std::pair<std::size_t, std::size_t>>>& asked) {
  RawVtuRoom room(room_values);
  return streamed(c, room, asked);
}

TEST(RawVtuStream, TheFileDoesNotDependOnTheRoom) {
  const StreamCase c;
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> asked;
  const std::string large = streamed(c, 8192, asked);
  for (std::size_t room : {1, 2, 5, 7, 13, 96})
    EXPECT_EQ(streamed(c, room, asked), large) << "a room of " << room << " values";
  // Each array holds the bytes of the binary file's: the stream writes what the sources make.
  const std::string binary =
      make_vtu(c.mesh, c.mesh.x, c.mesh.y, c.point_arrays, c.cell_arrays, VtuEncoding::binary);
  for (const char* array : {"Name=\"v\"", "Name=\"s\"", "Name=\"t\"", "Name=\"i\"", "<Points>",
                            "Name=\"connectivity\"", "Name=\"offsets\"", "Name=\"types\""}) {
    const std::vector<unsigned char> from_stream = testing::array_bytes(large, array);
    EXPECT_FALSE(from_stream.empty()) << array;
    EXPECT_EQ(from_stream, testing::array_bytes(binary, array)) << array;
  }
}

TEST(RawVtuStream, ASourceIsAskedForWholeTuplesOnceAndInOrder) {
  const StreamCase c;
  for (std::size_t room : {1, 5, 7, 96, 8192}) {
    std::vector<std::vector<std::pair<std::size_t, std::size_t>>> asked;
    streamed(c, room, asked);
    const std::vector<VtuArray>* groups[] = {&c.point_arrays, &c.cell_arrays};
    std::size_t index = 0;
    for (const std::vector<VtuArray>* group : groups)
      for (const VtuArray& a : *group) {
        const std::size_t components = std::size_t(a.components);
        std::size_t next = 0;
        for (const auto& [first, count] : asked[index]) {
          EXPECT_EQ(first, next) << a.name << ", room " << room;
          EXPECT_GE(count, 1u) << a.name << ", room " << room;
          // Whole tuples, as many as the room holds; a room smaller than a tuple grows to hold one
          // (of the largest arrays here, 6 values).
          EXPECT_LE(count * components, std::max<std::size_t>(room, 6))
              << a.name << ", room " << room;
          next = first + count;
        }
        EXPECT_EQ(next, a.values.size() / components) << a.name << ", room " << room;
        ++index;
      }
  }
}

TEST(RawVtuStream, ARoomUsedAgainGivesTheFileOfAFreshOne) {
  // A larger file, then a smaller one (a longer XML head, then a shorter), through one room.
  const StreamCase large(12, 6), small(3, 2);
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> asked;
  RawVtuRoom room(64);
  const std::string large_file = streamed(large, room, asked);
  EXPECT_EQ(large_file, streamed(large, 64, asked));
  EXPECT_EQ(streamed(small, room, asked), streamed(small, 64, asked));
  EXPECT_EQ(streamed(large, room, asked), large_file);
}

TEST(RawVtuStream, ASourceOfTheWrongSizeIsRefused) {
  const StreamCase c;
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> asked;
  std::vector<VtuArraySource> points = sources_of(c.point_arrays, asked);
  const std::vector<VtuArraySource> cells = sources_of(c.cell_arrays, asked);
  RawVtuRoom room;
  std::string file;
  const auto write = [&file](std::string_view bytes) { file += bytes; };
  // A point array of a tuple a cell.
  points[1].tuples = c.mesh.element_count();
  EXPECT_THROW(stream_raw_vtu(c.mesh, points_of(c.mesh), points, cells, room, write),
               std::logic_error);
  // A cell array given as point data.
  EXPECT_THROW(stream_raw_vtu(c.mesh, points_of(c.mesh), cells, {}, room, write), std::logic_error);
  // An array of no components.
  std::vector<VtuArraySource> no_components = sources_of(c.point_arrays, asked);
  no_components[0].components = 0;
  EXPECT_THROW(stream_raw_vtu(c.mesh, points_of(c.mesh), no_components, cells, room, write),
               std::logic_error);
}

std::string contents(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(AtomicFileWriter, AFileNotCommittedLeavesThePreviousOneAndNoTemporary) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "wheelsoil_atomic_file_writer";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "field_0000.vtu";
  write_file_atomically(file, std::string("previous snapshot"));
  try {
    AtomicFileWriter writer(file);
    writer.write("half of a new ");
    throw std::runtime_error("a source failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(contents(file), "previous snapshot");
  EXPECT_FALSE(std::filesystem::exists(dir / "field_0000.vtu.tmp"));
  {
    AtomicFileWriter writer(file);
    writer.write("new ");
    writer.write("snapshot");
    writer.commit();
  }
  EXPECT_EQ(contents(file), "new snapshot");
  EXPECT_FALSE(std::filesystem::exists(dir / "field_0000.vtu.tmp"));
  // A directory that does not exist cannot be written: the error names the file.
  try {
    AtomicFileWriter writer(dir / "missing" / "field_0001.vtu");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("field_0001.vtu"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace wheelsoil
