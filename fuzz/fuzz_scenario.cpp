// libFuzzer target for the scenario reader and the unit parser. The input bytes are
// read as TOML scenario text (parse_scenario) and as a quantity with a unit (parse_quantity).
// The readers may only reject bad input with their documented errors -- InputError,
// std::invalid_argument, CheckpointError; any other exception, a crash or a sanitizer report is a
// bug. A crash found here becomes a regression test in tests/scenario/test_fuzz_regressions.cpp.
//
//   cmake -S . -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DWHEELSOIL_FUZZ=ON -DWHEELSOIL_BENCHMARKS=OFF
//   cmake --build build/fuzz && bash scripts/fuzz.sh 60
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "scenario/input_error.hpp"
#include "scenario/scenario.hpp"
#include "parameters/units.hpp"
#include "solver/state_archive.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)wheelsoil::parse_scenario(text, "fuzz.toml");
  } catch (const wheelsoil::InputError&) {
  } catch (const std::invalid_argument&) {
  } catch (const wheelsoil::CheckpointError&) {
  }
  try {
    (void)wheelsoil::parse_quantity(std::string_view(text));
  } catch (const wheelsoil::InputError&) {
  } catch (const std::invalid_argument&) {
  } catch (const wheelsoil::CheckpointError&) {
  }
  return 0;
}
