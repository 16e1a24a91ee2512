// Tests of grid-file reading (model.md 6.4): curves, and clear errors for bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "grid/grid_spec.hpp"

namespace wheelsoil {
namespace {

const char* const kSquareSides = R"(
[boundary.surface]
type = "line"
from = [0.0, 0.0]
to = [4.0, 0.0]
[boundary.front]
type = "line"
from = [4.0, 0.0]
to = [4.0, 4.0]
[boundary.bottom]
type = "line"
from = [0.0, 4.0]
to = [4.0, 4.0]
[boundary.rear]
type = "line"
from = [0.0, 0.0]
to = [0.0, 4.0]
)";

GridSpec read(const std::string& text, const std::filesystem::path& file = "test.toml") {
  return read_grid_spec(toml::parse(text, file.string()), file);
}

// The message of the GridInputError thrown by reading `text`, or "" when none is thrown.
std::string error_of(const std::string& text, const std::filesystem::path& file = "test.toml") {
  try {
    read(text, file);
  } catch (const GridInputError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(GridInput, ReadsTheKeysOfSpec64) {
  const GridSpec spec = read(
      std::string("[grid]\nnodes_x = 9\nnodes_y = 5\nline_packing_y = 0.4\n") + kSquareSides +
      "[relaxation]\nmethod = \"damped\"\ndamping = 0.3\ntolerance = 1e-6\nmax_iterations = 50\n");
  EXPECT_EQ(spec.nodes_x, 9);
  EXPECT_EQ(spec.nodes_y, 5);
  EXPECT_DOUBLE_EQ(spec.line_packing_y, 0.4);
  EXPECT_EQ(spec.relaxation.method, RelaxationMethod::damped);
  EXPECT_DOUBLE_EQ(spec.relaxation.damping, 0.3);
  EXPECT_EQ(spec.relaxation.max_iterations, 50);
  EXPECT_DOUBLE_EQ(spec.domain.size, 4.0);
}

TEST(GridInput, SidesMayRunEitherWayRound) {
  std::string text = kSquareSides;
  const std::string forward = "from = [0.0, 4.0]\nto = [4.0, 4.0]";
  text.replace(text.find(forward), forward.size(), "from = [4.0, 4.0]\nto = [0.0, 4.0]");
  const GridSpec spec = read(text);
  EXPECT_DOUBLE_EQ(spec.domain.side(Side::bottom).start().x, 0.0);
  EXPECT_DOUBLE_EQ(spec.domain.side(Side::bottom).end().x, 4.0);
}

TEST(GridInput, CornersThatDoNotMatchAreRefused) {
  std::string text = kSquareSides;
  text.replace(text.find("to = [4.0, 4.0]\n[boundary.bottom]"), 15, "to = [4.0, 3.5]");
  const std::string e = error_of(text, "bad-corner.toml");
  EXPECT_TRUE(contains(e, "bad-corner.toml")) << e;
  EXPECT_TRUE(contains(e, "corners do not match")) << e;
  EXPECT_TRUE(contains(e, "(4, 3.5)")) << e;
}

TEST(GridInput, CurvesThatCrossAreRefused) {
  // A bottom that bulges up through the surface.
  std::string text = kSquareSides;
  const std::string bottom =
      "[boundary.bottom]\ntype = \"line\"\nfrom = [0.0, 4.0]\nto = [4.0, 4.0]";
  text.replace(
      text.find(bottom), bottom.size(),
      "[boundary.bottom]\ntype = \"polyline\"\npoints = [[0.0, 4.0], [2.0, -1.0], [4.0, 4.0]]");
  const std::string e = error_of(text);
  EXPECT_TRUE(contains(e, "curves cross")) << e;
  EXPECT_TRUE(contains(e, "bottom")) << e;
  EXPECT_TRUE(contains(e, "surface")) << e;
}

TEST(GridInput, UnreadableProfileFileIsRefused) {
  std::string text = kSquareSides;
  const std::string surface =
      "[boundary.surface]\ntype = \"line\"\nfrom = [0.0, 0.0]\nto = [4.0, 0.0]";
  text.replace(text.find(surface), surface.size(),
               "[boundary.surface]\ntype = \"profile\"\nfile = \"no-such-file.csv\"");
  const std::string e = error_of(text, "/tmp/grid.toml");
  EXPECT_TRUE(contains(e, "/tmp/grid.toml:")) << e;
  EXPECT_TRUE(contains(e, "key 'boundary.surface.file'")) << e;
  EXPECT_TRUE(contains(e, "cannot read profile file")) << e;
  EXPECT_TRUE(contains(e, "no-such-file.csv")) << e;
}

TEST(GridInput, ProfileFileIsReadBesideTheGridFile) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "wheelsoil_test_grid_profile";
  std::filesystem::create_directories(dir);
  {
    std::ofstream csv(dir / "surface.csv");
    csv << "x,y\n0,0\n1,0.1\n2,0\n3,0.1\n4,0\n";
  }
  std::string text = kSquareSides;
  const std::string surface =
      "[boundary.surface]\ntype = \"line\"\nfrom = [0.0, 0.0]\nto = [4.0, 0.0]";
  text.replace(text.find(surface), surface.size(),
               "[boundary.surface]\ntype = \"profile\"\nfile = \"surface.csv\"");
  GridSpec spec = read("[grid]\nnodes_x = 9\nnodes_y = 5\n" + text, dir / "grid.toml");
  EXPECT_EQ(spec.domain.side(Side::surface).kind(), CurveKind::profile);
  const GridResult r = generate_grid(spec);
  EXPECT_TRUE(r.converged) << r.message;
  EXPECT_EQ(r.quality.inverted_cells, 0);
  // A profile with a bad line names the file and the line.
  {
    std::ofstream csv(dir / "surface.csv");
    csv << "x,y\n0,0\n1,abc\n";
  }
  const std::string e = error_of(text, dir / "grid.toml");
  EXPECT_TRUE(contains(e, "surface.csv:3")) << e;
  std::filesystem::remove_all(dir);
}

TEST(GridInput, UnknownKeysAreRefusedWithAHint) {
  std::string text = kSquareSides;
  text.insert(0, "[grid]\nnodes_x = 9\nnode_y = 5\n");
  const std::string e = error_of(text);
  EXPECT_TRUE(contains(e, "test.toml:3")) << e;
  EXPECT_TRUE(contains(e, "unknown key 'grid.node_y'")) << e;
  EXPECT_TRUE(contains(e, "did you mean 'nodes_y'")) << e;
  EXPECT_TRUE(contains(e, "the keys of [grid] are: line_packing_x, line_packing_y, nodes_x, nodes_y")) << e;
}

// `packing_y` means the intensity over the normalised coordinate (a scenario's [domain]); a grid
// file's thesis-style B per grid line is `line_packing_y`. The old grid-file key would silently
// change the grading by a factor nodes_y - 1 if read in the new meaning: it is refused, with the
// key to write.
TEST(GridInput, ThePerLinePackingUnderItsOldNameIsRefusedWithItsNewName) {
  const std::string e = error_of(std::string("[grid]\nnodes_x = 9\nnodes_y = 5\npacking_y = 0.4\n") + kSquareSides);
  EXPECT_TRUE(contains(e, "test.toml:4")) << e;
  EXPECT_TRUE(contains(e, "key 'grid.packing_y'")) << e;
  EXPECT_TRUE(contains(e, "renamed to line_packing_y")) << e;
}

TEST(GridInput, WrongTypesNameFileLineKeyExpectedAndFound) {
  const std::string e = error_of(std::string("[grid]\nnodes_x = \"many\"\n") + kSquareSides);
  EXPECT_TRUE(contains(e, "test.toml:2: key 'grid.nodes_x': expected an integer; found \"many\""))
      << e;
  const std::string t = error_of(
      std::string(kSquareSides).replace(std::string(kSquareSides).find("\"line\""), 6, "\"lien\""));
  EXPECT_TRUE(contains(t, "test.toml:3: key 'boundary.surface.type': expected one of line,")) << t;
  EXPECT_TRUE(contains(t, "found \"lien\" (did you mean \"line\"?)")) << t;
  const std::string m = error_of(std::string(kSquareSides) + "[relaxation]\nmethod = \"fast\"\n");
  EXPECT_TRUE(contains(m, "key 'relaxation.method': expected one of kinetic,")) << m;
  EXPECT_TRUE(contains(m, "found \"fast\"")) << m;
  const std::string a = error_of(std::string(kSquareSides) + "[relaxation]\nalpha = 0.5\n");
  EXPECT_TRUE(contains(a, "key 'relaxation.alpha': expected alpha >= 1")) << a;
  EXPECT_TRUE(contains(a, "found 0.5")) << a;
  const std::string missing = error_of("[boundary.surface]\ntype = \"line\"\nfrom = [0.0, 0.0]\n");
  EXPECT_TRUE(contains(missing, "test.toml:1: key 'boundary.surface.to': expected a point"))
      << missing;
  EXPECT_TRUE(contains(missing, "found nothing (the key is missing)")) << missing;
}

// Grid files share the scenario's reader, so lengths and angles may carry units (model.md 9).
TEST(GridInput, LengthsAndAnglesMayCarryUnits) {
  std::string text = kSquareSides;
  const std::string to = "to = [4.0, 0.0]";
  text.replace(text.find(to), to.size(), "to = [\"400 cm\", \"0 m\"]");
  EXPECT_DOUBLE_EQ(read(text).domain.size, 4.0);

  // The circle example with one angle in radians (315 deg = 7 pi / 4) is the same domain.
  const std::filesystem::path circle =
      std::filesystem::path(WHEELSOIL_SOURCE_DIR) / "examples/grids/circle.toml";
  std::ifstream in(circle);
  const std::string circle_text((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
  auto with_angle = [&](const std::string& angle) {
    std::string t = circle_text;
    const std::string to_deg = "to_deg = 315.0";
    t.replace(t.find(to_deg), to_deg.size(), "to_deg = " + angle);
    return t;
  };
  const Point2 in_degrees = read(with_angle("315.0")).domain.side(Side::surface).end();
  const Point2 in_radians =
      read(with_angle("\"5.497787143782138 rad\"")).domain.side(Side::surface).end();
  EXPECT_NEAR(in_radians.x, in_degrees.x, 1e-12);
  EXPECT_NEAR(in_radians.y, in_degrees.y, 1e-12);
  const std::string wrong_unit = error_of(with_angle("\"315 m\""));
  EXPECT_TRUE(contains(wrong_unit, "key 'boundary.surface.to_deg': expected an angle"))
      << wrong_unit;
  EXPECT_TRUE(contains(wrong_unit, "which is a length")) << wrong_unit;
}

// A key of another curve type is a mistake (a "line" has no amplitude), and so is a misspelt
// table name, whose keys would otherwise be silently replaced by defaults.
TEST(GridInput, KeysOfAnotherCurveAndMisspeltTablesAreRefused) {
  std::string text = kSquareSides;
  const std::string to = "to = [4.0, 0.0]\n";
  text.replace(text.find(to), to.size(), to + "amplitude = 0.1\n");
  const std::string e = error_of(text);
  EXPECT_TRUE(contains(e, "test.toml:6: unknown key 'boundary.surface.amplitude'")) << e;
  EXPECT_TRUE(contains(e, "the keys of [boundary.surface] are: from, to, type")) << e;
  const std::string t = error_of(std::string("[relaxaton]\nmethod = \"damped\"\n") + kSquareSides);
  EXPECT_TRUE(contains(t, "test.toml:1: unknown key 'relaxaton' (did you mean 'relaxation'?)"))
      << t;
}

TEST(GridInput, UnparsableFileNamesFileAndLine) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "wheelsoil_test_bad_grid.toml";
  {
    std::ofstream out(file);
    out << "[grid]\nnodes_x = = 3\n";
  }
  try {
    load_grid_file(file);
    FAIL() << "no error";
  } catch (const GridInputError& e) {
    EXPECT_TRUE(contains(e.what(), file.string() + ":2")) << e.what();
  }
  std::filesystem::remove(file);
  EXPECT_THROW(load_grid_file("/nonexistent/grid.toml"), GridInputError);
}

TEST(GridInput, SurfaceCurveMustSpanTheScenarioDomain) {
  const toml::table short_line =
      toml::parse("type = \"line\"\nfrom = [0.0, 0.0]\nto = [2.0, 0.0]\n");
  try {
    grid_spec_for_surface(3.0, 1.0, 10, 5, 0.0, 0.0, short_line, "scenario.toml");
    FAIL() << "no error";
  } catch (const GridInputError& e) {
    EXPECT_TRUE(contains(e.what(), "scenario.toml")) << e.what();
    EXPECT_TRUE(contains(e.what(), "domain.surface")) << e.what();
    EXPECT_TRUE(contains(e.what(), "x = 0 to x = length")) << e.what();
  }
}

// A scenario keeps a copy of [domain.surface], and a copy has no source positions: its errors
// still name the scenario file, not a --set override that was never given.
TEST(GridInput, SurfaceCurveErrorsNameTheScenarioFile) {
  const toml::table parsed = toml::parse(
      "type = \"sinusoid\"\nfrom = [0.0, 0.0]\nto = [3.0, 0.0]\namplitude = \"0.1 s\"\n"
      "waves = 1\n");
  const toml::table copy = parsed;
  try {
    grid_spec_for_surface(3.0, 1.0, 10, 5, 0.0, 0.0, copy, "scenario.toml");
    FAIL() << "no error";
  } catch (const GridInputError& e) {
    EXPECT_TRUE(contains(e.what(),
                         "scenario.toml: key 'domain.surface.amplitude': expected a "
                         "length"))
        << e.what();
    EXPECT_TRUE(contains(e.what(), "found \"0.1 s\", which is a time")) << e.what();
    EXPECT_FALSE(contains(e.what(), "--set")) << e.what();
  }
}

}  // namespace
}  // namespace wheelsoil
