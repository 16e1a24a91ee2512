#include "parameters/parameter_values.hpp"

#include <stdexcept>

namespace wheelsoil {

double ParameterValues::number(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end()) throw std::invalid_argument("no value for the parameter '" + key + "'");
  if (const double* v = std::get_if<double>(&it->second)) return *v;
  throw std::invalid_argument("the parameter '" + key + "' holds the word \"" +
                              std::get<std::string>(it->second) + "\", not a number");
}

bool ParameterValues::is_word(const std::string& key, std::string_view word) const {
  const auto it = values_.find(key);
  if (it == values_.end()) return false;
  const std::string* w = std::get_if<std::string>(&it->second);
  return w && *w == word;
}

}  // namespace wheelsoil
