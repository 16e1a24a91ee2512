#include "python/python_study.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "python/python_json.hpp"
#include "study/sweep_plan.hpp"
#include "study/sweep_table.hpp"

namespace wheelsoil::python {

namespace py = pybind11;

namespace {

SweepPlan plan(const std::optional<std::filesystem::path>& file,
               const std::vector<std::pair<std::string, std::vector<std::string>>>& axes,
               const std::vector<std::string>& plain) {
  std::vector<SweepAxis> a;
  for (const auto& [key, values] : axes) a.push_back({key, values, std::nullopt});
  SweepPlan p = make_plan(file, std::move(a), plain);
  validate_plan(p);
  return p;
}

SweepVariant& variant(SweepPlan& p, std::size_t k) {
  if (k >= p.variants.size()) throw py::index_error("no variant " + std::to_string(k));
  return p.variants[k];
}

py::dict describe(const SweepPlan& p, const SweepVariant& v) {
  py::dict d;
  d["name"] = v.name;
  py::dict values, si;
  for (std::size_t a = 0; a < p.axes.size(); ++a) {
    values[py::str(p.axes[a].key)] = v.values[a];
    si[py::str(p.axes[a].key)] = to_python(a < v.si.size() ? v.si[a] : nlohmann::json());
  }
  d["values"] = values;
  d["values_si"] = si;
  d["overrides"] = v.overrides;
  d["status"] = v.status;
  d["exit_status"] = v.exit_status;
  d["wall_seconds"] = v.wall_seconds;
  d["warnings"] = v.warnings;
  d["results"] = to_python(v.results);
  return d;
}

}  // namespace

void bind_study(py::module_& m) {
  m.def("split_top_level", &split_top_level, py::arg("value"),
        "VALUE split at the commas outside brackets, braces and quotes (the command line's KEY=V1,V2).");
  py::class_<SweepPlan>(m, "StudyPlan",
                        "The variants of a parameter study, validated (wheelsoil.sweep makes it; "
                        "study/sweep_plan.hpp).")
      .def(py::init(&plan), py::arg("path"), py::arg("axes"), py::arg("plain"),
           "The Cartesian product of `axes` [(key, [TOML values])] with the overrides `plain` [\"KEY=VALUE\"] of "
           "the scenario `path` (None: the reference landing), every variant read and built. Raises InputError.")
      .def_property_readonly("size", [](const SweepPlan& p) { return p.variants.size(); })
      .def_property_readonly("figures", [](const SweepPlan& p) { return p.figures; })
      .def_property_readonly("axes",
                             [](const SweepPlan& p) {
                               py::list out;
                               for (const SweepAxis& a : p.axes) {
                                 py::dict d;
                                 d["key"] = a.key, d["values"] = a.values;
                                 d["unit"] = a.unit ? py::object(py::str(*a.unit)) : py::object(py::none());
                                 out.append(d);
                               }
                               return out;
                             })
      .def("variant", [](SweepPlan& p, std::size_t k) { return describe(p, variant(p, k)); }, py::arg("index"),
           "The variant's name, values, SI values, overrides and (once known) outcome.")
      .def("inputs", [](SweepPlan& p, std::size_t k) { return to_python(variant(p, k).inputs); }, py::arg("index"))
      .def("check_directory", &check_study_directory, py::arg("directory"), py::arg("overwrite"), py::arg("resume"),
           "Raises InputError for a directory holding a previous study or run, unless overwrite or resume.")
      .def("holds_completed_run",
           [](SweepPlan& p, std::size_t k, const std::filesystem::path& dir) {
             return holds_completed_run(dir, variant(p, k));
           },
           py::arg("index"), py::arg("directory"))
      .def("set_outcome",
           [](SweepPlan& p, std::size_t k, const std::filesystem::path& dir, int exit_status,
              const std::string& failure) { read_variant_outcome(variant(p, k), dir, exit_status, failure); },
           py::arg("index"), py::arg("directory"), py::arg("exit_status"), py::arg("failure") = "",
           "Reads the variant's outcome from its exit status (0 completed run, 1 failed, 2 bad input) and "
           "directory/summary.json; `failure`: the status of a variant that left no summary.")
      .def("result_columns", &sweep_result_columns)
      .def("csv", &sweep_csv)
      .def("write_tables", &write_sweep_tables, py::arg("directory"), "Writes directory/sweep.csv and sweep.json.");
}

}  // namespace wheelsoil::python
