#pragma once
// Reading the keys of the registered component that a scenario section chooses (the soil model
// that `soil.model` names, the friction law that `contact.law` names) from that section.
#include <string>
#include <vector>

#include "parameters/component_info.hpp"
#include "scenario/table_reader.hpp"

namespace wheelsoil {

// Reads every key of `chosen` from `reader` (checked, converted to SI and echoed like any key)
// and refuses the keys that only other components of `all` read, naming the components that do.
// `selector` is the key of the section that chose the component ("model" in [soil]).
ParameterValues read_component_keys(TableReader& reader, const std::string& selector,
                                    const ComponentInfo& chosen,
                                    const std::vector<const ComponentInfo*>& all);

}  // namespace wheelsoil
