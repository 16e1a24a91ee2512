#pragma once
// A parameter study (model.md 12, docs/python.md): the variants of a scenario along one or more
// axes (KEY and its values), their Cartesian product, the last axis varying fastest, each variant
// with a directory name and its --set assignments, validated as `wheelsoil run` would read and
// build it before any runs. Serves `wheelsoil sweep` (its local processes) and wheelsoil.sweep
// (Python: local processes or a Dask cluster); neither runs here.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace wheelsoil {

struct SweepAxis {
  std::string key;
  std::vector<std::string> values;  // as given (TOML values, or the command line's bare words)
  // The SI unit of the key's values ("m"; "" for a dimensionless number); nothing for words and
  // booleans. Known once the plan is validated.
  std::optional<std::string> unit;
};

struct SweepVariant {
  std::string name;                    // its directory under the study's
  std::vector<std::string> values;     // one per axis, as given
  std::vector<nlohmann::json> si;      // one per axis, the SI value the scenario reader echoed
  std::vector<std::string> overrides;  // every --set of this variant: the plain ones, then its axes'
  nlohmann::json inputs;               // the scenario's inputs in SI (summary.json `inputs`)
  // Its outcome (read_variant_outcome).
  int exit_status = -1;
  std::string status = "not run";
  nlohmann::json results = nlohmann::json::object();
  std::vector<std::string> warnings;  // the run's warnings (summary.json run.warnings)
  double wall_seconds = 0.0;
  bool ok() const { return exit_status == 0 && status == "completed"; }
};

struct SweepPlan {
  std::optional<std::filesystem::path> scenario_file;  // none: the built-in reference landing
  std::vector<SweepAxis> axes;
  std::vector<std::string> plain;  // the overrides of every variant
  std::vector<SweepVariant> variants;
  bool figures = false;  // whether any variant asks for figures (output.figures)
};

// Splits VALUE at commas outside brackets, braces and quoted strings (TOML syntax), trimmed.
std::vector<std::string> split_top_level(const std::string& value);

// The command line's --set list: KEY=V1,V2,... (commas at the top level) is an axis, KEY=VALUE a
// plain override. Throws InputError for a malformed one, a key set twice, or no axis.
SweepPlan plan_from_sets(const std::optional<std::filesystem::path>& file, const std::vector<std::string>& sets);
// The same from axes and plain overrides already apart (Python's dict of lists).
SweepPlan make_plan(const std::optional<std::filesystem::path>& file, std::vector<SweepAxis> axes,
                    std::vector<std::string> plain);

// Reads and builds every variant as `wheelsoil run` would: its SI values, inputs, the axes' units,
// `figures`. Throws InputError naming the variant: bad input is refused before anything runs.
void validate_plan(SweepPlan& plan);

// Whether `directory` holds a run's outputs (summary.json, history.csv, probes.csv or
// contacts.csv).
bool holds_run(const std::filesystem::path& directory);
// Whether `directory` holds a completed run of this program's version with the variant's inputs
// (a study that is resumed does not run it again).
bool holds_completed_run(const std::filesystem::path& directory, const SweepVariant& variant);

// Refuses a study directory that is not a directory, or that holds a previous study or a previous
// run of a variant unless `overwrite` (replace them) or `resume` (keep the completed variants) is
// given. Throws InputError saying which and what to pass.
void check_study_directory(const SweepPlan& plan, const std::filesystem::path& directory, bool overwrite,
                           bool resume);

// A finished variant's outcome from its exit status (0 ran, 1 failed run, 2 bad input, 128 + N
// killed by signal N) and DIR/summary.json: status, results, warnings, wall time.
void read_variant_outcome(SweepVariant& variant, const std::filesystem::path& directory, int exit_status,
                          const std::string& failure);

}  // namespace wheelsoil
