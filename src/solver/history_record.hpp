#pragma once
// One row of the time history as named columns, filled by every part of the system that exists
// (the soil, each body, each coupling). Columns carry a role so that the energy balance is summed
// from whatever parts a run has:
//   supplied = sum(external work) + kinetic energy at t = 0,
//   accounted = sum(kinetic) + sum(internal) + sum(dissipated),
// each sum in column order (deterministic).
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace wheelsoil {

enum class ColumnRole { state, kinetic, internal, external_work, dissipated };

struct HistoryColumn {
  const char* name;  // a static string (no allocation in the time loop)
  double value;
  bool integer = false;  // written as an integer
  ColumnRole role = ColumnRole::state;
  // The instance of the part that added it ("wheel2." of a named wheel, "" otherwise): the
  // column's name in history.csv is prefix + name. A string the part owns for its life.
  const char* prefix = "";
  std::string full_name() const { return std::string(prefix) + name; }
  // Whether prefix + name is `full` (no allocation).
  bool is(std::string_view full) const {
    const std::string_view p(prefix);
    return full.size() >= p.size() && full.substr(0, p.size()) == p && full.substr(p.size()) == name;
  }
};

// The sections of a row, in the order of history.csv: the state of bodies and couplings first,
// then the energies grouped as the model's balance reads them.
enum class HistorySection { state, kinetic, internal, losses, late_losses };

class HistoryRecord {
 public:
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  void clear(double time) {
    time_ = time;
    columns_.clear();
    prefix_ = "";
  }
  // The prefix of the columns added from now on (HistorySource::history_prefix of the part that
  // adds them).
  void set_prefix(const char* prefix) { prefix_ = prefix; }
  double time() const { return time_; }
  void add(const char* name, double value, ColumnRole role = ColumnRole::state) {
    columns_.push_back({name, value, false, role, prefix_});
  }
  void add_integer(const char* name, int value) {
    columns_.push_back({name, double(value), true, ColumnRole::state, prefix_});
  }
  const std::vector<HistoryColumn>& columns() const { return columns_; }
  // The value of the column `name`, NaN when the run has none.
  double value(std::string_view name) const {
    for (const HistoryColumn& c : columns_)
      if (c.is(name)) return c.value;
    return nan;
  }
  // The value of the column `name` of the instance `prefix` (prefix + name), NaN when none.
  double value(std::string_view prefix, std::string_view name) const {
    for (const HistoryColumn& c : columns_)
      if (prefix == c.prefix && name == c.name) return c.value;
    return nan;
  }
  // Sets the value of an existing column (a crafted row, in the tests of the run guards); throws
  // std::out_of_range when the record has no such column.
  void set(std::string_view name, double value) {
    for (HistoryColumn& c : columns_)
      if (c.is(name)) {
        c.value = value;
        return;
      }
    throw std::out_of_range("the history record has no column " + std::string(name));
  }
  bool has(std::string_view name) const {
    for (const HistoryColumn& c : columns_)
      if (c.is(name)) return true;
    return false;
  }
  double total(ColumnRole role) const {
    double sum = 0.0;
    for (const HistoryColumn& c : columns_)
      if (c.role == role) sum += c.value;
    return sum;
  }
  // Energy supplied minus energy accounted for, J per unit width.
  double energy_residual(double initial_kinetic) const {
    double accounted = 0.0;
    for (const HistoryColumn& c : columns_)
      if (c.role != ColumnRole::state && c.role != ColumnRole::external_work) accounted += c.value;
    return total(ColumnRole::external_work) + initial_kinetic - accounted;
  }

 private:
  double time_ = 0.0;
  std::vector<HistoryColumn> columns_;
  const char* prefix_ = "";
};

// A part of the system that reports history columns: it adds its columns of `section` (none
// when it has none there). The work of its external forces is not a column of its own: the
// history has one `work_external`, the sum over the parts.
class HistorySource {
 public:
  virtual ~HistorySource() = default;
  virtual void add_history(HistorySection section, HistoryRecord& record) const = 0;
  // Work of the external forces on this part since t = 0, J per unit width.
  virtual double external_work() const { return 0.0; }
  // The prefix of its history columns: "NAME." for a part of a named instance (a wheel of
  // [[wheels]], its gear and contact), "" otherwise. Owned by the part.
  virtual const char* history_prefix() const { return ""; }
};

}  // namespace wheelsoil
