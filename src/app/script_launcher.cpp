#include "app/script_launcher.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <csignal>
#include <iostream>
#include <optional>
#include <system_error>

extern char** environ;

namespace wheelsoil::app {

namespace {

#ifdef WHEELSOIL_SCRIPTS_DIR
constexpr const char* kScriptsDir = WHEELSOIL_SCRIPTS_DIR;
#else
constexpr const char* kScriptsDir = "scripts";
#endif
#ifdef WHEELSOIL_PYTHON_DIR
constexpr const char* kPythonDir = WHEELSOIL_PYTHON_DIR;
#else
constexpr const char* kPythonDir = "";
#endif
#ifdef WHEELSOIL_PYTHON_INSTALL_DIR
constexpr const char* kPythonInstallDir = WHEELSOIL_PYTHON_INSTALL_DIR;  // relative to the prefix
#else
constexpr const char* kPythonInstallDir = "";
#endif

// The share/wheelsoil folder of an installed program (`make install`): beside its bin/, or
// nothing for a program in its build tree.
std::optional<std::filesystem::path> installed_share() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return std::nullopt;
  const std::filesystem::path share = exe.parent_path().parent_path() / "share" / "wheelsoil";
  if (std::filesystem::is_directory(share / "scripts", ec)) return share;
  return std::nullopt;
}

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
  if (const auto share = installed_share()) return *share / "scripts";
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

ScriptRun run_python_module(const std::vector<std::string>& arguments) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(kPython, ec))
    return {-1, std::string(kPython) + " not found; the Python module needs Python 3 (scripts/install-deps)"};
  // The module of this program first: an installed program's beside its prefix's bin/, else the
  // build tree's.
  std::vector<std::string> env_strings;
  const char* path = std::getenv("PYTHONPATH");
  const std::optional<std::filesystem::path> share = installed_share();
  const std::string module_dir =
      share ? (share->parent_path().parent_path() / kPythonInstallDir).string() : std::string(kPythonDir);
  if (!module_dir.empty())
    env_strings.push_back("PYTHONPATH=" + module_dir + (path && *path ? std::string(":") + path : ""));
  for (char** e = environ; *e; ++e)
    if (env_strings.empty() || std::strncmp(*e, "PYTHONPATH=", 11) != 0) env_strings.emplace_back(*e);
  std::vector<char*> envp;
  for (std::string& e : env_strings) envp.push_back(e.data());
  envp.push_back(nullptr);
  std::vector<std::string> words{kPython};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);

  // A Ctrl-C reaches the module, which stops its study cleanly; this program waits for it.
  struct sigaction ignore {}, old_int{}, old_term{};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF);
  std::cout.flush();
  std::cerr.flush();
  sigaction(SIGINT, &ignore, &old_int);
  sigaction(SIGTERM, &ignore, &old_term);
  pid_t pid = 0;
  const int spawn_error = posix_spawn(&pid, kPython, nullptr, &attr, argv.data(), envp.data());
  posix_spawnattr_destroy(&attr);
  ScriptRun run = spawn_error != 0 ? ScriptRun{-1, std::string("cannot start ") + kPython + ": " + std::strerror(spawn_error)}
                                   : wait_for(pid, "python3 -m wheelsoil");
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  return run;
}

}  // namespace wheelsoil::app
