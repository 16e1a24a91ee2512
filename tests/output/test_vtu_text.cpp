// The text of a .vtu snapshot (output/vtu_writer.hpp): numbers formatted with std::to_chars are the
// text an ostream with the same precision writes (the format the files have always had, and the
// one the plotting scripts read), and the arrays formatted on several threads join into the same
// file as on one.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "mesh/structured_mesh.hpp"
#include "output/vtu_writer.hpp"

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
  for (int digits : {vtu_digits::display, vtu_digits::round_trip}) {
    VtuArray a{.name = "values", .components = 1, .values = {}, .type = VtuType::float64};
    std::ostringstream expected;
    expected.precision(digits);
    for (double v : values) a.values.push_back(v), expected << v << "\n";
    const std::string vtu = make_vtu(mesh, mesh.x, mesh.y, {}, {a}, digits);
    EXPECT_EQ(cell_array_text(vtu), expected.str()) << digits << " digits";
  }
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
  const std::string one = make_vtu(mesh, mesh.x, mesh.y, points, cells, vtu_digits::display);
  omp_set_num_threads(2);
  const std::string two = make_vtu(mesh, mesh.x, mesh.y, points, cells, vtu_digits::display);
  omp_set_num_threads(threads);
  EXPECT_EQ(one, two);
  EXPECT_NE(one.find("Name=\"c2\""), std::string::npos);
}

}  // namespace
}  // namespace wheelsoil
