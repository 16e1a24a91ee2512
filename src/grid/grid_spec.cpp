#include "grid/grid_spec.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <vector>

#include "scenario/table_reader.hpp"
#include "parameters/units.hpp"

namespace wheelsoil {

namespace {

// Grid files are read with the scenario's TableReader (file:line: key messages, units, unknown
// keys with a hint); it echoes what it reads into JSON, which a grid file does not keep.
struct Echo {
  nlohmann::json json = nlohmann::json::object();
};

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(8);
  s << v;
  return s.str();
}

std::string point_text(Point2 p) {
  return "(" + number_text(p.x) + ", " + number_text(p.y) + ")";
}

// A key that has no default: its absence is reported as what was expected, found nothing.
void require(const TableReader& r, const std::string& key, const std::string& expected) {
  if (!r.has(key)) r.fail(key, expected, "nothing (the key is missing)");
}

// A message about a key that is not of the form "expected ...; found ...".
[[noreturn]] void fail_at(const TableReader& r, const std::string& key, const std::string& what) {
  throw GridInputError(r.where(key) + ": " + what);
}

Point2 read_point(TableReader& r, const std::string& key) {
  const std::string expected = "a point [x, y] of two lengths";
  require(r, key, expected);
  const auto [x, y] = r.pair(key, dimensions::length, {0.0, 0.0});
  if (!std::isfinite(x) || !std::isfinite(y))
    r.fail(key, "a point [x, y] of two finite lengths", point_text({x, y}));
  return {x, y};
}

std::vector<Point2> read_points(TableReader& r, const std::string& key) {
  require(r, key, "a list of points [[x, y], ...] of lengths");
  std::vector<Point2> points;
  for (const auto& [x, y] : r.points(key)) {
    if (!std::isfinite(x) || !std::isfinite(y))
      r.fail(key, "points of finite lengths",
             "point " + std::to_string(points.size()) + " " + point_text({x, y}));
    points.push_back({x, y});
  }
  if (points.size() < 2)
    r.fail(key, "at least 2 points", std::to_string(points.size()) + " point(s)");
  return points;
}

double read_number(TableReader& r, const std::string& key, double fallback) {
  return r.quantity(key, dimensions::dimensionless, fallback, Range{});
}

double read_length(TableReader& r, const std::string& key) {
  require(r, key, dimension_name(dimensions::length));
  return r.quantity(key, dimensions::length, 0.0, Range{});
}

// from_deg, to_deg: a plain number is in degrees and is used as written (bit for bit); a string
// with an angle unit ("1.5 rad") is converted, since TableReader gives it in radians.
double read_degrees(TableReader& r, const std::string& key) {
  require(r, key, "an angle (a number in deg, or a string with a unit such as \"1.5 rad\")");
  const std::string text = r.optional_string_if(key);
  const double value = r.quantity(key, dimensions::angle, 0.0, Range{}, "deg");
  bool has_angle_unit = false;
  try {
    has_angle_unit = !text.empty() && parse_quantity(text).dimension == dimensions::angle;
  } catch (const std::invalid_argument&) {
    // quantity() has accepted the text, so it parses; nothing to convert otherwise.
  }
  return has_angle_unit ? value * 180.0 / std::numbers::pi : value;
}

// An ISO 8608 profile (model.md 6.4): class, seed and the shortest wavelength; by default
// kElementsPerShortestWave elements of the grid (`element_length`, 0 where the curve does not know
// the grid: a grid file's side, which must give min_wavelength).
BoundaryCurve make_iso8608(TableReader& r, double element_length) {
  const Point2 from = read_point(r, "from"), to = read_point(r, "to");
  require(r, "class", "an ISO 8608 roughness class, a letter \"A\" to \"H\"");
  const std::string letter = r.word("class", "", {"A", "B", "C", "D", "E", "F", "G", "H"});
  const std::uint64_t seed = std::uint64_t(r.integer("seed", 1, 0, LLONG_MAX));
  if (!(element_length > 0.0))
    require(r, "min_wavelength", "the shortest wave, a length (a grid file's curve does not know its grid)");
  const double shortest = r.quantity("min_wavelength", dimensions::length, kElementsPerShortestWave * element_length,
                                     Range::positive());
  try {
    return BoundaryCurve::iso8608(from, to, Iso8608Profile(letter[0], seed, std::min(from.x, to.x),
                                                           std::max(from.x, to.x), shortest));
  } catch (const std::invalid_argument& e) {
    fail_at(r, "min_wavelength", e.what());
  }
}

BoundaryCurve make_curve(TableReader& r, const std::string& type, double element_length) {
  if (type == "iso8608") return make_iso8608(r, element_length);
  if (type == "line") return BoundaryCurve::line(read_point(r, "from"), read_point(r, "to"));
  if (type == "sinusoid") {
    const Point2 from = read_point(r, "from"), to = read_point(r, "to");
    const double amplitude = read_length(r, "amplitude");
    require(r, "waves", "a number of waves");
    return BoundaryCurve::sinusoid(from, to, amplitude, read_number(r, "waves", 0.0));
  }
  if (type == "bump") {
    const Point2 from = read_point(r, "from"), to = read_point(r, "to");
    const double x = read_length(r, "x"), length = read_length(r, "length"), height = read_length(r, "height");
    try {
      return BoundaryCurve::bump(from, to, x, length, height);
    } catch (const std::invalid_argument& e) {
      fail_at(r, "x", e.what());
    }
  }
  if (type == "arc") {
    const Point2 center = read_point(r, "center");
    const double radius = read_length(r, "radius");
    if (!(radius > 0.0)) r.fail("radius", "a positive radius (m)", number_text(radius) + " m");
    return BoundaryCurve::arc(center, radius, read_degrees(r, "from_deg"),
                              read_degrees(r, "to_deg"));
  }
  if (type == "polyline") return BoundaryCurve::polyline(read_points(r, "points"));
  // "profile": a CSV file, relative to the file that names it.
  require(r, "file", "a string (the name of a CSV file with columns x, y)");
  std::filesystem::path file = *r.optional_string("file");
  if (file.is_relative()) file = r.file().parent_path() / file;
  try {
    return BoundaryCurve::profile(file);
  } catch (const std::runtime_error& e) {
    fail_at(r, "file", e.what());
  }
}

// One curve table (model.md 6.4): type and the keys of that type; other keys are refused.
BoundaryCurve read_curve(TableReader& r, double element_length = 0.0) {
  require(r, "type", "one of line, sinusoid, bump, iso8608, arc, polyline, profile");
  const std::string type =
      r.word("type", "", {"line", "sinusoid", "bump", "iso8608", "arc", "polyline", "profile"});
  BoundaryCurve curve;
  try {
    curve = make_curve(r, type, element_length);
  } catch (const std::invalid_argument& e) {
    fail_at(r, "type", e.what());
  }
  r.finish();
  return curve;
}

RelaxationMethod read_method(TableReader& r) {
  const std::string method =
      r.word("method", "kinetic", {"kinetic", "critical-cycle", "critical-energy", "damped"});
  if (method == "critical-cycle") return RelaxationMethod::critical_cycle;
  if (method == "critical-energy") return RelaxationMethod::critical_energy;
  if (method == "damped") return RelaxationMethod::damped;
  return RelaxationMethod::kinetic;
}

RelaxationSettings read_relaxation(TableReader& r) {
  RelaxationSettings s;
  s.method = read_method(r);
  s.tolerance = read_number(r, "tolerance", s.tolerance);
  if (!(s.tolerance > 0.0)) r.fail("tolerance", "a positive tolerance", number_text(s.tolerance));
  s.alpha = read_number(r, "alpha", s.alpha);
  if (!(s.alpha >= 1.0)) r.fail("alpha", "alpha >= 1 (stability, (4.85))", number_text(s.alpha));
  s.dt = read_number(r, "dt", s.dt);
  if (!(s.dt > 0.0)) r.fail("dt", "a positive time step", number_text(s.dt));
  s.max_iterations = int(r.integer("max_iterations", s.max_iterations, 0, INT_MAX));
  if (s.method == RelaxationMethod::damped) {
    require(r, "damping", "a damping c/m >= 0 (method = \"damped\" needs one)");
    s.damping = read_number(r, "damping", 0.0);
    if (!(s.damping >= 0.0)) r.fail("damping", "a damping c/m >= 0", number_text(s.damping));
  } else if (r.has("damping")) {
    r.fail("damping", "no damping: it is only used with method = \"damped\"",
           "method = \"" + std::string(relaxation_method_name(s.method)) + "\"");
  }
  r.mark_known("damping");
  r.finish();
  return s;
}

int read_grid_line_count(TableReader& r, const std::string& key, int fallback) {
  const long long n = r.integer(key, fallback, INT_MIN, INT_MAX);
  if (n < 3) r.fail(key, "at least 3 grid lines", std::to_string(n));
  return int(n);
}

void read_grid_lines(TableReader& r, GridSpec& spec) {
  spec.nodes_x = read_grid_line_count(r, "nodes_x", spec.nodes_x);
  spec.nodes_y = read_grid_line_count(r, "nodes_y", spec.nodes_y);
  // The thesis's per-line intensity B (model.md 6.4); `packing_*` is the intensity over the
  // normalised coordinate everywhere else (a scenario's [domain]), so that name is refused here.
  for (const char* axis : {"x", "y"}) {
    const std::string old_key = std::string("packing_") + axis;
    if (r.has(old_key))
      r.fail(old_key, std::string("line_packing_") + axis + " = B, the intensity per grid line (renamed to line_packing_" +
                          axis + ": packing_" + axis + " is the intensity over the normalised coordinate, "
                          "B (nodes_" + axis + " - 1), as in a scenario's [domain]; write the same number as line_packing_" +
                          axis + ")",
             "packing_" + std::string(axis));
  }
  spec.line_packing_x = read_number(r, "line_packing_x", spec.line_packing_x);
  spec.line_packing_y = read_number(r, "line_packing_y", spec.line_packing_y);
  r.finish();
}

GridDomain assemble(const BoundaryCurve& surface, const BoundaryCurve& front,
                    const BoundaryCurve& bottom, const BoundaryCurve& rear, const TableReader& r) {
  try {
    return assemble_domain(surface, front, bottom, rear);
  } catch (const std::invalid_argument& e) {
    throw GridInputError(r.where_table() + ": " + e.what());
  }
}

GridDomain read_boundary(TableReader& root, Echo& echo) {
  const toml::table* boundary = root.sub_table("boundary");
  if (!boundary)
    root.fail("boundary",
              "the tables [boundary.surface], [boundary.front], [boundary.bottom] and "
              "[boundary.rear]",
              "nothing (the table is missing)");
  TableReader sides(boundary, "boundary", root.file(), echo.json["boundary"]);
  std::array<BoundaryCurve, 4> curves;
  for (Side s : {Side::surface, Side::front, Side::bottom, Side::rear}) {
    const std::string name = side_name(s);
    const toml::table* t = sides.sub_table(name);
    if (!t)
      sides.fail(name, "a curve table [boundary." + name + "]", "nothing (the table is missing)");
    TableReader curve(t, "boundary." + name, root.file(), echo.json["boundary"][name]);
    curves[std::size_t(s)] = read_curve(curve);
  }
  sides.finish();
  return assemble(curves[0], curves[1], curves[2], curves[3], sides);
}

GridSpec read_grid_tables(const toml::table& table, const std::filesystem::path& source_file) {
  Echo echo;
  TableReader root(&table, "", source_file, echo.json);
  GridSpec spec;
  spec.source_file = source_file;
  const toml::table* grid = root.sub_table("grid");
  const toml::table* relaxation = root.sub_table("relaxation");
  root.mark_known("boundary");
  root.finish();  // a misspelt table name first: its keys would be taken for defaults
  TableReader grid_reader(grid, "grid", source_file, echo.json["grid"]);
  read_grid_lines(grid_reader, spec);
  TableReader relaxation_reader(relaxation, "relaxation", source_file, echo.json["relaxation"]);
  spec.relaxation = read_relaxation(relaxation_reader);
  spec.domain = read_boundary(root, echo);
  return spec;
}

// TableReader reports an InputError; the grid's own entry points report GridInputError.
template <class Read>
auto as_grid_input_error(Read read) {
  try {
    return read();
  } catch (const GridInputError&) {
    throw;
  } catch (const InputError& e) {
    throw GridInputError(e.what());
  }
}

// The scenario keeps a copy of [domain.surface], and toml++ drops source positions when it
// copies a table, so TableReader takes its values for `--set` overrides ("--set domain.surface.
// key: ..."); such a message names the scenario file instead, as values in a file are named.
std::string name_the_scenario_file(const std::string& message,
                                   const std::filesystem::path& source_file) {
  const std::string set_prefix = "--set domain.surface.";
  if (message.rfind(set_prefix, 0) != 0) return message;
  const std::size_t key_end = message.find(": ");
  if (key_end == std::string::npos) return message;
  const std::string rest = message.substr(key_end);
  if (rest.rfind(": unknown key", 0) == 0) return source_file.string() + rest;  // names the key
  const std::string key = message.substr(6, key_end - 6);
  return source_file.string() + ": key '" + key + "'" + rest;
}

void check_surface_spans_domain(const TableReader& r, const BoundaryCurve& surface, double length,
                                double depth) {
  const double tol = 1e-9 * std::max(length, depth);
  const Point2 a = surface.start(), b = surface.end();
  std::ostringstream found;
  found << "(" << a.x << ", " << a.y << ") to (" << b.x << ", " << b.y << ")";
  if (std::abs(a.x) > tol || std::abs(b.x - length) > tol)
    throw GridInputError(r.where_table() + ": expected a surface from x = 0 to x = length = " +
                         std::to_string(length) + ", found one from " + found.str());
  if (!(a.y < depth) || !(b.y < depth))
    throw GridInputError(r.where_table() +
                         ": expected the surface ends above the bottom y = depth = " +
                         std::to_string(depth) + ", found " + found.str());
}

}  // namespace

GridSpec read_grid_spec(const toml::table& table, const std::filesystem::path& source_file) {
  return as_grid_input_error([&] { return read_grid_tables(table, source_file); });
}

GridSpec load_grid_file(const std::filesystem::path& path) {
  toml::table table;
  try {
    table = toml::parse_file(path.string());
  } catch (const toml::parse_error& e) {
    std::string where = path.string();
    if (e.source().begin.line > 0)
      where += ":" + std::to_string(e.source().begin.line) + ":" +
               std::to_string(e.source().begin.column);
    throw GridInputError(where + ": " + std::string(e.description()));
  }
  return read_grid_spec(table, path);
}

GridSpec grid_spec_for_surface(double length, double depth, int nodes_x, int nodes_y,
                               double line_packing_x, double line_packing_y, const toml::table& surface_curve,
                               const std::filesystem::path& source_file) {
  Echo echo;
  TableReader r(&surface_curve, "domain.surface", source_file, echo.json);
  if (!(length > 0.0) || !(depth > 0.0))
    throw GridInputError(r.where_table() +
                         ": the domain length and depth must be positive for a surface curve");
  if (nodes_x < 3 || nodes_y < 3)
    throw GridInputError(
        r.where_table() +
        ": a surface curve needs at least 3 grid lines in each direction, got nodes_x = " +
        std::to_string(nodes_x) + ", nodes_y = " + std::to_string(nodes_y));
  BoundaryCurve surface;
  try {
    surface = as_grid_input_error([&] { return read_curve(r, length / double(nodes_x - 1)); });
  } catch (const GridInputError& e) {
    throw GridInputError(name_the_scenario_file(e.what(), source_file));
  }
  if (surface.start().x > surface.end().x) surface = surface.reversed();
  check_surface_spans_domain(r, surface, length, depth);
  GridSpec spec;
  spec.nodes_x = nodes_x;
  spec.nodes_y = nodes_y;
  spec.line_packing_x = line_packing_x;
  spec.line_packing_y = line_packing_y;
  spec.source_file = source_file;
  const Point2 a = surface.start(), b = surface.end();
  const Point2 bottom_rear{0.0, depth}, bottom_front{length, depth};
  spec.domain = assemble(surface, BoundaryCurve::line(b, bottom_front),
                         BoundaryCurve::line(bottom_rear, bottom_front),
                         BoundaryCurve::line(a, bottom_rear), r);
  return spec;
}

BoundaryCurve runway_surface_curve(double element_length, double runway_end, const toml::table& surface_curve,
                                   const std::filesystem::path& source_file) {
  Echo echo;
  TableReader r(&surface_curve, "domain.surface", source_file, echo.json);
  BoundaryCurve surface;
  try {
    surface = as_grid_input_error([&] { return read_curve(r, element_length); });
  } catch (const GridInputError& e) {
    throw GridInputError(name_the_scenario_file(e.what(), source_file));
  }
  if (surface.start().x > surface.end().x) surface = surface.reversed();
  const Point2 a = surface.start(), b = surface.end();
  const double tol = 1e-9 * std::max(runway_end, 1.0);
  if (std::abs(a.x) > tol || b.x < runway_end - tol) {
    std::ostringstream found;
    found << "(" << a.x << ", " << a.y << ") to (" << b.x << ", " << b.y << ")";
    throw GridInputError(r.where_table() + ": expected a runway surface from x = 0 to at least x = " +
                         std::to_string(runway_end) +
                         " m (domain.length + domain.runway_length) with follow_wheel = true, found one from " +
                         found.str());
  }
  return surface;
}

GridResult generate_grid(const GridSpec& spec) {
  GridResult out;
  RelaxationResult relaxed;
  try {
    const OrthogonalGrid initial(spec.domain, spec.nodes_x, spec.nodes_y, spec.line_packing_x,
                                 spec.line_packing_y);
    relaxed = relax_grid(initial, spec.relaxation);
  } catch (const std::invalid_argument& e) {
    throw GridInputError(spec.source_file.string() + ": " + e.what());
  }
  out.mesh = std::move(relaxed.mesh);
  out.converged = relaxed.converged;
  out.iterations = relaxed.iterations;
  out.final_change = relaxed.final_change;
  out.final_residual = relaxed.final_residual;
  out.scale_factor = relaxed.scale_factor;
  out.damping = relaxed.damping;
  out.estimation_iterations = relaxed.estimation_iterations;
  out.message = relaxed.message;
  out.quality = measure_grid_quality(out.mesh);
  return out;
}

}  // namespace wheelsoil
