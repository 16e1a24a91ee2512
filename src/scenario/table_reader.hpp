#pragma once
// Checked reading of one TOML table of a scenario: every value is converted to SI (with units,
// docs/model.md 9), range-checked, echoed into a JSON object, and keys that are never read are refused
// with a "did you mean" hint.
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "scenario/input_error.hpp"
#include "parameters/units.hpp"
#include "parameters/value_range.hpp"

namespace wheelsoil {

class TableReader {
 public:
  // `table` may be null (section absent): then every key takes its default. `name` is the dotted
  // section name ("" for the root), `echo` the JSON object that receives the SI values.
  TableReader(const toml::table* table, std::string name, std::filesystem::path file, nlohmann::json& echo);

  // A physical quantity: a number in `plain_unit` (SI unless told, e.g. deg) or a string with a
  // unit of dimension `dim`. Echoed in SI.
  double quantity(const std::string& key, Dimension dim, double fallback, Range range = {},
                  const char* plain_unit = nullptr, double plain_factor = 1.0);
  std::optional<double> optional_quantity(const std::string& key, Dimension dim, Range range = {},
                                          const char* plain_unit = nullptr, double plain_factor = 1.0);
  // [x, y] pair of quantities.
  std::array<double, 2> pair(const std::string& key, Dimension dim, std::array<double, 2> fallback);
  // List of [x, y] points of lengths.
  std::vector<std::array<double, 2>> points(const std::string& key);
  // List of [a, b] pairs of quantities, a of dimension `first` and b of `second` (the [t, p]
  // points of a load history); `shape` names a pair in messages ("[t, p]"). Echoed in SI.
  std::vector<std::array<double, 2>> pairs(const std::string& key, Dimension first,
                                           Dimension second, const std::string& shape);
  // List of quantities.
  std::vector<double> quantities(const std::string& key, Dimension dim, Range range = {});
  long long integer(const std::string& key, long long fallback, long long min, long long max);
  std::optional<long long> optional_integer(const std::string& key, long long min, long long max);
  bool boolean(const std::string& key, bool fallback);
  std::string word(const std::string& key, const std::string& fallback,
                   const std::vector<std::string>& allowed);
  std::optional<std::string> optional_string(const std::string& key);

  // The string value of `key` if it is a string ("" otherwise); does not mark the key as read.
  std::string optional_string_if(const std::string& key) const;
  // Records the SI unit of every quantity read from now on into `units`, by its dotted key
  // ("wheel.radius" -> "m"; `wheelsoil info`); the sink is passed on with units_sink().
  void record_units(std::map<std::string, std::string>* units) { units_ = units; }
  std::map<std::string, std::string>* units_sink() const { return units_; }
  // Echoes a value that was derived rather than read (e.g. a default computed from others).
  void echo_value(const std::string& key, nlohmann::json value) { echo_[key] = std::move(value); }
  // The same for a quantity of dimension `dim`, whose unit is recorded.
  void echo_quantity(const std::string& key, nlohmann::json value, const Dimension& dim) {
    echo_[key] = std::move(value);
    record_unit(key, dim);
  }
  bool has(const std::string& key) const;
  const toml::table* sub_table(const std::string& key);  // marks the key as known
  void mark_known(const std::string& key) { known_.insert(key); }
  // Refuses every key of the table that no call above asked for.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& expected, const std::string& found) const;
  std::string where(const std::string& key) const;  // "file:line: [section] key"
  const std::filesystem::path& file() const { return file_; }
  // The dotted section name ("" for the root; "wheels[2]" for the second table of [[wheels]]).
  const std::string& name() const { return name_; }

 private:
  const toml::node* node(const std::string& key);
  double to_si(const std::string& key, const toml::node& n, Dimension dim, const char* plain_unit, double plain_factor);
  void check_range(const std::string& key, double v, Range range, const toml::node* n,
                   const char* plain_unit = nullptr, double plain_factor = 1.0) const;
  std::string display_key(const std::string& key) const;
  void record_unit(const std::string& key, const Dimension& dim);

  const toml::table* table_;
  std::string name_;
  std::filesystem::path file_;
  nlohmann::json& echo_;
  std::set<std::string> known_;
  std::map<std::string, std::string>* units_ = nullptr;

 public:
  // "file:line: [section]" ("the top level" for the root), for messages about a whole table
  // rather than one of its keys.
  std::string where_table() const;
};

// Levenshtein distance, for "did you mean" hints.
std::size_t edit_distance(const std::string& a, const std::string& b);
// A value of dimension `dim` written with a unit ("13.9 deg" for an angle), the example that
// messages about such a key show.
std::string unit_example(Dimension dim);
// Text of a TOML node as the user wrote it (strings quoted), for "found ..." in messages.
std::string describe_node(const toml::node& n);

}  // namespace wheelsoil
