#pragma once
// Running the `wheelsoil` program from tests and reading the files it writes.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace wheelsoil::testing {

// Runs WHEELSOIL_BINARY with `arguments` (a shell word list), output discarded; its exit status,
// or -1 when it did not exit normally.
inline int run_wheelsoil(const std::string& arguments) {
  const std::string command = std::string(WHEELSOIL_BINARY) + " " + arguments + " > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The bytes of a file ("" when it cannot be read).
inline std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Times of the DataSet entries of a fields.pvd.
inline std::vector<double> pvd_times(const std::filesystem::path& file) {
  const std::string text = read_file(file);
  const std::regex entry("timestep=\"([^\"]+)\"");
  std::vector<double> times;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), entry); it != std::sregex_iterator(); ++it)
    times.push_back(std::stod((*it)[1].str()));
  return times;
}

}  // namespace wheelsoil::testing
