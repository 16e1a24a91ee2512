#pragma once
// One scenario key that a registered component (a constitutive model, a friction law) reads:
// its name in the component's table, the dimension its value must have (for the units parser),
// its default, the range it must lie in and a one-line description for the documentation.
#include <string>
#include <vector>

#include "parameters/units.hpp"
#include "parameters/value_range.hpp"

namespace wheelsoil {

struct ParameterKey {
  std::string name;                                 // key in the scenario table, e.g. "E2"
  Dimension dimension = dimensions::dimensionless;  // of the value
  double fallback = 0.0;                            // the default, SI
  Range range{};                                    // of the SI value
  std::string doc;                                  // one line: what the value is
  // Words accepted instead of a quantity (e.g. "isotropic" for a shear modulus that follows
  // from the other moduli); empty: a quantity only.
  std::vector<std::string> words{};
  // The default is this word of `words` (e.g. "apex" for a value that follows from other keys),
  // not `fallback`; empty: `fallback`.
  std::string default_word{};
  // Only a word of `words` is accepted (a choice such as a cone's match), no quantity.
  bool words_only = false;
  // The unit of a plain number (e.g. "deg" with plain_factor pi/180 for an angle in degrees);
  // nullptr: SI. Defaults are documented in this unit.
  const char* plain_unit = nullptr;
  double plain_factor = 1.0;
};

}  // namespace wheelsoil
