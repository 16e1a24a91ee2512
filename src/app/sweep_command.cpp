// `wheelsoil sweep SCENARIO.toml --set KEY=V1,V2,... [--set OTHER=X]... [-o DIR] [--jobs N]`
// (model.md 8, 12): a parameter study. Sample runs:
//   wheelsoil sweep scenarios/thesis/radius-sweep.toml --set 'wheel.radius=20 in,23 in,26 in,30 in'
//   wheelsoil sweep scenarios/thesis/landing-soil-a.toml --set wheel.inertia=0.774,1.548,20 --set
//   contact.centripetal=true,false
//
// A --set whose VALUE has commas at the top level (not inside [...], {...} or quotes) is a sweep
// axis; several axes give the Cartesian product; the other --set are plain overrides of every
// variant. Steps:
//   1. split the --set into axes and overrides; build the variants and their directory names;
//   2. validate every variant (scenario, mesh, wheel, time step) before running any: bad input
//      exits 2 and writes nothing;
//   3. run the variants in parallel, each as a child process `wheelsoil run` of this same binary
//      (/proc/self/exe) with one OpenMP thread, its output in DIR/<name>/run.log. Child processes
//      isolate failures and OpenMP state;
//   4. write DIR/sweep.csv and DIR/sweep.json (one row per variant) and the comparison figures
//      (scripts/plot_sweep.py, run by app/script_launcher.hpp).
// Steps 1, 2 and 4 are the library's (study/sweep_plan.hpp, study/sweep_table.hpp), which
// wheelsoil.sweep shares. With --scheduler ADDRESS the study runs on a Dask cluster instead: the
// program hands it to `python3 -m wheelsoil sweep` (python/wheelsoil/study.py). With --resume, a
// variant whose directory holds a completed run of this version and its inputs is not run again.
// Exit status: 0 when every variant completed, 1 when any did not, 2 for bad input.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/commands.hpp"
#include "app/number_options.hpp"
#include "app/script_launcher.hpp"
#include "output/output_files.hpp"
#include "scenario/input_error.hpp"
#include "study/sweep_plan.hpp"
#include "study/sweep_table.hpp"

extern char** environ;

namespace wheelsoil::app {

namespace {

namespace fs = std::filesystem;

struct SweepOptions {
  std::string file;
  std::vector<std::string> sets;
  std::string directory;
  int jobs = 0;     // 0: the number of cores
  int threads = 1;  // threads of each variant
  bool overwrite = false;
  bool resume = false;
  bool quiet = false;
  std::string scheduler;  // a Dask scheduler's address: the study runs there
};

volatile std::sig_atomic_t g_signal = 0;
extern "C" void on_signal(int sig) {
  g_signal = sig;
}

// Starts `wheelsoil run` for one variant in its own process group (a Ctrl-C reaches the sweep,
// which forwards it once), stdout and stderr into DIR/<name>/run.log.
pid_t spawn_variant(const SweepOptions& o, const SweepVariant& v, const fs::path& dir) {
  std::vector<std::string> args{
      "wheelsoil", "run", o.file, "-o", dir.string(), "--threads", std::to_string(o.threads)};
  if (o.overwrite || o.resume) args.push_back("--overwrite");
  for (const auto& s : v.overrides) args.insert(args.end(), {"--set", s});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  std::vector<std::string> env_strings{"OMP_NUM_THREADS=" + std::to_string(o.threads)};
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, "OMP_NUM_THREADS=", 16) != 0) env_strings.emplace_back(*e);
  std::vector<char*> envp;
  for (auto& e : env_strings) envp.push_back(e.data());
  envp.push_back(nullptr);

  const std::string log = (dir / "run.log").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setpgroup(&attr, 0);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF);
  pid_t pid = -1;
  // /proc/self/exe is resolved in the child: the very binary of this sweep, even if rebuilt since.
  const int rc = posix_spawn(&pid, "/proc/self/exe", &actions, &attr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0)
    throw std::runtime_error("cannot start a run of variant " + v.name + ": " + std::strerror(rc));
  return pid;
}

// The outcome of a finished variant from its wait status and its summary.json.
void collect(SweepVariant& v, const fs::path& dir, int wait_status) {
  if (WIFSIGNALED(wait_status)) {
    const int sig = WTERMSIG(wait_status);
    read_variant_outcome(v, dir, 128 + sig, "failed: killed by signal " + std::to_string(sig));
    return;
  }
  read_variant_outcome(v, dir, WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1, "");
}

// A finished variant on the terminal: its outcome, then each of its warnings, prefixed by it.
void report_variant(const SweepVariant& v, std::size_t done, std::size_t total) {
  std::cerr << "wheelsoil sweep: [" << done << "/" << total << "] " << v.name << ": " << v.status;
  if (v.results.contains("steps")) std::cerr << ", " << v.results["steps"] << " steps";
  std::cerr << ", " << v.wall_seconds << " s\n";
  for (const std::string& w : v.warnings) std::cerr << "wheelsoil sweep: " << v.name << ": warning: " << w << "\n";
}

// Step 3: a pool of at most `jobs` child processes.
void run_variants(const SweepOptions& o, std::vector<SweepVariant>& variants,
                  const fs::path& directory) {
  struct sigaction action {
  }, old_int{}, old_term{};
  action.sa_handler = on_signal;  // no SA_RESTART: waitpid returns on a signal
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &old_int);
  sigaction(SIGTERM, &action, &old_term);
  g_signal = 0;

  const std::size_t jobs =
      std::size_t(o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency()));
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0, done = 0;
  bool forwarded = false;
  while (next < variants.size() || !running.empty()) {
    while (!g_signal && next < variants.size() && running.size() < jobs) {
      const fs::path dir = directory / variants[next].name;
      if (o.resume && holds_completed_run(dir, variants[next])) {
        collect(variants[next], dir, 0);
        if (!o.quiet) std::cerr << "wheelsoil sweep: " << variants[next].name << ": completed before, not run again\n";
        ++next, ++done;
        continue;
      }
      running[spawn_variant(o, variants[next], dir)] = next;
      if (!o.quiet) std::cerr << "wheelsoil sweep: started " << variants[next].name << "\n";
      ++next;
    }
    if (g_signal && !forwarded) {
      for (const auto& [pid, k] : running) kill(pid, int(g_signal));
      for (std::size_t k = next; k < variants.size(); ++k)
        variants[k].status = "interrupted: not started";
      next = variants.size();
      forwarded = true;
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    SweepVariant& v = variants[it->second];
    collect(v, directory / v.name, status);
    running.erase(it);
    ++done;
    if (!o.quiet) report_variant(v, done, variants.size());
  }
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
}

// Runs scripts/plot_sweep.py (its progress lines only without --quiet); a failure is a
// warning: the tables are written.
void plot_sweep(const fs::path& directory, bool quiet) {
  const ScriptRun run = run_script("plot_sweep.py", {directory.string()},
                                   quiet ? ScriptOutput::errors_only : ScriptOutput::shown);
  if (!run.exited())
    std::cerr << "wheelsoil sweep: warning: " << run.problem << "; no figures\n";
  else if (run.exit_status != 0)
    std::cerr << "wheelsoil sweep: warning: plot_sweep.py failed (exit status " << run.exit_status
              << "); no figures\n";
}

// --scheduler: the study on a Dask cluster, by `python3 -m wheelsoil sweep` with the same
// arguments (python/wheelsoil/__main__.py), which finds the module of this build first.
int run_on_scheduler(const SweepOptions& o) {
  std::vector<std::string> arguments{"-m", "wheelsoil", "sweep", o.file, "--scheduler", o.scheduler};
  for (const std::string& s : o.sets) arguments.insert(arguments.end(), {"--set", s});
  if (!o.directory.empty()) arguments.insert(arguments.end(), {"-o", o.directory});
  if (o.overwrite) arguments.emplace_back("--overwrite");
  if (o.resume) arguments.emplace_back("--resume");
  if (o.quiet) arguments.emplace_back("--quiet");
  const ScriptRun run = run_python_module(arguments);
  if (!run.exited()) {
    std::cerr << "wheelsoil sweep: error: " << run.problem << "\n";
    return kExitRunFailed;
  }
  return run.exit_status;
}

int run_sweep(const SweepOptions& o) {
  if (!o.scheduler.empty()) return run_on_scheduler(o);
  SweepPlan plan;
  fs::path directory;
  try {
    plan = plan_from_sets(fs::path(o.file), o.sets);
    validate_plan(plan);
    directory = o.directory.empty() ? fs::path("out") / "sweep" / fs::path(o.file).stem() : fs::path(o.directory);
    check_study_directory(plan, directory, o.overwrite, o.resume);
  } catch (const InputError& e) {
    std::cerr << "wheelsoil sweep: error: " << e.what() << "\n";
    return kExitBadInput;
  }
  std::error_code ec;
  for (const SweepVariant& v : plan.variants) fs::create_directories(directory / v.name, ec);
  if (ec) {
    std::cerr << "wheelsoil sweep: error: cannot create " << directory.string() << ": " << ec.message() << "\n";
    return kExitBadInput;
  }
  if (!o.quiet)
    std::cerr << "wheelsoil sweep: " << plan.variants.size() << " variants of " << o.file << " into "
              << directory.string() << "\n";
  run_variants(o, plan.variants, directory);
  write_sweep_tables(plan, directory);
  if (plan.figures) plot_sweep(directory, o.quiet);
  int completed = 0;
  for (const SweepVariant& v : plan.variants) completed += v.ok() ? 1 : 0;
  if (!o.quiet)
    std::cout << "wheelsoil sweep: " << completed << " of " << plan.variants.size() << " variants completed; table "
              << (directory / "sweep.csv").string() << "\n";
  return completed == int(plan.variants.size()) ? kExitSuccess : kExitRunFailed;
}

}  // namespace

void add_sweep_command(CLI::App& app, int& exit_status) {
  auto* cmd = app.add_subcommand(
      "sweep",
      "Run variants of a scenario in parallel (--set KEY=V1,V2,...) and compare them: sweep.csv, "
      "sweep.json, figures");
  auto o = std::make_shared<SweepOptions>();
  cmd->add_option("scenario", o->file, "Scenario file (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option(
         "--set", o->sets,
         "KEY=V1,V2,... is a sweep axis (commas outside [] and quotes; several axes give the "
         "Cartesian product); KEY=VALUE overrides every variant (repeatable)")
      ->type_name("KEY=VALUES")
      ->allow_extra_args(false);
  cmd->add_option(
      "-o,--output", o->directory,
      "Sweep directory; variant runs in DIR/<key>=<value> (default out/sweep/<scenario name>)");
  cmd->add_option("--jobs", o->jobs, "Variants run at the same time (default: the number of cores)")
      ->check(positive_integer());
  cmd->add_option("--threads", o->threads, "Threads of each variant (default 1)")
      ->check(positive_integer());
  cmd->add_flag("--overwrite", o->overwrite,
                "Replace a previous sweep and the previous runs of its variants");
  cmd->add_flag("--resume", o->resume,
                "Continue a previous sweep in DIR: variants that completed with this version and their inputs are "
                "not run again, the others are run anew");
  cmd->add_option("--scheduler", o->scheduler,
                  "Run the variants on the Dask cluster of this scheduler (e.g. tcp://head:8786; needs Python's "
                  "dask.distributed, docs/python.md)")
      ->type_name("ADDRESS");
  cmd->add_flag("-q,--quiet", o->quiet, "No progress lines on the terminal");
  cmd->callback([o, &exit_status] { exit_status = run_sweep(*o); });
}

}  // namespace wheelsoil::app
