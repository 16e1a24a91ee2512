#include "scenario/scenario.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string_view>

#include "boundary/firm_base.hpp"
#include "mesh/grid_quality.hpp"
#include "mesh/mesh_refinement.hpp"
#include "scenario/component_keys_reader.hpp"
#include "scenario/table_reader.hpp"
#include "wheel/friction_law.hpp"

namespace wheelsoil {

namespace D = dimensions;

namespace {

void read_meta(TableReader& r, Scenario& s) {
  if (auto t = r.optional_string("title")) s.title = *t;
  r.finish();
}

std::string short_number(double v) {
  std::ostringstream out;
  out << std::setprecision(3) << v;
  return out.str();
}

// The largest fraction of the given packing intensities for which the rectangle's cells pass
// check_grid_cells (the uniform grid, fraction 0, always does), to three digits, rounded down.
double passing_packing_fraction(DomainParameters d) {
  const double beta_x = d.packing_x, beta_y = d.packing_y;
  double pass = 0.0, fail = 1.0;
  for (int k = 0; k < 40; ++k) {
    const double mid = 0.5 * (pass + fail);
    d.packing_x = mid * beta_x;
    d.packing_y = mid * beta_y;
    (check_grid_cells(rectangle_mesh(d)).passes() ? pass : fail) = mid;
  }
  const double largest = std::max(beta_x, beta_y) * pass;
  if (!(largest > 0.0)) return 0.0;
  const double digits = std::pow(10.0, 2.0 - std::floor(std::log10(largest)));
  return std::floor(largest * digits) / digits / std::max(beta_x, beta_y);
}

// Refuses a rectangle whose cells fail check_grid_cells (model.md 6.1), naming the packing key and
// the largest packing that passes.
void check_rectangle(const TableReader& r, const DomainParameters& d) {
  const GridCellCheck check = check_grid_cells(rectangle_mesh(d));
  if (check.passes()) return;
  const double f = passing_packing_fraction(d);
  const bool y = d.packing_y > 0.0;
  const std::string lines = "domain.nodes_x = " + std::to_string(d.nodes_x) +
                            ", domain.nodes_y = " + std::to_string(d.nodes_y) +
                            ", domain.refine = " + std::to_string(d.refine);
  std::ostringstream fix;
  fix << std::setprecision(3) << (y ? "packing_y = " : "packing_x = ")
      << f * (y ? d.packing_y : d.packing_x);
  if (y && d.packing_x > 0.0) fix << " with packing_x = " << f * d.packing_x;
  r.fail(y ? "packing_y" : "packing_x",
         "a grid without cells below " + short_number(kMinCellSizeRatio) +
             " of the mean cell size, inverted or degenerate (model.md 6.1); with " + lines + ", " +
             fix.str() + " or less gives one",
         check.problem());
}

// domain.follow_wheel and its keys (model.md 2.11): a window of uniform columns.
void read_following_window(TableReader& r, DomainParameters& d) {
  d.follow_wheel = r.boolean("follow_wheel", d.follow_wheel);
  d.runway_length = r.optional_quantity("runway_length", D::length, Range::positive());
  d.window_lead = r.optional_quantity("window_lead", D::length, Range::positive());
  if (!d.follow_wheel) {
    for (const char* key : {"runway_length", "window_lead"})
      if (r.has(key))
        r.fail(key, "domain.follow_wheel = true (a fixed domain ends where its grid ends)", "follow_wheel = false");
    return;
  }
  if (d.grid_file)
    r.fail("follow_wheel", "a rectangle or a [domain.surface] with follow_wheel = true (entering columns are "
                           "made by the column mesher, model.md 6.5), not a grid file", "domain.grid");
  if (d.packing_x != 0.0)
    r.fail("packing_x", "0 with follow_wheel = true (the window shifts by whole columns of one spacing)",
           std::to_string(d.packing_x));
  if (!d.runway_length)
    r.fail("runway_length", "the travel after which a run with follow_wheel = true ends (length, m)", "none");
  if (!(d.lead() < d.length))
    r.fail(d.window_lead ? "window_lead" : "depth",
           "a window lead (domain.window_lead, default domain.depth) below domain.length = " +
               std::to_string(d.length) + " m, so that the window keeps soil behind the contact patch",
           std::to_string(d.lead()) + " m");
}

void read_domain(TableReader& r, Scenario& s) {
  DomainParameters& d = s.domain;
  d.length = r.quantity("length", D::length, d.length, Range::positive());
  d.depth = r.quantity("depth", D::length, d.depth, Range::positive());
  d.nodes_x = int(r.integer("nodes_x", d.nodes_x, 2, 100000));
  d.nodes_y = int(r.integer("nodes_y", d.nodes_y, 2, 100000));
  d.refine = int(r.integer("refine", d.refine, 1, 1000));
  if (refined_line_count(std::max(d.nodes_x, d.nodes_y), d.refine) > 100000)
    r.fail("refine", "at most 100000 grid lines in each direction after refinement",
           std::to_string(refined_line_count(d.nodes_x, d.refine)) + " x " +
               std::to_string(refined_line_count(d.nodes_y, d.refine)));
  d.packing_x = r.quantity("packing_x", D::dimensionless, d.packing_x, Range::closed(0.0, 100.0));
  d.packing_y = r.quantity("packing_y", D::dimensionless, d.packing_y, Range::closed(0.0, 100.0));
  if (auto g = r.optional_string("grid")) {
    std::filesystem::path p(*g);
    if (p.is_relative() && s.file) p = s.file->parent_path() / p;
    d.grid_file = p;
  }
  if (const toml::table* surface = r.sub_table("surface")) {
    if (d.grid_file)
      r.fail("surface", "either [domain] grid or [domain.surface], not both", "both");
    d.surface_curve = *surface;
    // Echoed into `inputs` like every scenario value (model.md 10).
    std::ostringstream json;
    json << toml::json_formatter{*surface};
    r.echo_value("surface", nlohmann::json::parse(json.str()));
  }
  if (!d.grid_file && !d.surface_curve) check_rectangle(r, d);
  read_following_window(r, d);
  r.finish();
}

void read_soil(TableReader& r, Scenario& s) {
  SoilModelParameters& m = s.soil_model;
  SoilSettings& st = s.soil;
  const ConstitutiveModelRegistry& models = constitutive_models();
  m.model = r.word("model", m.model, models.names());
  st.density = r.quantity("density", D::density, st.density, Range::positive());
  m.values = read_component_keys(r, "model", models.at(m.model, "soil model").info, models.infos());
  try {  // the keys' agreement with each other (their ranges are checked as they are read)
    make_constitutive_model(m);
  } catch (const ParameterError& e) {
    r.fail(e.key, e.expected, e.found);
  }
  st.damping = r.quantity("damping", D::rate, st.damping, Range::non_negative());
  const std::string init = r.word("initial_stress", "geostatic", {"geostatic", "none"});
  st.initial_stress = init == "geostatic" ? InitialStress::geostatic : InitialStress::none;
  st.k0 = r.optional_quantity("k0", D::dimensionless, Range::non_negative());
  r.finish();
}

std::string point_text(std::size_t k, const std::array<double, 2>& point) {
  std::ostringstream out;
  out << std::setprecision(9) << "point " << k + 1 << ", [" << point[0] << ", " << point[1]
      << "] (SI)";
  return out.str();
}

// boundaries.surface_load.history (model.md 4.2): points [t, p], seconds and pascals or strings
// with units, that replace pressure, t_start and t_end. At least two points, so that it is a
// history (a constant is `pressure`); times >= 0 and strictly increasing (a step is t_start and
// t_end, or two close points); pressures finite. A history that starts after t = 0 starts at zero
// pressure: before its first point the load holds that point's pressure (SurfaceLoad::pressure_at),
// which from t = 0 would be a load the user did not write.
std::vector<std::array<double, 2>> read_load_history(TableReader& r) {
  for (const char* key : {"pressure", "t_start", "t_end"})
    if (r.has(key))
      r.fail("history",
             "either history or pressure, t_start and t_end (history replaces pressure, t_start "
             "and t_end; give one or the other)",
             std::string("both history and ") + key);
  const std::vector<std::array<double, 2>> h = r.pairs("history", D::time, D::pressure, "[t, p]");
  if (h.size() < 2)
    r.fail("history", "at least two points [[t, p], ...] (a constant load is `pressure`)",
           std::to_string(h.size()) + (h.size() == 1 ? " point" : " points"));
  for (std::size_t k = 0; k < h.size(); ++k) {
    if (!(std::isfinite(h[k][0]) && h[k][0] >= 0.0))
      r.fail("history", "times t >= 0 s (time from the start of the run)", point_text(k, h[k]));
    if (!std::isfinite(h[k][1])) r.fail("history", "finite pressures p", point_text(k, h[k]));
    if (k > 0 && !(h[k][0] > h[k - 1][0]))
      r.fail("history", "strictly increasing times t",
             point_text(k, h[k]) + " after " + point_text(k - 1, h[k - 1]));
  }
  if (h[0][0] > 0.0 && h[0][1] != 0.0)
    r.fail("history",
           "a first point at t = 0, or at zero pressure (the load holds the first point's pressure "
           "before it: write [0, p] to load from the start, [t, 0] to start later)",
           point_text(0, h[0]));
  return h;
}

BoundaryType read_side(TableReader& r, const char* key, BoundaryType fallback) {
  return parse_boundary_type(r.word(key, to_string(fallback), boundary_types().names()));
}

// boundaries.firm_base_depth (model.md 4.5): a length below y = 0, or "none" (the source's pure
// dashpot); a length only with a transmitting bottom, which takes the default stratum when the key
// is absent.
void read_firm_base(TableReader& r, Scenario& s) {
  BoundaryConditions& b = s.boundaries;
  const char* key = "firm_base_depth";
  const bool transmitting = b[BoundarySide::bottom] == BoundaryType::transmitting;
  if (r.optional_string_if(key) == "none") {  // with any bottom: no springs
    r.mark_known(key);
    r.echo_value(key, "none");
    b.firm_base_depth.reset();
    return;
  }
  if (r.has(key) && !transmitting)
    r.fail(key, "a transmitting bottom (boundaries.bottom = \"transmitting\"), whose dashpots the firm base's "
                "springs act beside, or \"none\"; remove the key for a fixed, roller or free bottom",
           std::string("boundaries.bottom = \"") + to_string(b[BoundarySide::bottom]) + "\"");
  if (!transmitting) return;
  const bool given = r.has(key);
  b.firm_base_depth = r.quantity(key, D::length, kDefaultFirmBaseDepth, Range::positive());
  // A rectangle's bottom is at domain.depth; a grid file's bottom is checked when the soil is built.
  if (s.domain.grid_file || *b.firm_base_depth > s.domain.depth) return;
  const std::string depth = short_number(s.domain.depth) + " m";
  if (given)
    r.fail(key, "a stratum below the domain's bottom (domain.depth = " + depth + "), or \"none\" for the pure dashpot",
           short_number(*b.firm_base_depth) + " m");
  throw InputError(r.where_table() + ": the default firm stratum of a transmitting bottom, " +
                   short_number(kDefaultFirmBaseDepth) + " m down (boundaries.firm_base_depth), is not below the "
                   "domain's bottom (domain.depth = " + depth + "): set boundaries.firm_base_depth below " + depth +
                   ", or \"none\" for the source's pure dashpot, or make the bottom fixed");
}

void read_boundaries(TableReader& r, Scenario& s, nlohmann::json& echo) {
  BoundaryConditions& b = s.boundaries;
  for (BoundarySide side : kAllSides) b[side] = read_side(r, boundary_side_name(side), b[side]);
  b.transmitting = parse_transmitting_form(
      r.word("transmitting", to_string(b.transmitting), transmitting_forms().names()));
  read_firm_base(r, s);
  if (const toml::table* t = r.sub_table("surface_load")) {
    TableReader lr(t, "boundaries.surface_load", r.file(), echo["surface_load"]);
    lr.record_units(r.units_sink());
    SurfaceLoad& l = b.surface_load;
    l.enabled = true;
    if (lr.has("history")) {
      l.history = read_load_history(lr);
    } else {
      l.pressure = lr.quantity("pressure", D::pressure, 0.0);
      l.t_start = lr.quantity("t_start", D::time, 0.0, Range::non_negative());
      l.t_end = lr.quantity("t_end", D::time, 1e30, Range::non_negative());
      if (l.t_end <= l.t_start) lr.fail("t_end", "t_end > t_start", std::to_string(l.t_end));
    }
    l.x_min = lr.quantity("x_min", D::length, -1e30);
    l.x_max = lr.quantity("x_max", D::length, 1e30);
    if (l.x_max <= l.x_min) lr.fail("x_max", "x_max > x_min", std::to_string(l.x_max));
    if (b[BoundarySide::surface] != BoundaryType::free)
      lr.fail(l.history.empty() ? "pressure" : "history",
              "a free surface (boundaries.surface = \"free\") to carry the load",
              std::string("boundaries.surface = \"") + to_string(b[BoundarySide::surface]) + "\"");
    lr.finish();
  }
  r.finish();
}

// The touch-down point: touchdown_x (default 3 ft) or touchdown_node, a node of the unrefined
// grid, so that domain.refine keeps the touch-down position (model.md 6.1, 8).
void read_touchdown(TableReader& r, const DomainParameters& domain, WheelParameters& w) {
  const auto node = r.optional_integer("touchdown_node", 0, domain.nodes_x - 1);
  const auto x = r.optional_quantity("touchdown_x", D::length);
  if (node && x) r.fail("touchdown_x", "either touchdown_node or touchdown_x, not both", "both");
  if (node) {
    w.touchdown_x.reset();
    w.touchdown_node = int(*node) * domain.refine;
    return;
  }
  if (x) {
    w.touchdown_node.reset();
    w.touchdown_x = *x;
    if (*x < 0.0 || *x > domain.length)
      r.fail("touchdown_x", "a point of the surface, in [0, domain.length]",
             std::to_string(*x) + " m");
  } else if (w.touchdown_x) {
    r.echo_quantity("touchdown_x", *w.touchdown_x, D::length);  // the default point, echoed too
  } else if (w.touchdown_node) {
    r.echo_value("touchdown_node", *w.touchdown_node);
  }
}

// The keys of one wheel, of [wheel] or of a table of [[wheels]] (which `finish` then).
void read_wheel_keys(TableReader& r, const DomainParameters& domain, WheelParameters& w) {
  w.enabled = r.boolean("enabled", w.enabled);
  w.radius = r.quantity("radius", D::length, w.radius, Range::positive());
  w.width = r.quantity("width", D::length, w.width, Range::positive());
  w.mass = r.quantity("mass", D::mass, w.mass, Range::positive());
  w.inertia = r.optional_quantity("inertia", D::moment_of_inertia, Range::positive());
  r.echo_quantity("inertia", w.moment_of_inertia(), D::moment_of_inertia);
  w.load = r.pair("load", D::force, w.load);
  w.torque = r.quantity("torque", D::torque, w.torque);
  w.speed = r.quantity("speed", D::velocity, w.speed, Range::non_negative());
  constexpr double kDeg = M_PI / 180.0;
  w.angle_deg = r.quantity("angle", D::angle, w.angle_deg * kDeg,
                           Range::closed(-M_PI / 2, M_PI / 2), "deg", kDeg) /
                kDeg;
  w.omega = r.quantity("omega", D::angular_velocity, w.omega, {}, "rad/s");
  read_touchdown(r, domain, w);
  w.motion = wheel_motion_words().value(r.word("motion", to_string(w.motion), wheel_motion_words().words()));
  if (w.motion == WheelMotion::gear) {
    // The axle force comes from the strut (docs/model.md 5.5).
    if (r.has("load"))
      r.fail("load", "no wheel.load with motion = \"gear\" (the strut carries the axle; set [gear] sprung_mass "
                     "and lift_factor instead)",
             "a load");
    w.load = {0.0, 0.0};
    r.echo_quantity("load", {0.0, 0.0}, D::force);
  }
  w.slip = r.quantity("slip", D::dimensionless, w.slip, Range{-1e3, 1.0, true, false});
}

// A quantity that must be given (no default), in the range.
double required_quantity(TableReader& r, const std::string& key, Dimension dim, Range range, const char* example) {
  const std::optional<double> v = r.optional_quantity(key, dim, range);
  if (!v) r.fail(key, std::string("a value (required with wheel.motion = \"gear\"), e.g. ") + example, "nothing");
  return *v;
}

void read_strut(TableReader& r, StrutParameters& p) {
  p.stroke = required_quantity(r, "stroke", D::length, Range::non_negative(), "\"16 in\"");
  p.piston_area = required_quantity(r, "piston_area", D::area, Range::positive(), "\"0.0284 m^2\"");
  p.air_pressure = required_quantity(r, "air_pressure", D::pressure, Range::non_negative(), "\"1.5 MPa\"");
  p.air_volume = required_quantity(r, "air_volume", D::volume, Range::positive(), "\"17.9 L\"");
  p.polytropic_exponent = r.quantity("polytropic_exponent", D::dimensionless, p.polytropic_exponent,
                                     Range::closed(1.0, 1.4));
  p.orifice_area = required_quantity(r, "orifice_area", D::area, Range::positive(), "\"470 mm^2\"");
  p.discharge_coefficient =
      r.quantity("discharge_coefficient", D::dimensionless, p.discharge_coefficient, Range{0.0, 1.0, false, true});
  p.oil_density = r.quantity("oil_density", D::density, p.oil_density, Range::positive());
  p.hydraulic_area = r.optional_quantity("hydraulic_area", D::area, Range::positive());
  r.echo_quantity("hydraulic_area", p.oil_area(), D::area);
  p.end_stop_stiffness = r.quantity("end_stop_stiffness", D::stiffness, p.end_stop_stiffness, Range::positive());
  if (!(p.air_volume > p.piston_area * p.stroke))
    r.fail("air_volume", "more than piston_area * stroke = " + std::to_string(p.piston_area * p.stroke) +
                             " m^3 (the gas cannot be compressed to nothing)",
           std::to_string(p.air_volume) + " m^3");
  r.finish();
}

// [gear] and [gear.strut] (docs/scenario.md), or a wheel's [wheels.gear]: read only with its
// motion = "gear".
void read_gear(TableReader& r, WheelSpec& spec, nlohmann::json& echo) {
  const WheelMotion motion = spec.wheel.motion;
  if (motion != WheelMotion::gear)
    throw InputError(r.where_table() + " is read only with " + (spec.instance.named() ? "the wheel's" : "wheel.") +
                     "motion = \"gear\"; found motion = \"" + to_string(motion) + "\"");
  GearParameters& g = spec.gear;
  g.sprung_mass = required_quantity(r, "sprung_mass", D::mass, Range::positive(), "\"17000 kg\"");
  g.lift_factor = r.quantity("lift_factor", D::dimensionless, g.lift_factor, Range::closed(0.0, 1.5));
  g.lift_law = lift_law_words().value(r.word("lift_law", lift_law_words().word(g.lift_law), lift_law_words().words()));
  // The horizontal speed at the start, of which a straight-down start (90 deg) keeps round-off.
  const double start_vx = spec.wheel.speed * std::cos(spec.wheel.angle_deg * M_PI / 180.0);
  if (g.lift_law == LiftLaw::speed_squared && !(start_vx > 1e-9 * spec.wheel.speed))
    r.fail("lift_law", "\"constant\" for a wheel that starts without a forward speed (a lift that falls with the "
                       "speed squared is relative to the speed at the start)",
           "\"speed-squared\" with a horizontal speed of " + std::to_string(start_vx) + " m/s at the start");
  g.horizontal_force = r.quantity("horizontal_force", D::force, g.horizontal_force);
  TableReader sr(r.sub_table("strut"), r.name() + ".strut", r.file(), echo["strut"]);
  sr.record_units(r.units_sink());
  read_strut(sr, g.strut);
  r.finish();
}

// The single [wheel] table and, with wheel.motion = "gear", the top-level [gear].
void read_single_wheel(TableReader& top, const toml::table& root, Scenario& s) {
  nlohmann::json& in = s.inputs;
  WheelSpec& spec = s.wheels.front();
  TableReader r(top.sub_table("wheel"), "wheel", top.file(), in["wheel"]);
  r.record_units(top.units_sink());
  read_wheel_keys(r, s.domain, spec.wheel);
  r.finish();
  if (spec.wheel.motion == WheelMotion::gear || root.contains("gear")) {
    TableReader g(top.sub_table("gear"), "gear", top.file(), in["gear"]);
    g.record_units(top.units_sink());
    read_gear(g, spec, in["gear"]);
  }
}

// A wheel's name: a word of letters, digits, '_' and '-' (it prefixes column names and is a key of
// summary.json), not given to another wheel.
void check_wheel_name(TableReader& r, const std::string& name, const std::vector<WheelSpec>& earlier) {
  const bool word = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
  if (!word) r.fail("name", "a word of letters, digits, '_' and '-' (it prefixes the wheel's history columns)",
                    "\"" + name + "\"");
  for (const WheelSpec& w : earlier)
    if (w.instance.name() == name) r.fail("name", "a name no other wheel of [[wheels]] has", "\"" + name + "\" again");
}

// [[wheels]]: one table per wheel, each a [wheel] with a name and its own [wheels.gear].
void read_wheel_array(TableReader& top, const toml::table& root, Scenario& s) {
  top.mark_known("wheels");
  const toml::node& node = *root.get("wheels");
  const toml::array* tables = node.as_array();
  if (root.contains("wheel"))
    throw InputError(top.where("wheel") + ": [wheel] and [[wheels]] together; give one wheel as [wheel] or every "
                     "wheel as a table of [[wheels]]");
  if (root.contains("gear"))
    throw InputError(top.where("gear") + ": a top-level [gear] beside [[wheels]]; each wheel of [[wheels]] takes its "
                     "landing gear as [wheels.gear] after its table");
  if (!tables || tables->empty() || !tables->is_array_of_tables())
    top.fail("wheels", "an array of tables, [[wheels]], with at least one wheel (a single wheel is the table [wheel])",
             describe_node(node));
  nlohmann::json& echo = s.inputs["wheels"] = nlohmann::json::array();
  for (std::size_t k = 0; k < tables->size(); ++k) echo.push_back(nlohmann::json::object());
  s.wheels.clear();
  for (std::size_t k = 0; k < tables->size(); ++k) {
    const std::string label = "wheels[" + std::to_string(k + 1) + "]";
    TableReader r((*tables)[k].as_table(), label, top.file(), echo[k]);
    r.record_units(top.units_sink());
    const std::string name = r.optional_string("name").value_or("wheel" + std::to_string(k + 1));
    check_wheel_name(r, name, s.wheels);
    r.echo_value("name", name);
    WheelSpec spec{InstanceName(name), WheelParameters{}, GearParameters{}};
    read_wheel_keys(r, s.domain, spec.wheel);
    if (spec.wheel.motion == WheelMotion::gear || r.has("gear")) {
      TableReader g(r.sub_table("gear"), label + ".gear", top.file(), echo[k]["gear"]);
      g.record_units(top.units_sink());
      read_gear(g, spec, echo[k]["gear"]);
    }
    r.finish();
    s.wheels.push_back(std::move(spec));
  }
}

void read_contact(TableReader& r, Scenario& s) {
  ContactParameters& c = s.contact;
  const FrictionLawRegistry& laws = friction_laws();
  c.friction_law = r.word("law", c.friction_law, laws.names());
  c.friction_parameters =
      read_component_keys(r, "law", laws.at(c.friction_law, "friction law").info, laws.infos());
  c.centripetal = r.boolean("centripetal", c.centripetal);
  c.max_iterations = int(r.integer("max_iterations", c.max_iterations, 1, 10000));
  r.finish();
}

// solver.mesh_motion and [solver.ale] (model.md 2.10).
void read_mesh_motion(TableReader& r, Scenario& s) {
  SoilSettings& st = s.soil;
  st.mesh_motion = mesh_motion_words().value(
      r.word("mesh_motion", mesh_motion_words().word(st.mesh_motion), mesh_motion_words().words()));
  if (st.mesh_motion == MeshMotion::lagrangian) {
    if (r.has("ale"))
      throw InputError(r.where("ale") + " is read only with solver.mesh_motion = \"ale\"; found \"lagrangian\"");
    return;
  }
  // The remap moves the stress of the current configuration and the mesh with it: a strain measured
  // from the initial mesh (small strain) would count the mesh's motion as strain.
  if (st.kinematics != Kinematics::updated_lagrangian)
    r.fail("mesh_motion", "\"lagrangian\" with solver.kinematics = \"small-strain\" (\"ale\" needs "
           "\"updated-lagrangian\": the small strain is measured from the initial mesh, which the remap leaves)",
           "\"ale\"");
  // The remap moves the velocities an integrator carries; the predictor-corrector carries its
  // accelerations as well.
  if (s.solver.integrator != IntegratorKind::central_difference)
    r.fail("mesh_motion", "\"lagrangian\" with solver.integrator = \"" + std::string(to_string(s.solver.integrator)) +
           "\" (\"ale\" needs \"central-difference\": the remap moves the half-step velocities it carries)", "\"ale\"");
  AleSettings& a = s.solver.ale;
  TableReader ar(r.sub_table("ale"), "solver.ale", r.file(), s.inputs["solver"]["ale"]);
  ar.record_units(r.units_sink());
  a.every = int(ar.integer("every", a.every, 0, 1'000'000'000));
  a.trigger_move = ar.quantity("trigger_move", D::dimensionless, a.trigger_move, Range::closed(0.0, 1.0));
  constexpr double kDeg = M_PI / 180.0;
  a.trigger_angle_deg =
      ar.quantity("trigger_angle", D::angle, a.trigger_angle_deg * kDeg, Range::closed(0.0, M_PI / 2), "deg", kDeg) / kDeg;
  a.max_move = ar.quantity("max_move", D::dimensionless, a.max_move, Range{0.0, 0.5, false, true});
  a.smoother = ar.word("smoother", "laplacian", {"laplacian", "columns"}) == "columns" ? AleSmoother::columns
                                                                                      : AleSmoother::laplacian;
  ar.finish();
}

void read_solver(TableReader& r, Scenario& s) {
  SolverParameters& p = s.solver;
  SoilSettings& st = s.soil;
  p.integrator = parse_integrator_kind(
      r.word("integrator", to_string(p.integrator),
             {"central-difference", "newmark-explicit", "predictor-corrector"}));
  p.beta = r.quantity("beta", D::dimensionless, p.beta, Range::closed(0.0, 0.5));
  p.gamma = r.quantity("gamma", D::dimensionless, p.gamma, Range::closed(0.5, 1.0));
  p.time_step.safety =
      r.quantity("safety", D::dimensionless, p.time_step.safety, Range{0.0, 10.0, false, true});
  if (p.time_step.safety > 1.0)
    s.warnings.push_back(r.where("safety") +
                         ": a safety factor above 1 exceeds the stability limit of "
                         "model.md 2.6; the run will probably become unstable");
  p.time_step.fixed_dt = r.optional_quantity("dt", D::time, Range::positive());
  p.end_time = r.quantity("end_time", D::time, p.end_time, Range::positive());
  p.max_steps = r.integer("max_steps", p.max_steps, 1, 1'000'000'000'000LL);
  st.gravity = r.quantity("gravity", D::acceleration, st.gravity, Range::non_negative());
  // The defaults are SoilSettings' (updated Lagrangian: with small strain the stick zone under a
  // rolling wheel turns the top elements of a fine grid until they collapse, refine 8 of the
  // reference landing, and the mean drag converges to another value; the Flanagan-Belytschko
  // stiffness form, which meets the 10 % rule there: docs/reference-landing.md). The shipped
  // reference scenarios name the source's small strain and Last-Harkness control.
  st.kinematics = kinematics_words().value(r.word("kinematics", kinematics_words().word(st.kinematics),
                                                  kinematics_words().words()));
  st.hourglass =
      hourglass_words().value(r.word("hourglass", hourglass_words().word(st.hourglass), hourglass_words().words()));
  // Its springs act along the element's axes, which turn with the element.
  if (st.hourglass == HourglassControl::assumed_strain && st.kinematics == Kinematics::small_strain)
    r.fail("hourglass", "a control that works with solver.kinematics = \"small-strain\" (\"assumed-strain\" needs "
           "\"updated-lagrangian\": its springs act along the element's axes, which turn with it)",
           "\"assumed-strain\"");
  st.hourglass_strength = r.quantity("hourglass_strength", D::dimensionless,
                                     default_hourglass_strength(st.hourglass), Range::closed(0.0, 1.0));
  st.residual_force = r.boolean("residual_force", st.residual_force);
  read_mesh_motion(r, s);
  r.finish();
}

void read_output(TableReader& r, Scenario& s) {
  OutputParameters& o = s.output;
  if (auto d = r.optional_string("directory")) o.directory = *d;
  o.history_every = int(r.integer("history_every", o.history_every, 1, 1'000'000'000));
  if (r.has("snapshot_times"))
    o.snapshot_times = r.quantities("snapshot_times", D::time, Range::non_negative());
  else
    r.echo_quantity("snapshot_times", o.snapshot_times, D::time);
  o.snapshot_every = r.optional_quantity("snapshot_every", D::time, Range::positive());
  o.plot_time = r.optional_quantity("plot_time", D::time, Range::non_negative());
  o.probes = r.points("probes");
  // A probe outside the rectangle is bad input, refused before the run makes its directory.
  // (Grid files and surface curves: checked when the run starts.)
  if (!s.domain.grid_file && !s.domain.surface_curve) {
    const double tol = 1e-9 * std::max(s.domain.length, s.domain.depth);
    for (std::size_t p = 0; p < o.probes.size(); ++p) {
      const auto [x, y] = o.probes[p];
      if (!(x >= -tol && x <= s.domain.length + tol && y >= -tol && y <= s.domain.depth + tol))
        r.fail("probes",
               "points [x, y] in the domain, 0 <= x <= " + std::to_string(s.domain.length) +
                   ", 0 <= y <= " + std::to_string(s.domain.depth) + " m (y down from the surface)",
               "probe " + std::to_string(p) + " at [" + std::to_string(x) + ", " +
                   std::to_string(y) + "]");
    }
  }
  o.vtk = r.boolean("vtk", o.vtk);
  o.vtk_encoding = r.word("vtk_encoding", "raw", {"raw", "base64"}) == "base64"
                       ? OutputParameters::VtkEncoding::base64
                       : OutputParameters::VtkEncoding::raw;
  o.figures = r.boolean("figures", o.figures);
  r.finish();
}

Scenario read_root(const toml::table& root, Scenario s) {
  nlohmann::json& in = s.inputs;
  const std::filesystem::path file = s.file ? *s.file : std::filesystem::path();
  TableReader top(&root, "", file, in);
  top.record_units(&s.input_units);
  auto section = [&](const char* name) {
    TableReader r(top.sub_table(name), name, file, in[name]);
    r.record_units(&s.input_units);
    return r;
  };
  // The sections in an order their keys can depend on: the domain before the wheel (whose
  // touch-down point is checked against it).
  using SectionReader = void (*)(TableReader&, Scenario&);
  const std::pair<const char*, SectionReader> readers[] = {
      {"meta", read_meta},
      {"domain", read_domain},
      {"soil", read_soil},
      {"boundaries",
       [](TableReader& r, Scenario& sc) { read_boundaries(r, sc, sc.inputs["boundaries"]); }},
      {"wheel", nullptr},  // read below: [wheel] or [[wheels]]
      {"contact", read_contact},
      {"solver", read_solver},
      {"output", read_output}};
  for (const auto& [name, read] : readers) {
    if (std::string_view(name) == "wheel") {  // [wheel] or [[wheels]], with their landing gear
      if (root.contains("wheels")) read_wheel_array(top, root, s);
      else read_single_wheel(top, root, s);
      top.mark_known("gear");
      top.mark_known("wheels");
      continue;
    }
    TableReader r = section(name);
    read(r, s);
  }
  top.finish();
  if (s.output.directory.empty()) s.output.directory = std::filesystem::path("out") / s.name;
  in["meta"]["title"] = s.title;
  in["output"]["directory"] = s.output.directory.string();
  return s;
}

toml::table parse_toml(const std::string& text, const std::string& source_name) {
  try {
    return toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    const auto& src = e.source();
    throw InputError(source_name + ":" + std::to_string(src.begin.line) + ":" +
                     std::to_string(src.begin.column) +
                     ": malformed TOML: " + std::string(e.description()));
  }
}

// Keys that say the same thing in two ways (docs/scenario.md): a scenario gives one of them.
constexpr std::array<std::array<const char*, 2>, 1> kAlternativeKeys{
    {{"wheel.touchdown_x", "wheel.touchdown_node"}}};

// A --set of one of two alternative keys replaces the other one of the file (its table is
// `table`); both given with --set is an error.
void replace_alternative(toml::table& table, const std::string& key, const std::string& source) {
  for (const auto& pair : kAlternativeKeys)
    for (std::size_t k = 0; k < 2; ++k) {
      if (key != pair[k]) continue;
      const std::string other = pair[1 - k];
      const std::string other_name = other.substr(other.rfind('.') + 1);
      const toml::node* given = table.get(other_name);
      if (!given) continue;
      // Values put in by --set carry no file position (TableReader::where).
      if (given->source().begin.line == 0)
        throw InputError(source + ": " + key + " and " + other +
                         " are alternatives; give one of them, not both");
      table.erase(other_name);
    }
}

}  // namespace

void apply_override(toml::table& root, const std::string& assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set " + assignment +
                     ": expected KEY=VALUE with a dotted key such as wheel.radius=0.8");
  const std::string key = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  std::vector<std::string> path;
  for (std::size_t start = 0;;) {
    const std::size_t dot = key.find('.', start);
    path.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (path.back().empty())
      throw InputError("--set " + assignment + ": empty part in the key \"" + key + "\"");
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  // VALUE as a TOML value; a bare word that is not one is a string.
  const std::string source = "--set " + assignment;
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value, source);
  } catch (const toml::parse_error&) {
    std::ostringstream quoted;
    quoted << toml::value<std::string>(value);
    parsed = toml::parse("v = " + quoted.str(), source);
  }
  toml::table* t = &root;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    toml::node* n = t->get(path[k]);
    if (!n) {
      t->insert(path[k], toml::table{});
      n = t->get(path[k]);
    }
    if (!n->is_table())
      throw InputError(source + ": '" + path[k] +
                       "' is a value, not a section, so it cannot hold '" + path[k + 1] + "'");
    t = n->as_table();
  }
  replace_alternative(*t, key, source);
  t->insert_or_assign(path.back(), *parsed.get("v"));
}

Scenario parse_scenario(const std::string& toml_text, const std::string& source_name,
                        const std::vector<std::string>& overrides) {
  toml::table root = parse_toml(toml_text, source_name);
  for (const auto& o : overrides) apply_override(root, o);
  Scenario s;
  s.file = source_name;
  s.name = std::filesystem::path(source_name).stem().string();
  s.overrides = overrides;
  return read_root(root, s);
}

Scenario load_scenario(const std::optional<std::filesystem::path>& file,
                       const std::vector<std::string>& overrides) {
  toml::table root;
  Scenario s;
  if (file) {
    std::ifstream in(*file, std::ios::binary);
    // A directory opens as an empty stream on Linux: refuse it rather than read an empty scenario.
    if (!in || std::filesystem::is_directory(*file))
      throw InputError(file->string() + ": cannot read the scenario file (does it exist?)");
    std::stringstream text;
    text << in.rdbuf();
    root = parse_toml(text.str(), file->string());
    s.file = *file;
    s.name = file->stem().string();
  }
  for (const auto& o : overrides) apply_override(root, o);
  s.overrides = overrides;
  return read_root(root, s);
}

StructuredMesh rectangle_mesh(const DomainParameters& d) {
  const int nodes_x = refined_line_count(d.nodes_x, d.refine);
  const int nodes_y = refined_line_count(d.nodes_y, d.refine);
  return make_rectangular_mesh(d.length, d.depth, nodes_x, nodes_y,
                               packing_per_interval(d.packing_x, nodes_x - 1),
                               packing_per_interval(d.packing_y, nodes_y - 1));
}

}  // namespace wheelsoil
