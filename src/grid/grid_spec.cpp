#include "grid/grid_spec.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <string_view>
#include <vector>

namespace wheelsoil {

namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// " (did you mean 'x'?)" for the closest candidate within a few edits, else "".
std::string did_you_mean(std::string_view word,
                         std::initializer_list<std::string_view> candidates) {
  std::string_view best;
  std::size_t best_distance = 1000;
  for (std::string_view c : candidates)
    if (const std::size_t d = edit_distance(word, c); d < best_distance)
      best = c, best_distance = d;
  if (best.empty() || best_distance > std::max<std::size_t>(2, word.size() / 3)) return "";
  return " (did you mean '" + std::string(best) + "'?)";
}

std::string describe_value(const toml::node& node) {
  std::ostringstream s;
  if (auto v = node.as_string())
    s << "string \"" << v->get() << "\"";
  else if (auto i = node.as_integer())
    s << "integer " << i->get();
  else if (auto f = node.as_floating_point())
    s << "float " << f->get();
  else if (auto b = node.as_boolean())
    s << "boolean " << (b->get() ? "true" : "false");
  else if (auto a = node.as_array())
    s << "an array of " << a->size() << " element" << (a->size() == 1 ? "" : "s");
  else if (node.is_table())
    s << "a table";
  else
    s << node.type();
  return s.str();
}

// Reads one table of a TOML document with messages "file:line: key: expected ..., found ...".
class TableReader {
 public:
  TableReader(const toml::table& table, std::string prefix, const std::filesystem::path& file)
      : table_(table), prefix_(std::move(prefix)), file_(file) {}

  [[noreturn]] void fail(const toml::node* node, std::string_view key,
                         const std::string& what) const {
    std::string where = file_.string();
    const auto line = node ? node->source().begin.line : table_.source().begin.line;
    if (line > 0) where += ":" + std::to_string(line);
    throw GridInputError(where + ": " + full_key(key) + ": " + what);
  }
  [[noreturn]] void fail_expected(const toml::node& node, std::string_view key,
                                  const std::string& expected) const {
    fail(&node, key, "expected " + expected + ", found " + describe_value(node));
  }

  std::string full_key(std::string_view key) const {
    if (key.empty()) return "[" + prefix_ + "]";
    return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
  }

  void refuse_unknown_keys(std::initializer_list<std::string_view> allowed) const {
    for (auto&& [key, node] : table_) {
      const std::string_view name = key.str();
      if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) continue;
      std::string list;
      for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      fail(&node, name,
           "unknown key" + did_you_mean(name, allowed) + "; the keys here are " + list);
    }
  }

  const toml::node* find(std::string_view key) const { return table_.get(key); }
  bool has(std::string_view key) const { return find(key) != nullptr; }

  const toml::node& require(std::string_view key, const std::string& expected) const {
    if (const toml::node* n = find(key)) return *n;
    fail(nullptr, key, "missing; expected " + expected);
  }

  double number(std::string_view key, std::optional<double> fallback = std::nullopt) const {
    const toml::node* n = fallback ? find(key) : &require(key, "a number");
    if (!n) return *fallback;
    if (!n->is_number()) fail_expected(*n, key, "a number");
    const double v = n->value<double>().value_or(0.0);
    if (!std::isfinite(v)) fail_expected(*n, key, "a finite number");
    return v;
  }

  int integer(std::string_view key, int fallback) const {
    const toml::node* n = find(key);
    if (!n) return fallback;
    if (!n->is_integer()) fail_expected(*n, key, "an integer");
    const std::int64_t v = n->as_integer()->get();
    if (v < -2147483647 || v > 2147483647) fail_expected(*n, key, "an integer of moderate size");
    return int(v);
  }

  std::string string(std::string_view key,
                     std::optional<std::string> fallback = std::nullopt) const {
    const toml::node* n = fallback ? find(key) : &require(key, "a string");
    if (!n) return *fallback;
    if (!n->is_string()) fail_expected(*n, key, "a string");
    return n->as_string()->get();
  }

  static std::optional<Point2> as_point(const toml::node& node) {
    const toml::array* a = node.as_array();
    if (!a || a->size() != 2 || !(*a)[0].is_number() || !(*a)[1].is_number()) return std::nullopt;
    Point2 p{(*a)[0].value<double>().value_or(0.0), (*a)[1].value<double>().value_or(0.0)};
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return std::nullopt;
    return p;
  }

  Point2 point(std::string_view key) const {
    const toml::node& n = require(key, "a point [x, y]");
    if (auto p = as_point(n)) return *p;
    fail_expected(n, key, "a point [x, y] of two numbers");
  }

  std::vector<Point2> points(std::string_view key) const {
    const toml::node& n = require(key, "a list of points [[x, y], ...]");
    const toml::array* a = n.as_array();
    if (!a) fail_expected(n, key, "a list of points [[x, y], ...]");
    std::vector<Point2> out;
    for (const toml::node& item : *a) {
      const auto p = as_point(item);
      if (!p)
        fail(&item, key,
             "expected point " + std::to_string(out.size()) + " as [x, y] of two numbers, found " +
                 describe_value(item));
      out.push_back(*p);
    }
    return out;
  }

  const toml::table* subtable(std::string_view key) const {
    const toml::node* n = find(key);
    if (!n) return nullptr;
    if (!n->is_table()) fail_expected(*n, key, "a table [" + full_key(key) + "]");
    return n->as_table();
  }

  const toml::table& table() const { return table_; }
  const std::filesystem::path& file() const { return file_; }

 private:
  const toml::table& table_;
  std::string prefix_;
  const std::filesystem::path& file_;
};

BoundaryCurve read_curve(const TableReader& r) {
  const std::string type = r.string("type");
  try {
    if (type == "line") {
      r.refuse_unknown_keys({"type", "from", "to"});
      return BoundaryCurve::line(r.point("from"), r.point("to"));
    }
    if (type == "sinusoid") {
      r.refuse_unknown_keys({"type", "from", "to", "amplitude", "waves"});
      return BoundaryCurve::sinusoid(r.point("from"), r.point("to"), r.number("amplitude"),
                                     r.number("waves"));
    }
    if (type == "arc") {
      r.refuse_unknown_keys({"type", "center", "radius", "from_deg", "to_deg"});
      const double radius = r.number("radius");
      if (!(radius > 0.0))
        r.fail_expected(r.require("radius", ""), "radius", "a positive radius (m)");
      return BoundaryCurve::arc(r.point("center"), radius, r.number("from_deg"),
                                r.number("to_deg"));
    }
    if (type == "polyline") {
      r.refuse_unknown_keys({"type", "points"});
      const std::vector<Point2> pts = r.points("points");
      if (pts.size() < 2) r.fail_expected(r.require("points", ""), "points", "at least 2 points");
      return BoundaryCurve::polyline(pts);
    }
    if (type == "profile") {
      r.refuse_unknown_keys({"type", "file"});
      std::filesystem::path file = r.string("file");
      if (file.is_relative()) file = r.file().parent_path() / file;
      try {
        return BoundaryCurve::profile(file);
      } catch (const std::runtime_error& e) {
        r.fail(r.find("file"), "file", e.what());
      }
    }
  } catch (const std::invalid_argument& e) {
    r.fail(nullptr, "type", std::string(e.what()));
  }
  const toml::node& n = r.require("type", "");
  r.fail(&n, "type",
         "expected one of \"line\", \"sinusoid\", \"arc\", \"polyline\", \"profile\", found " +
             describe_value(n) +
             did_you_mean(type, {"line", "sinusoid", "arc", "polyline", "profile"}));
}

RelaxationSettings read_relaxation(const TableReader& r) {
  r.refuse_unknown_keys({"method", "tolerance", "alpha", "dt", "max_iterations", "damping"});
  RelaxationSettings s;
  const std::string method = r.string("method", std::string("kinetic"));
  if (method == "kinetic")
    s.method = RelaxationMethod::kinetic;
  else if (method == "critical-cycle")
    s.method = RelaxationMethod::critical_cycle;
  else if (method == "critical-energy")
    s.method = RelaxationMethod::critical_energy;
  else if (method == "damped")
    s.method = RelaxationMethod::damped;
  else
    r.fail_expected(
        *r.find("method"), "method",
        "one of \"kinetic\", \"critical-cycle\", \"critical-energy\", \"damped\"" +
            did_you_mean(method, {"kinetic", "critical-cycle", "critical-energy", "damped"}));
  s.tolerance = r.number("tolerance", s.tolerance);
  if (!(s.tolerance > 0.0))
    r.fail_expected(*r.find("tolerance"), "tolerance", "a positive tolerance");
  s.alpha = r.number("alpha", s.alpha);
  if (!(s.alpha >= 1.0))
    r.fail_expected(*r.find("alpha"), "alpha", "alpha >= 1 (stability, (4.85))");
  s.dt = r.number("dt", s.dt);
  if (!(s.dt > 0.0)) r.fail_expected(*r.find("dt"), "dt", "a positive time step");
  s.max_iterations = r.integer("max_iterations", s.max_iterations);
  if (s.max_iterations < 0)
    r.fail_expected(*r.find("max_iterations"), "max_iterations", "an integer >= 0");
  if (s.method == RelaxationMethod::damped) {
    s.damping = r.number("damping");
    if (!(s.damping >= 0.0)) r.fail_expected(*r.find("damping"), "damping", "a damping c/m >= 0");
  } else if (r.has("damping")) {
    r.fail(r.find("damping"), "damping",
           "is only used with method = \"damped\", found method = \"" + method + "\"");
  }
  return s;
}

void read_grid_lines(const TableReader& r, GridSpec& spec) {
  r.refuse_unknown_keys({"nodes_x", "nodes_y", "packing_x", "packing_y"});
  spec.nodes_x = r.integer("nodes_x", spec.nodes_x);
  spec.nodes_y = r.integer("nodes_y", spec.nodes_y);
  if (spec.nodes_x < 3) r.fail_expected(*r.find("nodes_x"), "nodes_x", "at least 3 grid lines");
  if (spec.nodes_y < 3) r.fail_expected(*r.find("nodes_y"), "nodes_y", "at least 3 grid lines");
  spec.packing_x = r.number("packing_x", spec.packing_x);
  spec.packing_y = r.number("packing_y", spec.packing_y);
}

GridDomain assemble(const BoundaryCurve& surface, const BoundaryCurve& front,
                    const BoundaryCurve& bottom, const BoundaryCurve& rear, const TableReader& r,
                    std::string_view where) {
  try {
    return assemble_domain(surface, front, bottom, rear);
  } catch (const std::invalid_argument& e) {
    r.fail(nullptr, where, e.what());
  }
}

}  // namespace

GridSpec read_grid_spec(const toml::table& table, const std::filesystem::path& source_file) {
  const TableReader root(table, "", source_file);
  root.refuse_unknown_keys({"grid", "boundary", "relaxation"});
  GridSpec spec;
  spec.source_file = source_file;
  if (const toml::table* t = root.subtable("grid"))
    read_grid_lines(TableReader(*t, "grid", source_file), spec);
  if (const toml::table* t = root.subtable("relaxation"))
    spec.relaxation = read_relaxation(TableReader(*t, "relaxation", source_file));

  const toml::table* boundary = root.subtable("boundary");
  if (!boundary)
    root.fail(nullptr, "boundary",
              "missing; expected the tables [boundary.surface], [boundary.front], "
              "[boundary.bottom] and [boundary.rear]");
  const TableReader sides(*boundary, "boundary", source_file);
  sides.refuse_unknown_keys({"surface", "front", "bottom", "rear"});
  std::array<BoundaryCurve, 4> curves;
  for (Side s : {Side::surface, Side::front, Side::bottom, Side::rear}) {
    const toml::table* t = sides.subtable(side_name(s));
    if (!t)
      sides.fail(nullptr, side_name(s),
                 "missing; expected a curve table [boundary." + std::string(side_name(s)) + "]");
    curves[std::size_t(s)] =
        read_curve(TableReader(*t, std::string("boundary.") + side_name(s), source_file));
  }
  spec.domain = assemble(curves[0], curves[1], curves[2], curves[3], sides, "");
  return spec;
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
                               double packing_x, double packing_y, const toml::table& surface_curve,
                               const std::filesystem::path& source_file) {
  const TableReader r(surface_curve, "domain.surface", source_file);
  if (!(length > 0.0) || !(depth > 0.0))
    r.fail(nullptr, "", "the domain length and depth must be positive for a surface curve");
  if (nodes_x < 3 || nodes_y < 3)
    r.fail(nullptr, "",
           "a surface curve needs at least 3 grid lines in each direction, got nodes_x = " +
               std::to_string(nodes_x) + ", nodes_y = " + std::to_string(nodes_y));
  BoundaryCurve surface = read_curve(r);
  const double tol = 1e-9 * std::max(length, depth);
  if (surface.start().x > surface.end().x) surface = surface.reversed();
  const Point2 a = surface.start(), b = surface.end();
  std::ostringstream found;
  found << "(" << a.x << ", " << a.y << ") to (" << b.x << ", " << b.y << ")";
  if (std::abs(a.x) > tol || std::abs(b.x - length) > tol)
    r.fail(nullptr, "",
           "expected a surface from x = 0 to x = length = " + std::to_string(length) +
               ", found one from " + found.str());
  if (!(a.y < depth) || !(b.y < depth))
    r.fail(nullptr, "",
           "expected the surface ends above the bottom y = depth = " + std::to_string(depth) +
               ", found " + found.str());
  GridSpec spec;
  spec.nodes_x = nodes_x;
  spec.nodes_y = nodes_y;
  spec.packing_x = packing_x;
  spec.packing_y = packing_y;
  spec.source_file = source_file;
  const Point2 bottom_rear{0.0, depth}, bottom_front{length, depth};
  spec.domain = assemble(surface, BoundaryCurve::line(b, bottom_front),
                         BoundaryCurve::line(bottom_rear, bottom_front),
                         BoundaryCurve::line(a, bottom_rear), r, "");
  return spec;
}

GridResult generate_grid(const GridSpec& spec) {
  GridResult out;
  RelaxationResult relaxed;
  try {
    const OrthogonalGrid initial(spec.domain, spec.nodes_x, spec.nodes_y, spec.packing_x,
                                 spec.packing_y);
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
