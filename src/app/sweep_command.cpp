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
#include "run/simulation.hpp"
#include "scenario/input_error.hpp"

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
  bool quiet = false;
};

struct Axis {
  std::string key;
  std::vector<std::string> values;  // as given
};

struct Variant {
  std::string name;                    // directory name under DIR
  std::vector<std::string> values;     // one per axis, as given
  std::vector<nlohmann::json> si;      // one per axis, the SI value the scenario reader echoed
  std::vector<std::string> overrides;  // every --set of this variant
  // Outcome of the run.
  int exit_status = -1;
  std::string status = "not run";
  nlohmann::json results = nlohmann::json::object();
  double wall_seconds = 0.0;
  bool ok() const { return exit_status == 0 && status == "completed"; }
};

// Splits VALUE at commas outside brackets, braces and quoted strings (TOML syntax).
std::vector<std::string> split_top_level(const std::string& value) {
  std::vector<std::string> parts;
  std::string current;
  int depth = 0;
  char quote = 0;
  for (std::size_t k = 0; k < value.size(); ++k) {
    const char c = value[k];
    if (quote) {
      current += c;
      if (quote == '"' && c == '\\' && k + 1 < value.size())
        current += value[++k];
      else if (c == quote)
        quote = 0;
      continue;
    }
    if (c == '"' || c == '\'')
      quote = c;
    else if (c == '[' || c == '{')
      ++depth;
    else if (c == ']' || c == '}')
      --depth;
    if (c == ',' && depth == 0) {
      parts.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  parts.push_back(current);
  for (auto& p : parts) {
    const std::size_t a = p.find_first_not_of(" \t"), b = p.find_last_not_of(" \t");
    p = a == std::string::npos ? std::string() : p.substr(a, b - a + 1);
  }
  return parts;
}

// A directory name from "key=value": quotes dropped, anything but [A-Za-z0-9.=+-] becomes '_'.
std::string sanitise(const std::string& key, std::string value) {
  if (value.size() >= 2 && (value.front() == '"' || value.front() == '\'') &&
      value.back() == value.front())
    value = value.substr(1, value.size() - 2);
  std::string out;
  for (char c : key + "=" + value) {
    const bool keep =
        std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '=' || c == '+' || c == '-';
    const char d = keep ? c : '_';
    if (d == '_' && (out.empty() || out.back() == '_' || out.back() == '=')) continue;
    out += d;
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out;
}

// The value at a dotted key of the `inputs` echo (null when absent).
nlohmann::json echoed(const nlohmann::json& inputs, const std::string& key) {
  const nlohmann::json* j = &inputs;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    const std::string part =
        key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!j->is_object() || !j->contains(part)) return nullptr;
    j = &(*j)[part];
    if (dot == std::string::npos) return *j;
    start = dot + 1;
  }
}

// Step 1: axes, overrides and the Cartesian product of the axes (the last axis varies fastest).
std::vector<Variant> make_variants(const std::vector<std::string>& sets, std::vector<Axis>& axes) {
  std::vector<std::string> plain;
  std::set<std::string> keys;
  for (const std::string& s : sets) {
    const std::size_t eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError(
          "--set " + s +
          ": expected KEY=VALUE or KEY=V1,V2,... with a dotted key such as wheel.radius");
    const std::string key = s.substr(0, eq);
    if (!keys.insert(key).second)
      throw InputError("--set " + s + ": the key '" + key + "' is set twice");
    const std::vector<std::string> values = split_top_level(s.substr(eq + 1));
    if (values.size() == 1) {
      plain.push_back(s);
      continue;
    }
    for (const auto& v : values)
      if (v.empty())
        throw InputError("--set " + s + ": an empty value in the list of '" + key + "'");
    axes.push_back({key, values});
  }
  if (axes.empty())
    throw InputError(
        "no sweep axis: give at least one --set KEY=V1,V2,... with two or more values "
        "(for a single run use `wheelsoil run`)");
  std::vector<Variant> variants(1);
  for (const Axis& axis : axes) {
    std::vector<Variant> next;
    for (const Variant& v : variants)
      for (const std::string& value : axis.values) {
        Variant w = v;
        w.values.push_back(value);
        w.name += (w.name.empty() ? "" : ",") + sanitise(axis.key, value);
        next.push_back(std::move(w));
      }
    variants = std::move(next);
  }
  std::map<std::string, int> seen;
  for (Variant& v : variants) {
    if (const int n = ++seen[v.name]; n > 1)
      v.name += "-" + std::to_string(n);  // "20 in" and "20_in"
    v.overrides = plain;
    for (std::size_t a = 0; a < axes.size(); ++a)
      v.overrides.push_back(axes[a].key + "=" + v.values[a]);
  }
  return variants;
}

// Step 2: every variant is read and built exactly as `wheelsoil run` would (throws InputError).
// Returns whether any variant asks for figures (output.figures).
bool validate(const SweepOptions& o, const std::vector<Axis>& axes,
              std::vector<Variant>& variants) {
  bool figures = false;
  for (Variant& v : variants) {
    try {
      Scenario s = load_scenario(fs::path(o.file), v.overrides);
      figures = figures || s.output.figures;
      for (const Axis& a : axes) v.si.push_back(echoed(s.inputs, a.key));
      const Simulation check(std::move(s));
    } catch (const InputError& e) {
      throw InputError("variant " + v.name + ": " + e.what());
    }
  }
  return figures;
}

bool holds_run(const fs::path& dir) {
  for (const char* marker : {"summary.json", "history.csv", "probes.csv", "contacts.csv"})
    if (fs::exists(dir / marker)) return true;
  return false;
}

volatile std::sig_atomic_t g_signal = 0;
extern "C" void on_signal(int sig) {
  g_signal = sig;
}

// Starts `wheelsoil run` for one variant in its own process group (a Ctrl-C reaches the sweep,
// which forwards it once), stdout and stderr into DIR/<name>/run.log.
pid_t spawn_variant(const SweepOptions& o, const Variant& v, const fs::path& dir) {
  std::vector<std::string> args{
      "wheelsoil", "run", o.file, "-o", dir.string(), "--threads", std::to_string(o.threads)};
  if (o.overwrite) args.push_back("--overwrite");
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

// The outcome of a finished variant from its exit status and its summary.json.
void collect(Variant& v, const fs::path& dir, int wait_status) {
  if (WIFEXITED(wait_status))
    v.exit_status = WEXITSTATUS(wait_status);
  else
    v.exit_status = 128 + (WIFSIGNALED(wait_status) ? WTERMSIG(wait_status) : 0);
  v.status = WIFSIGNALED(wait_status)
                 ? "failed: killed by signal " + std::to_string(WTERMSIG(wait_status))
                 : "failed: exit status " + std::to_string(v.exit_status);
  std::ifstream in(dir / "summary.json");
  if (!in) {
    v.status += " without summary.json (see " + (dir / "run.log").string() + ")";
    return;
  }
  try {
    const nlohmann::json summary = nlohmann::json::parse(in);
    v.results = summary.value("results", nlohmann::json::object());
    if (summary.contains("run")) {
      v.status = summary["run"].value("status", v.status);
      v.wall_seconds = summary["run"].value("wall_seconds", 0.0);
    }
  } catch (const nlohmann::json::exception& e) {
    v.status += " (unreadable summary.json: " + std::string(e.what()) + ")";
  }
}

// Step 3: a pool of at most `jobs` child processes.
void run_variants(const SweepOptions& o, std::vector<Variant>& variants,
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
    Variant& v = variants[it->second];
    collect(v, directory / v.name, status);
    running.erase(it);
    ++done;
    if (!o.quiet) {
      std::cerr << "wheelsoil sweep: [" << done << "/" << variants.size() << "] " << v.name << ": "
                << v.status;
      if (v.results.contains("steps")) std::cerr << ", " << v.results["steps"] << " steps";
      std::cerr << ", " << v.wall_seconds << " s\n";
    }
  }
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
}

// The results of sweep.csv, in order; `per_wheel`: a wheel's result, which with named wheels
// ([[wheels]]) is one column NAME.COLUMN per wheel, from results.wheels.NAME.
struct ResultColumn {
  const char* name;
  bool per_wheel;
};
const ResultColumn kResultColumns[] = {{"mean_drag_ratio", true},
                                       {"peak_drag_ratio_filtered", true},
                                       {"peak_drag_ratio", true},
                                       {"t_peak_drag", true},
                                       {"peak_sinkage_ratio", true},
                                       {"t_peak_sinkage", true},
                                       {"max_contact_nodes", true},
                                       {"energy_balance_error", false},
                                       {"hourglass_energy_ratio", false},
                                       {"hourglass_work_ratio", false},
                                       {"hourglass_stored_ratio", false},
                                       {"peak_hourglass_load_share_filtered", true},
                                       {"steps", false}};

// The names of the named wheels of the sweep's runs (those of the first run that has them; every
// variant has the same wheels), none for the single [wheel].
std::vector<std::string> wheel_names(const std::vector<Variant>& variants) {
  std::vector<std::string> names;
  for (const Variant& v : variants) {
    if (!v.results.contains("wheels") || !v.results["wheels"].is_object()) continue;
    for (const auto& [name, results] : v.results["wheels"].items()) names.push_back(name);
    break;
  }
  return names;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string csv_value(const nlohmann::json& j) {
  if (j.is_null()) return "";
  if (j.is_string()) return csv_field(j.get<std::string>());
  return csv_field(j.dump());
}

// Step 4: sweep.csv and sweep.json.
void write_tables(const SweepOptions& o, const std::vector<Axis>& axes,
                  const std::vector<std::string>& plain, const std::vector<Variant>& variants,
                  const fs::path& directory) {
  std::ostringstream csv;
  csv << "variant";
  for (const Axis& a : axes) csv << "," << csv_field(a.key) << "," << csv_field(a.key + "_si");
  const std::vector<std::string> wheels = wheel_names(variants);
  for (const ResultColumn& c : kResultColumns) {
    if (!c.per_wheel || wheels.empty()) csv << "," << c.name;
    else
      for (const std::string& w : wheels) csv << "," << csv_field(w + "." + c.name);
  }
  csv << ",status\n";
  nlohmann::json rows = nlohmann::json::array();
  int completed = 0;
  for (const Variant& v : variants) {
    csv << csv_field(v.name);
    nlohmann::json given = nlohmann::json::object(), si = nlohmann::json::object();
    for (std::size_t a = 0; a < axes.size(); ++a) {
      const nlohmann::json value_si = a < v.si.size() ? v.si[a] : nlohmann::json();
      csv << "," << csv_field(v.values[a]) << "," << csv_value(value_si);
      given[axes[a].key] = v.values[a];
      si[axes[a].key] = value_si;
    }
    for (const ResultColumn& c : kResultColumns) {
      if (!c.per_wheel || wheels.empty()) {
        csv << "," << csv_value(v.results.value(c.name, nlohmann::json()));
        continue;
      }
      for (const std::string& w : wheels) {
        const nlohmann::json* of = v.results.contains("wheels") && v.results["wheels"].contains(w)
                                       ? &v.results["wheels"][w] : nullptr;
        csv << "," << csv_value(of ? of->value(c.name, nlohmann::json()) : nlohmann::json());
      }
    }
    csv << "," << csv_field(v.status) << "\n";
    completed += v.ok() ? 1 : 0;
    rows.push_back({{"name", v.name},
                    {"directory", v.name},
                    {"values", given},
                    {"values_si", si},
                    {"overrides", v.overrides},
                    {"exit_status", v.exit_status},
                    {"status", v.status},
                    {"wall_seconds", v.wall_seconds},
                    {"results", v.results}});
  }
  nlohmann::json axes_json = nlohmann::json::array();
  for (const Axis& a : axes) axes_json.push_back({{"key", a.key}, {"values", a.values}});
  const nlohmann::json sweep = {
      {"scenario", o.file}, {"axes", axes_json},      {"overrides", plain},
      {"variants", rows},   {"completed", completed}, {"failed", int(variants.size()) - completed}};
  write_file_atomically(directory / "sweep.csv", csv.str());
  write_file_atomically(directory / "sweep.json", sweep.dump(2) + "\n");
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

int run_sweep(const SweepOptions& o) {
  std::vector<Axis> axes;
  std::vector<Variant> variants;
  fs::path directory;
  bool figures = false;
  try {
    variants = make_variants(o.sets, axes);
    figures = validate(o, axes, variants);
    directory = o.directory.empty() ? fs::path("out") / "sweep" / fs::path(o.file).stem()
                                    : fs::path(o.directory);
    if (fs::exists(directory) && !fs::is_directory(directory))
      throw InputError(directory.string() + " exists and is not a directory");
    if (!o.overwrite) {
      if (fs::exists(directory / "sweep.csv") || fs::exists(directory / "sweep.json"))
        throw InputError(
            directory.string() +
            " holds a previous sweep (sweep.csv); choose another -o DIR or pass --overwrite");
      for (const Variant& v : variants)
        if (holds_run(directory / v.name))
          throw InputError((directory / v.name).string() +
                           " holds a previous run; choose another -o DIR or pass --overwrite");
    }
  } catch (const InputError& e) {
    std::cerr << "wheelsoil sweep: error: " << e.what() << "\n";
    return kExitBadInput;
  }
  std::vector<std::string> plain = variants.front().overrides;
  plain.resize(plain.size() - axes.size());

  std::error_code ec;
  for (const Variant& v : variants) fs::create_directories(directory / v.name, ec);
  if (ec) {
    std::cerr << "wheelsoil sweep: error: cannot create " << directory.string() << ": "
              << ec.message() << "\n";
    return kExitBadInput;
  }
  if (!o.quiet)
    std::cerr << "wheelsoil sweep: " << variants.size() << " variants of " << o.file << " into "
              << directory.string() << "\n";
  run_variants(o, variants, directory);
  write_tables(o, axes, plain, variants, directory);
  if (figures) plot_sweep(directory, o.quiet);
  int completed = 0;
  for (const Variant& v : variants) completed += v.ok() ? 1 : 0;
  if (!o.quiet)
    std::cout << "wheelsoil sweep: " << completed << " of " << variants.size()
              << " variants completed; table " << (directory / "sweep.csv").string() << "\n";
  return completed == int(variants.size()) ? kExitSuccess : kExitRunFailed;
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
  cmd->add_flag("-q,--quiet", o->quiet, "No progress lines on the terminal");
  cmd->callback([o, &exit_status] { exit_status = run_sweep(*o); });
}

}  // namespace wheelsoil::app
