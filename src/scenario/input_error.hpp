#pragma once
// Errors in user input (scenario files, --set overrides, grid files): exit status 2 (docs/model.md 12).
// The message names the file, the line, the key, what was expected and what was found.
#include <stdexcept>
#include <string>

namespace wheelsoil {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace wheelsoil
