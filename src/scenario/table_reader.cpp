#include "scenario/table_reader.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "scenario/quantity_text.hpp"

namespace wheelsoil {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string describe_node(const toml::node& n) {
  std::ostringstream s;
  if (n.is_string()) {
    s << '"' << n.value_or(std::string()) << '"';
  } else if (n.is_table()) {
    s << "a table";
  } else if (n.is_array()) {
    s << "an array " << *n.as_array();
  } else if (n.is_boolean()) {
    s << (n.value_or(false) ? "true" : "false");
  } else if (n.is_integer()) {
    s << n.value_or(0LL);
  } else if (n.is_floating_point()) {
    // A float keeps its decimal point: 45.0 must not read as the integer 45.
    std::ostringstream f;
    f << n.value_or(0.0);
    const std::string text = f.str();
    s << text << (text.find_first_of(".eEin") == std::string::npos ? ".0" : "");
  } else {
    s << "a date or time";
  }
  return s.str();
}

TableReader::TableReader(const toml::table* table, std::string name, std::filesystem::path file,
                         nlohmann::json& echo)
    : table_(table), name_(std::move(name)), file_(std::move(file)), echo_(echo) {}

std::string TableReader::display_key(const std::string& key) const {
  return name_.empty() ? key : name_ + "." + key;
}

void TableReader::record_unit(const std::string& key, const Dimension& dim) {
  if (units_) (*units_)[display_key(key)] = unit_symbol(dim);
}

std::string TableReader::where(const std::string& key) const {
  const toml::node* n = table_ ? table_->get(key) : nullptr;
  const toml::source_region src = n ? n->source() : (table_ ? table_->source() : toml::source_region{});
  // Values given with --set carry no file position (toml++ drops it when a node is copied).
  if (n && src.begin.line == 0) return "--set " + display_key(key);
  std::string file = src.path ? *src.path : file_.string();
  if (file.empty()) file = "<defaults>";
  std::string out = file;
  if (src.begin.line > 0) out += ":" + std::to_string(src.begin.line);
  return out + ": key '" + display_key(key) + "'";
}

void TableReader::fail(const std::string& key, const std::string& expected, const std::string& found) const {
  throw InputError(where(key) + ": expected " + expected + "; found " + found);
}

std::string TableReader::optional_string_if(const std::string& key) const {
  const toml::node* n = table_ ? table_->get(key) : nullptr;
  return n && n->is_string() ? n->value_or(std::string()) : std::string();
}

bool TableReader::has(const std::string& key) const { return table_ && table_->contains(key); }

const toml::node* TableReader::node(const std::string& key) {
  known_.insert(key);
  return table_ ? table_->get(key) : nullptr;
}

const toml::table* TableReader::sub_table(const std::string& key) {
  const toml::node* n = node(key);
  if (!n) return nullptr;
  if (!n->is_table()) fail(key, "a table", describe_node(*n));
  return n->as_table();
}

std::string unit_example(Dimension dim) {
  namespace D = dimensions;
  static const std::vector<std::pair<Dimension, const char*>> examples = {
      {D::length, "23 in"},
      {D::mass, "10 lb"},
      {D::time, "10 ms"},
      {D::rate, "0.7 1/s"},
      {D::velocity, "95 mph"},
      {D::acceleration, "9.81 m/s^2"},
      {D::force, "9300 lbf"},
      {D::pressure, "80 psi"},
      {D::density, "1218 kg/m^3"},
      {D::moment_of_inertia, "0.8 kg*m^2"},
      {D::torque, "500 N*m"},
      {D::angle, "13.9 deg"},
      {D::angular_velocity, "100 rpm"},
  };
  for (const auto& [d, text] : examples)
    if (d == dim) return text;
  return "1 " + dim.describe();
}

double TableReader::to_si(const std::string& key, const toml::node& n, Dimension dim,
                          const char* plain_unit, double plain_factor) {
  const std::string expected =
      dimension_name(dim) + " (a number" +
      (plain_unit ? std::string(" in ") + plain_unit : std::string(" in SI units")) +
      ", or a string with a unit such as \"" + unit_example(dim) + "\")";
  if (n.is_integer() || n.is_floating_point()) return n.value_or(0.0) * plain_factor;
  if (!n.is_string()) fail(key, expected, describe_node(n));
  Quantity q{};
  try {
    q = parse_quantity(n.value_or(std::string()));
  } catch (const std::invalid_argument& e) {
    fail(key, expected, describe_node(n) + " (" + e.what() + ")");
  }
  if (q.dimension == dimensions::dimensionless && dim != dimensions::dimensionless)
    return q.value_si * plain_factor;  // "12.5" as a string: a plain number
  if (!(q.dimension == dim))
    fail(key, expected, describe_node(n) + ", which is " + dimension_name(q.dimension));
  return q.value_si;
}

void TableReader::check_range(const std::string& key, double v, Range range, const toml::node* n,
                              const char* plain_unit, double plain_factor) const {
  if (range.contains(v)) return;
  std::ostringstream found;
  found.precision(8);
  if (plain_unit) {  // range and value in the unit of the key's plain numbers (e.g. degrees)
    if (range.min > -1e299) range.min /= plain_factor;
    if (range.max < 1e299) range.max /= plain_factor;
    found << v / plain_factor << " " << plain_unit;
  } else {
    found << v << " (SI)";
  }
  if (n) found << ", written " << describe_node(*n);
  fail(key, "a value " + range.describe() + (plain_unit ? std::string(" ") + plain_unit : ""),
       found.str());
}

double TableReader::quantity(const std::string& key, Dimension dim, double fallback, Range range,
                             const char* plain_unit, double plain_factor) {
  const auto v = optional_quantity(key, dim, range, plain_unit, plain_factor);
  if (v) return *v;
  echo_[key] = fallback;
  record_unit(key, dim);
  return fallback;
}

std::optional<double> TableReader::optional_quantity(const std::string& key, Dimension dim, Range range,
                                                     const char* plain_unit, double plain_factor) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  const double v = to_si(key, *n, dim, plain_unit, plain_factor);
  check_range(key, v, range, n, plain_unit, plain_factor);
  echo_[key] = v;
  record_unit(key, dim);
  return v;
}

std::array<double, 2> TableReader::pair(const std::string& key, Dimension dim, std::array<double, 2> fallback) {
  const toml::node* n = node(key);
  std::array<double, 2> out = fallback;
  if (n) {
    const toml::array* a = n->as_array();
    if (!a || a->size() != 2) fail(key, "an array of two values [x, y]", describe_node(*n));
    for (std::size_t k = 0; k < 2; ++k) out[k] = to_si(key, *a->get(k), dim, nullptr, 1.0);
  }
  echo_[key] = {out[0], out[1]};
  record_unit(key, dim);
  return out;
}

std::vector<std::array<double, 2>> TableReader::points(const std::string& key) {
  return pairs(key, dimensions::length, dimensions::length, "[x, y]");
}

std::vector<std::array<double, 2>> TableReader::pairs(const std::string& key, Dimension first,
                                                      Dimension second, const std::string& shape) {
  const toml::node* n = node(key);
  std::vector<std::array<double, 2>> out;
  if (n) {
    const toml::array* a = n->as_array();
    if (!a) fail(key, "an array of points [" + shape + ", ...]", describe_node(*n));
    for (const toml::node& p : *a) {
      const toml::array* ab = p.as_array();
      if (!ab || ab->size() != 2) fail(key, "points " + shape + " of two values", describe_node(p));
      out.push_back({to_si(key, *ab->get(0), first, nullptr, 1.0),
                     to_si(key, *ab->get(1), second, nullptr, 1.0)});
    }
  }
  nlohmann::json j = nlohmann::json::array();
  for (const auto& p : out) j.push_back({p[0], p[1]});
  echo_[key] = j;
  if (first == second) record_unit(key, first);
  return out;
}

std::vector<double> TableReader::quantities(const std::string& key, Dimension dim, Range range) {
  const toml::node* n = node(key);
  std::vector<double> out;
  if (n) {
    const toml::array* a = n->as_array();
    if (!a) fail(key, "an array of " + dimension_name(dim) + " values", describe_node(*n));
    for (const toml::node& v : *a) {
      out.push_back(to_si(key, v, dim, nullptr, 1.0));
      check_range(key, out.back(), range, &v);
    }
  }
  echo_[key] = out;
  record_unit(key, dim);
  return out;
}

std::optional<long long> TableReader::optional_integer(const std::string& key, long long min, long long max) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  if (n->is_floating_point()) {
    const double f = n->value_or(0.0);
    const std::string hint =
        std::isfinite(f) && f == std::floor(f) && std::abs(f) < 1e15
            ? "; write it without a decimal point: " + std::to_string((long long)f)
            : "";
    fail(key, "an integer", describe_node(*n) + " (a floating-point number" + hint + ")");
  }
  if (!n->is_integer()) fail(key, "an integer", describe_node(*n));
  const long long v = n->value_or(0LL);
  if (v < min || v > max)
    fail(key, "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]", std::to_string(v));
  echo_[key] = v;
  return v;
}

long long TableReader::integer(const std::string& key, long long fallback, long long min, long long max) {
  const auto v = optional_integer(key, min, max);
  if (v) return *v;
  echo_[key] = fallback;
  return fallback;
}

bool TableReader::boolean(const std::string& key, bool fallback) {
  const toml::node* n = node(key);
  bool v = fallback;
  if (n) {
    if (!n->is_boolean()) fail(key, "true or false", describe_node(*n));
    v = n->value_or(false);
  }
  echo_[key] = v;
  return v;
}

std::optional<std::string> TableReader::optional_string(const std::string& key) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  if (!n->is_string()) fail(key, "a string", describe_node(*n));
  std::string v = n->value_or(std::string());
  echo_[key] = v;
  return v;
}

std::string TableReader::word(const std::string& key, const std::string& fallback,
                              const std::vector<std::string>& allowed) {
  const toml::node* n = node(key);
  std::string v = fallback;
  if (n) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    if (!n->is_string()) fail(key, "one of " + list, describe_node(*n));
    v = n->value_or(std::string());
    if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
      std::string hint;
      for (const auto& a : allowed)
        if (edit_distance(a, v) <= 2) hint = " (did you mean \"" + a + "\"?)";
      fail(key, "one of " + list, describe_node(*n) + hint);
    }
  }
  echo_[key] = v;
  return v;
}

void TableReader::finish() const {
  if (!table_) return;
  for (const auto& [k, n] : *table_) {
    const std::string key(k.str());
    if (known_.count(key)) continue;
    std::string best;
    std::size_t best_d = 1000;
    for (const auto& kn : known_) {
      const std::size_t d = edit_distance(kn, key);
      if (d < best_d) best_d = d, best = kn;
    }
    std::string known_list;
    for (const auto& kn : known_) known_list += (known_list.empty() ? "" : ", ") + kn;
    const std::string hint = (!best.empty() && best_d <= std::max<std::size_t>(2, key.size() / 3))
                                 ? " (did you mean '" + best + "'?)"
                                 : "";
    const toml::source_region src = n.source();
    const std::string location = src.begin.line == 0
                                     ? "--set " + display_key(key)
                                     : (src.path ? *src.path : file_.string()) + ":" + std::to_string(src.begin.line);
    throw InputError(location + ": unknown key '" + display_key(key) +
                     "'" + hint + "; the keys of " + (name_.empty() ? std::string("the top level") : "[" + name_ + "]") +
                     " are: " + known_list);
  }
}

std::string TableReader::where_table() const {
  const toml::source_region src = table_ ? table_->source() : toml::source_region{};
  // A table that only --set made has no line: name the option that made it.
  if (table_ && src.begin.line == 0 && !table_->empty())
    return "--set " + display_key(std::string(table_->cbegin()->first.str())) + ": [" + name_ + "]";
  std::string out = src.path ? *src.path : file_.string();
  if (out.empty()) out = "<defaults>";
  if (src.begin.line > 0) out += ":" + std::to_string(src.begin.line);
  return out + ": " + (name_.empty() ? std::string("the top level") : "[" + name_ + "]");
}

}  // namespace wheelsoil
