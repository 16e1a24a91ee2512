#pragma once
// One scenario key that a registered component (a constitutive model, a friction law) reads:
// its name in the component's table, the dimension its value must have (for the units parser),
// its default, the range it must lie in and a one-line description for the documentation.
#include <string>
#include <vector>

#include "scenario/table_reader.hpp"
#include "scenario/units.hpp"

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
};

}  // namespace wheelsoil
