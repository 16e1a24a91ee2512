#include "python/python_simulation.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <chrono>
#include <fstream>
#include <limits>
#include <memory>

#include "python/python_json.hpp"
#include "run/simulation.hpp"
#include "run/stepped_run.hpp"
#include "scenario/input_error.hpp"
#include "solver/explicit_system.hpp"

namespace wheelsoil::python {

namespace py = pybind11;

namespace {

// How often a stepping simulation takes the GIL to ask Python for pending signals: short beside
// a user's patience, long beside the few microseconds that asking costs.
constexpr std::chrono::milliseconds kSignalCheckPeriod{50};

// Asked before every step with the GIL released: true once Python has a pending exception from a
// signal handler (KeyboardInterrupt), which stays set for the caller to raise.
class SignalCheck {
 public:
  bool operator()() {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < kSignalCheckPeriod) return raised_;
    last_ = now;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) raised_ = true;
    return raised_;
  }
  bool raised() const { return raised_; }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
  bool raised_ = false;
};

class PySimulation {
 public:
  PySimulation(const Scenario& scenario, std::optional<int> threads)
      : sim_(std::make_unique<Simulation>(scenario)) {
    if (threads && *threads < 1) throw InputError("threads: expected a positive number, found " + std::to_string(*threads));
    // No count given: 1 inside a Dask task (its worker runs tasks on its own threads), else the
    // command line's default (run/thread_count.hpp).
    threads_ = threads ? *threads : py::module_::import("wheelsoil._context").attr("default_threads")().cast<int>();
    stepped_ = std::make_unique<SteppedRun>(*sim_, threads_);
  }

  long long advance(long long steps, double until) {
    refuse_after_run("step");
    SignalCheck check;
    long long taken = 0;
    {
      py::gil_scoped_release release;
      taken = stepped_->advance(steps, until, [&check] { return check(); });
    }
    if (check.raised()) throw py::error_already_set();
    return taken;
  }
  long long step(long long n) {
    if (n < 0) throw InputError("step(n): expected n >= 0, found " + std::to_string(n));
    return advance(n, std::numeric_limits<double>::infinity());
  }
  long long run_until(double t) { return advance(std::numeric_limits<long long>::max(), t); }

  double time() const { return sim_->time(); }
  long long steps() const { return sim_->steps(); }
  int threads() const { return stepped_->threads(); }
  std::optional<std::string> stop_reason() const {
    if (outcome_) return outcome_->ok() ? outcome_->end_reason : outcome_->status;
    return stepped_->stop_reason();
  }
  const Simulation& simulation() const { return *sim_; }
  Simulation& simulation() { return *sim_; }

  py::dict history() const {
    const HistoryColumns& h = run_history_ ? *run_history_ : stepped_->history();
    py::dict out;
    for (std::size_t k = 0; k < h.names.size(); ++k)
      out[py::str(h.names[k])] = py::array_t<double>(py::ssize_t(h.values[k].size()), h.values[k].data());
    return out;
  }

  py::object summary() const {
    if (outcome_) return to_python(last_summary_);
    return to_python(stepped_->summary());
  }

  py::object run(const std::filesystem::path& directory, bool overwrite, bool figures, bool restart,
                 std::optional<double> checkpoint_every) {
    refuse_after_run("run");
    if (sim_->steps() > 0)
      throw InputError("run(): this simulation has stepped to t = " + std::to_string(sim_->time()) +
                       " s; run() computes a run from its start: make a new Simulation for it");
    RunOptions options;
    options.directory = directory;
    options.overwrite = overwrite;
    options.restart = restart;
    if (checkpoint_every && !(*checkpoint_every > 0.0))
      throw InputError("checkpoint_every: expected a positive time in seconds, found " + std::to_string(*checkpoint_every));
    options.checkpoint_every = checkpoint_every;
    options.threads = stepped_->threads();
    options.handle_signals = false;  // Python's own handlers stay (SignalCheck asks them)
    SignalCheck check;
    options.stop_requested = [&check]() -> const char* { return check() ? "KeyboardInterrupt" : nullptr; };
    HistoryColumns rows;
    options.on_history_row = [&rows](const HistoryRecord& row) { rows.add(row); };
    {
      py::gil_scoped_release release;
      outcome_ = sim_->run(options);  // a refusal (InputError, CheckpointError) leaves the simulation as it was
    }
    run_history_ = std::move(rows);
    last_summary_ = read_summary(outcome_->directory);
    if (check.raised()) throw py::error_already_set();
    if (figures && sim_->scenario().output.figures && !outcome_->already_completed && outcome_->status != "interrupted")
      py::module_::import("wheelsoil._figures").attr("draw")(outcome_->directory);
    return to_python(last_summary_);
  }

 private:
  void refuse_after_run(const char* what) const {
    if (outcome_)
      throw InputError(std::string(what) + "(): this simulation has run to its end with run() (" + outcome_->status +
                       "); make a new Simulation");
  }
  static nlohmann::json read_summary(const std::filesystem::path& directory) {
    std::ifstream in(directory / "summary.json");
    return in ? nlohmann::json::parse(in) : nlohmann::json::object();
  }

  std::unique_ptr<Simulation> sim_;
  std::unique_ptr<SteppedRun> stepped_;
  int threads_ = 1;
  std::optional<RunOutcome> outcome_;
  std::optional<HistoryColumns> run_history_;  // the rows run() wrote
  nlohmann::json last_summary_;
};

// A read-only view of `count` doubles at `data` as a (rows, cols) array, kept alive by `owner`.
py::array view(const double* data, py::ssize_t rows, py::ssize_t cols, py::handle owner) {
  py::array a(py::dtype::of<double>(), {rows, cols}, {py::ssize_t(sizeof(double)) * cols, py::ssize_t(sizeof(double))},
              data, owner);
  a.attr("flags").attr("writeable") = false;
  return a;
}

py::dict fields(py::object self) {
  PySimulation& p = self.cast<PySimulation&>();
  Simulation& sim = p.simulation();
  SoilModel& soil = sim.soil();
  const StructuredMesh& mesh = soil.mesh();
  const py::ssize_t nr = mesh.jmax + 1, nc = mesh.imax + 1, er = mesh.jmax, ec = mesh.imax;
  py::dict out;
  const NodalState& n = soil.nodes();
  const std::pair<const char*, const std::vector<double>*> nodal[] = {
      {"x0", &mesh.x}, {"y0", &mesh.y}, {"ux", &n.ux}, {"uy", &n.uy}, {"vx", &n.vx},
      {"vy", &n.vy},   {"ax", &n.ax},   {"ay", &n.ay}, {"mass", &n.mass}};
  for (const auto& [name, v] : nodal) out[name] = view(v->data(), nr, nc, self);
  const std::vector<double*> carried = sim.integrator().carried_velocities();
  if (!carried.empty()) {
    const DofLayout layout(sim.system().dof_blocks());
    out["vx_half"] = view(carried[layout.index("soil.x")], nr, nc, self);
    out["vy_half"] = view(carried[layout.index("soil.y")], nr, nc, self);
  }
  const std::pair<const char*, const std::vector<double>*> element[] = {
      {"density", &soil.density()}, {"area", &soil.area()}, {"sxx", &soil.sxx()}, {"syy", &soil.syy()},
      {"sxy", &soil.sxy()},         {"szz", &soil.szz()},   {"exx", &soil.exx()}, {"eyy", &soil.eyy()},
      {"exy", &soil.exy()}};
  for (const auto& [name, v] : element) out[name] = view(v->data(), er, ec, self);
  for (const StateVariable& s : soil.constitutive_model().state_variables())
    if (!out.contains(s.name)) out[s.name] = view(s.values, er, ec, self);
  return out;
}

// The nodal forces the step does not store (an interior node's acceleration is made from its force
// without keeping it): m a on every free component, N per metre of width; a prescribed component's
// reaction is not computed (NaN there).
py::dict nodal_forces(const PySimulation& p) {
  const SoilModel& soil = p.simulation().soil();
  const NodalState& n = soil.nodes();
  const py::ssize_t rows = soil.mesh().jmax + 1, cols = soil.mesh().imax + 1;
  py::array_t<double> fx({rows, cols}), fy({rows, cols});
  double* x = fx.mutable_data();
  double* y = fy.mutable_data();
  for (std::size_t k = 0; k < n.mass.size(); ++k) {
    x[k] = n.fixed_x[k] ? std::numeric_limits<double>::quiet_NaN() : n.mass[k] * n.ax[k];
    y[k] = n.fixed_y[k] ? std::numeric_limits<double>::quiet_NaN() : n.mass[k] * n.ay[k];
  }
  py::dict out;
  out["fx"] = fx;
  out["fy"] = fy;
  return out;
}

py::dict contacts(const PySimulation& p) {
  py::dict out;
  py::list node, edge, x, y, angle, normal, tangential, state, body;
  for (const SoilContactInterface* c : p.simulation().contacts())
    for (const ContactNodeReport& r : c->contact_nodes()) {
      node.append(r.i), edge.append(r.edge), x.append(r.x), y.append(r.y), angle.append(r.angle_deg);
      normal.append(r.normal_force), tangential.append(r.tangential_force);
      state.append(r.state == ContactState::stick ? "stick" : "slip");
      body.append(c->body().instance().named() ? c->body().instance().name() : std::string("wheel"));
    }
  const py::module_ np = py::module_::import("numpy");
  out["node"] = np.attr("array")(node, "int64");
  for (auto [name, list] : {std::pair{"edge", &edge}, {"x", &x}, {"y", &y}, {"angle", &angle},
                            {"normal_force", &normal}, {"tangential_force", &tangential}})
    out[name] = np.attr("array")(*list, "float64");
  out["state"] = state;
  out["body"] = body;
  return out;
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<PySimulation>(m, "Simulation",
                           "One run of a scenario: stepped from Python (step, run_until, history, fields, contacts, "
                           "summary) or run whole with the command line's files (run).")
      .def(py::init<const Scenario&, std::optional<int>>(), py::arg("scenario"), py::arg("threads") = py::none(),
           "Builds the mesh, the soil and the wheels. `threads`: of the soil's step (None: 1 inside a Dask task, "
           "else the command line's default). Raises InputError for a scenario that cannot run.")
      .def("step", &PySimulation::step, py::arg("n") = 1,
           "Takes up to n steps (fewer when the run cannot go on: stop_reason); returns the steps taken.")
      .def("run_until", &PySimulation::run_until, py::arg("t"),
           "Steps until the time reaches t (s) or the run cannot go on; returns the steps taken.")
      .def_property_readonly("time", &PySimulation::time, "The simulated time, s.")
      .def_property_readonly("steps", &PySimulation::steps, "The steps taken.")
      .def_property_readonly("threads", &PySimulation::threads, "The threads of the soil's step.")
      .def_property_readonly("stop_reason", &PySimulation::stop_reason,
                             "Why the run cannot take another step (None while it can).")
      .def("history", &PySimulation::history,
           "The history rows so far: a dict of numpy arrays with the names of history.csv (copies).")
      .def("fields", &fields,
           "The soil's nodal and element arrays: read-only numpy views without copies, kept alive by the "
           "simulation (docs/python.md, \"Fields\").")
      .def("nodal_forces", &nodal_forces,
           "The total force on each node, N per metre of width (new arrays, not views): mass times acceleration "
           "on every free component, NaN on a prescribed one, whose reaction is not computed.")
      .def("contacts", &contacts, "The contact nodes now and their forces, every wheel's: a dict of columns.")
      .def("summary", &PySimulation::summary, "summary.json of the run so far (after run(): the run's).")
      .def("run", &PySimulation::run, py::arg("directory"), py::arg("overwrite") = false,
           py::arg("figures") = true, py::arg("restart") = false, py::arg("checkpoint_every") = py::none(),
           "Runs from the start with the command line's outputs in `directory` (history.csv, contacts.csv, fields, "
           "summary.json; with figures, those of `wheelsoil plot`); returns the summary. restart: continue the run "
           "in `directory` from its checkpoint (CheckpointError when it cannot); checkpoint_every: simulated "
           "seconds between checkpoints. Ctrl-C stops it as SIGINT stops the command line's: \"interrupted\", "
           "with a checkpoint, then KeyboardInterrupt.");
}

}  // namespace wheelsoil::python
