#include "run/run_recorder.hpp"

#include <cmath>

#include "run/simulation.hpp"

namespace wheelsoil {

RunRecorder::WheelRecord::WheelRecord(const WheelInstance& w, double gravity)
    : wheel(&w),
      peaks{w.instance().prefix()},
      measures(w.wheel->load_y_per_width(),
               w.spec->wheel.motion == WheelMotion::gear ? (w.spec->gear.sprung_mass + w.spec->wheel.mass) * gravity
                                                         : 0.0,
               w.wheel->width(), w.instance().prefix()) {}

const std::string& RunRecorder::WheelRecord::prefix() const {
  return wheel->instance().prefix();
}

// A warning about this wheel, with its name where the wheels are named.
std::string RunRecorder::WheelRecord::about(const std::string& warning) const {
  if (warning.empty() || !wheel->instance().named()) return warning;
  return wheel->instance().label("wheel") + ": " + warning;
}

RunRecorder::RunRecorder(const Simulation& simulation) : sim_(simulation) {
  wheels_.reserve(sim_.wheels().size());
  for (const WheelInstance& w : sim_.wheels()) wheels_.emplace_back(w, sim_.soil().settings().gravity);
}

bool RunRecorder::named_wheels() const {
  return !wheels_.empty() && wheels_.front().wheel->instance().named();
}

void RunRecorder::start(const HistoryRecord& first) {
  for (WheelRecord& w : wheels_) w.x_start = w.column(first, "x_w");
}

std::optional<double> RunRecorder::nearest_wheel_x(double x) const {
  std::optional<double> nearest;
  for (const WheelInstance& w : sim_.wheels())
    if (!nearest || std::abs(w.wheel->x() - x) < std::abs(*nearest - x)) nearest = w.wheel->x();
  return nearest;
}

// Any run: the soil's peaks and the mesh's shape quality (model.md 2.9, the worst element placed
// relative to the wheel nearest to it); each wheel: its peaks, its measures (10.1) and the
// bottom's settlement under its path so far.
void RunRecorder::add(const HistoryRecord& row) {
  results_.add(row);
  quality_.observe(row.time(), sim_.soil(), nearest_wheel_x(sim_.soil().mesh_quality().worst_centroid_x));
  for (WheelRecord& w : wheels_) {
    w.peaks.add(row);
    w.measures.add(row);
    w.bottom.add(row.time(), bottom_settlement(sim_.soil(), w.x_start, w.column(row, "x_w")));
  }
}

void RunRecorder::inverted(std::size_t element, int i, int j, double element_x) {
  quality_.inverted(sim_.time(), element, i, j, element_x, nearest_wheel_x(element_x));
}

void RunRecorder::visit_wheels(Archive& a) {
  for (WheelRecord& w : wheels_) {
    ArchivePrefix scope(a, w.prefix());
    w.peaks.visit(a);
    a.value("run.x_start", w.x_start);
    a.array("run.bottom_time", w.bottom.time, true);
    a.array("run.bottom_settlement", w.bottom.settlement, true);
    w.measures.visit(a);
  }
}

// results.bottom_settlement of a wheel, and the warning of a bottom still sinking.
void RunRecorder::add_bottom_settlement(const WheelRecord& w, const HistoryRecord& last, nlohmann::json& peaks,
                                        std::vector<std::string>& warnings) const {
  peaks["bottom_settlement"] = bottom_settlement(sim_.soil(), w.x_start, w.column(last, "x_w"));
  const std::optional<double> rate = w.bottom.final_rate();
  peaks["bottom_settlement_rate"] = rate ? nlohmann::json(*rate) : nlohmann::json(nullptr);
  if (!rate) return;
  const std::string warning =
      bottom_drift_warning(*rate, sim_.time(), w.measures.peak_sinkage(), sim_.soil().has_firm_base());
  if (!warning.empty()) warnings.push_back(w.about(warning));
}

// results.rut_depth of a wheel that touched down (output/surface_rut.hpp): the surface behind its
// contact patch since its touch-down.
void RunRecorder::add_rut(const WheelRecord& w, const HistoryRecord& last,
                          const std::vector<SurfaceNodeState>& surface, nlohmann::json& peaks) const {
  if (!w.peaks.touched_down) return;
  double rear = w.column(last, "x_w"), front = rear;
  const std::vector<ContactNodeReport>& nodes = w.wheel->contact->contact_nodes();
  if (!nodes.empty()) rear = front = nodes.front().x;
  for (const ContactNodeReport& n : nodes) rear = std::min(rear, n.x), front = std::max(front, n.x);
  const std::optional<RutMeasure> rut = measure_rut(surface, w.peaks.x_touchdown, rear, front - rear);
  peaks["rut_depth"] = rut ? nlohmann::json(rut->depth) : nlohmann::json(nullptr);
  peaks["rut_depth_max"] = rut ? nlohmann::json(rut->deepest) : nlohmann::json(nullptr);
  if (rut) peaks["rut_stretch"] = {rut->x_from, rut->x_to};
  if (!rut) peaks["rut_depth_missing"] = rut_missing_reason(w.peaks.x_touchdown, rear, front - rear);
  peaks["rut_kind"] = rut_kind(sim_.soil().constitutive_model().plastic_state() != nullptr);
}

// The results of one wheel: its peaks, rut, bottom settlement, measures and their warnings, and its
// contact's counts; of a named wheel also its final state.
nlohmann::json RunRecorder::wheel_results(const WheelRecord& w, const HistoryRecord& last,
                                          const std::vector<SurfaceNodeState>& surface,
                                          std::vector<std::string>& warnings) const {
  nlohmann::json peaks = nlohmann::json::object();
  w.peaks.add_results(peaks);
  add_rut(w, last, surface, peaks);
  add_bottom_settlement(w, last, peaks, warnings);
  w.measures.add_results(peaks);
  for (const std::string& warning : {hourglass_load_warning(peaks), edge_penetration_warning(peaks)})
    if (!warning.empty()) warnings.push_back(w.about(warning));
  // projection_work: work of keeping contact nodes on the rim against the soil forces
  // (docs/model.md 5.2), J/m: a measure of the kinematic drift, not part of the energy balance.
  const SoilContactInterface& c = *w.wheel->contact;
  peaks["unsettled_stick_slip_steps"] = c.unsettled_steps();
  peaks["projection_work"] = c.energies().projection;
  if (w.wheel->instance().named()) {
    peaks["shared_contact_nodes"] = c.shared_nodes();
    if (c.shared_nodes() > 0)
      warnings.push_back(w.about(
          "a surface node it held was held by another wheel too (" + std::to_string(c.shared_nodes()) +
          " node evaluations): wheels whose contact patches meet are outside the model (docs/model.md 5.6)"));
    add_final_wheel_state(last, w.prefix(), peaks["final"]);
  }
  return peaks;
}

SummaryParts RunRecorder::summary_parts(const HistoryRecord& last, const std::vector<SurfaceNodeState>& surface,
                                        double initial_kinetic, std::vector<std::string>& warnings) const {
  SummaryParts parts;
  parts.title = sim_.scenario().title;
  parts.inputs = sim_.scenario().inputs;
  parts.derived = sim_.derived();
  parts.peaks = nlohmann::json::object();
  // One unnamed wheel: its results at the top of `results`; named wheels: under results.wheels.
  parts.named_wheels = named_wheels();
  for (const WheelRecord& w : wheels_) {
    nlohmann::json r = wheel_results(w, last, surface, warnings);
    if (parts.named_wheels) {
      parts.peaks["wheels"][w.wheel->instance().name()] = std::move(r);
      continue;
    }
    parts.peaks.update(r);
  }
  parts.last = &last;
  parts.initial_kinetic = initial_kinetic;
  parts.max_strain_energy = results_.max_strain_energy;
  parts.max_stored_elastic_energy = results_.max_stored_elastic_energy;
  const std::string hourglass =
      hourglass_warning(hourglass_energy_ratio(last, results_.max_strain_energy), sim_.scenario().inputs);
  if (!hourglass.empty()) warnings.push_back(hourglass);
  if (const std::string degraded = quality_.warning(); !degraded.empty()) warnings.push_back(degraded);
  quality_.add_results(parts.peaks);
  parts.run.mesh_quality = quality_.degraded() ? "degraded" : "good";
  return parts;
}

}  // namespace wheelsoil
