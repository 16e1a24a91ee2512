#include "app/script_launcher.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <system_error>

extern char** environ;

namespace wheelsoil::app {

namespace {

#ifdef WHEELSOIL_SCRIPTS_DIR
constexpr const char* kScriptsDir = WHEELSOIL_SCRIPTS_DIR;
#else
constexpr const char* kScriptsDir = "scripts";
#endif

// Owns the file actions of one posix_spawn call.
class SpawnFileActions {
 public:
  SpawnFileActions() { posix_spawn_file_actions_init(&actions_); }
  ~SpawnFileActions() { posix_spawn_file_actions_destroy(&actions_); }
  SpawnFileActions(const SpawnFileActions&) = delete;
  SpawnFileActions& operator=(const SpawnFileActions&) = delete;

  void discard_standard_output() {
    posix_spawn_file_actions_addopen(&actions_, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  }
  const posix_spawn_file_actions_t* get() const { return &actions_; }

 private:
  posix_spawn_file_actions_t actions_;
};

// Waits for `pid`; its exit status, or why there is none.
ScriptRun wait_for(pid_t pid, const std::string& script_name) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return {-1, "waiting for " + script_name + ": " + std::strerror(errno)};
  if (!WIFEXITED(status))
    return {-1, script_name + " was stopped by signal " +
                    std::to_string(WIFSIGNALED(status) ? WTERMSIG(status) : 0)};
  return {WEXITSTATUS(status), ""};
}

}  // namespace

std::filesystem::path scripts_directory() {
  const char* env = std::getenv("WHEELSOIL_SCRIPTS");
  if (env != nullptr && *env != '\0') return std::filesystem::path(env);
  return std::filesystem::path(kScriptsDir);
}

ScriptRun run_script(const std::string& script_name, const std::vector<std::string>& arguments,
                     ScriptOutput output) {
  const std::filesystem::path script = scripts_directory() / script_name;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(script, ec))
    return {-1, script.string() + " not found (set WHEELSOIL_SCRIPTS to the folder that holds " +
                    script_name + ")"};
  if (!std::filesystem::is_regular_file(kPython, ec))
    return {-1, std::string(kPython) +
                    " not found; the plot scripts need Python 3 with matplotlib and numpy"};

  std::vector<std::string> words{kPython, script.string()};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  SpawnFileActions actions;
  if (output == ScriptOutput::errors_only) actions.discard_standard_output();

  std::cout.flush();
  std::cerr.flush();
  pid_t pid = 0;
  const int spawn_error = posix_spawn(&pid, kPython, actions.get(), nullptr, argv.data(), environ);
  if (spawn_error != 0)
    return {-1, std::string("cannot start ") + kPython + ": " + std::strerror(spawn_error)};
  return wait_for(pid, script_name);
}

}  // namespace wheelsoil::app
