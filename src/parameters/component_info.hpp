#pragma once
// What the registries know of one interchangeable part of a run (a constitutive model, a friction
// law, a boundary type): its name in scenario files, a one-line description and the keys it
// reads from its scenario table.
#include <string>
#include <vector>

#include "parameters/parameter_key.hpp"
#include "parameters/parameter_values.hpp"

namespace wheelsoil {

struct ComponentInfo {
  std::string name;                  // e.g. "sls" (soil.model = "sls")
  std::string doc;                   // one line, for `wheelsoil info` and docs/scenario.md
  std::vector<ParameterKey> keys{};  // in the order the documentation lists them
  const ParameterKey* find_key(const std::string& key) const;
};

// `given` completed with the defaults of the keys it lacks. Throws std::invalid_argument for a
// value of a key that `component` does not have.
ParameterValues with_defaults(const ComponentInfo& component, const ParameterValues& given);

}  // namespace wheelsoil
