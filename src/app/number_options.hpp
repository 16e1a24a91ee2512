#pragma once
// Checks of numeric command-line options whose failure is one readable line, e.g.
// "--threads: expected a positive integer; found 0" (model.md 12: bad input exits with 2).
#include <CLI/CLI.hpp>

namespace wheelsoil::app {

// A whole number >= 1 (thread and job counts).
CLI::Validator positive_integer();
// A finite number > 0 (scale factors).
CLI::Validator positive_number();

}  // namespace wheelsoil::app
