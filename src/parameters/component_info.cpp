#include "parameters/component_info.hpp"

#include <stdexcept>

namespace wheelsoil {

const ParameterKey* ComponentInfo::find_key(const std::string& key) const {
  for (const ParameterKey& k : keys)
    if (k.name == key) return &k;
  return nullptr;
}

ParameterValues with_defaults(const ComponentInfo& component, const ParameterValues& given) {
  for (const auto& [key, value] : given.entries())
    if (!component.find_key(key))
      throw std::invalid_argument("'" + component.name + "' has no parameter '" + key + "'");
  ParameterValues out = given;
  for (const ParameterKey& k : component.keys)
    if (!out.contains(k.name)) out.set_number(k.name, k.fallback);
  return out;
}

}  // namespace wheelsoil
