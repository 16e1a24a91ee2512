#pragma once
// Running the `wheelsoil` program from tests and keeping what it printed.
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace wheelsoil::testing {

struct ProgramResult {
  int status = -1;     // exit status, -1 when the program did not exit normally
  std::string output;  // standard output and standard error, interleaved
};

// Runs `environment` (assignments such as "OMP_WAIT_POLICY=ACTIVE", or "") followed by
// WHEELSOIL_BINARY and `arguments` (shell words) through the shell.
inline ProgramResult run_wheelsoil_output(const std::string& arguments,
                                          const std::string& environment = "") {
  const std::string command = (environment.empty() ? "" : "env " + environment + " ") +
                              std::string(WHEELSOIL_BINARY) + " " + arguments + " 2>&1";
  ProgramResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  while (const std::size_t n = fread(buffer, 1, sizeof buffer, pipe))
    result.output.append(buffer, n);
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace wheelsoil::testing
