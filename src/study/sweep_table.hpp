#pragma once
// The tables of a parameter study (model.md 12, docs/python.md): sweep.csv, one row per variant
// with `variant`, each swept KEY as given and KEY_si, the results (the converged measures of
// model.md 10.1 first: mean drag ratio, filtered peaks, hour-glass ratios; one column per wheel
// with named wheels) and `status`; and sweep.json, the same with every result and the axes'
// units, which the figures read (scripts/plot_sweep.py).
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/sweep_plan.hpp"

namespace wheelsoil {

// The result columns of sweep.csv, in order (NAME.COLUMN per wheel for a per-wheel one).
std::vector<std::string> sweep_result_columns(const SweepPlan& plan);
// sweep.csv's text.
std::string sweep_csv(const SweepPlan& plan);
// sweep.json's value.
nlohmann::json sweep_json(const SweepPlan& plan);
// Writes DIR/sweep.csv and DIR/sweep.json, each atomically.
void write_sweep_tables(const SweepPlan& plan, const std::filesystem::path& directory);

}  // namespace wheelsoil
