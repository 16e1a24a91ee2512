#include "parameters/value_range.hpp"

#include <cmath>
#include <sstream>

namespace wheelsoil {

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  const bool lo = min_inclusive ? v >= min : v > min;
  const bool hi = max_inclusive ? v <= max : v < max;
  return lo && hi;
}

std::string Range::describe() const {
  std::ostringstream s;
  s.precision(6);
  const bool has_min = min > -1e299, has_max = max < 1e299;
  if (has_min && has_max)
    s << "in " << (min_inclusive ? "[" : "(") << min << ", " << max << (max_inclusive ? "]" : ")");
  else if (has_min)
    s << (min_inclusive ? ">= " : "> ") << min;
  else if (has_max)
    s << (max_inclusive ? "<= " : "< ") << max;
  else
    s << "finite";
  return s.str();
}

}  // namespace wheelsoil
