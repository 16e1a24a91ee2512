#pragma once
// The range a value of a parameter must lie in (a scenario key, a component's key), with the text
// that messages show for it.
#include <string>

namespace wheelsoil {

struct Range {
  double min = -1e300, max = 1e300;
  bool min_inclusive = true, max_inclusive = true;
  static Range positive() { return {0.0, 1e300, false, true}; }
  static Range non_negative() { return {0.0, 1e300, true, true}; }
  static Range closed(double lo, double hi) { return {lo, hi, true, true}; }
  bool contains(double v) const;
  std::string describe() const;
};

}  // namespace wheelsoil
