#pragma once
// What a run measures beside its history rows (summary.json `results`, model.md 10.1, 12): the
// soil's peaks, the worst shape of its mesh, and of each wheel its peaks, its measures and the
// bottom's settlement under its path. It takes the history rows as they are made and writes
// nothing: the run with files (Simulation::run) and a run stepped through the API
// (run/stepped_run.hpp) keep one each, so that both report the same results.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "output/bottom_settlement.hpp"
#include "output/summary.hpp"
#include "output/surface_rut.hpp"
#include "output/wheel_measures.hpp"
#include "run/mesh_quality_tracker.hpp"
#include "run/results_tracker.hpp"
#include "solver/history_record.hpp"
#include "solver/state_archive.hpp"

namespace wheelsoil {

class Simulation;
struct WheelInstance;

class RunRecorder {
 public:
  explicit RunRecorder(const Simulation& simulation);

  // The first row of a run that is not a restart: where each wheel starts.
  void start(const HistoryRecord& first);
  // A history row, as it is made.
  void add(const HistoryRecord& row);
  // An element inverted at the simulation's time, with its centroid's x (the run stops).
  void inverted(std::size_t element, int i, int j, double element_x);
  bool named_wheels() const;
  // The wheel nearest to x (its centre's x), nothing without a wheel.
  std::optional<double> nearest_wheel_x(double x) const;

  // The parts of summary.json that the recorder knows after the row `last` (the run's last):
  // title, inputs, derived, results (the wheels', the soil's, the mesh's) and the energies;
  // `run` is left to the caller. Appends the warnings about the results to `warnings`.
  // `surface`: the surface's state now (output/surface_rut.hpp), for the ruts.
  SummaryParts summary_parts(const HistoryRecord& last, const std::vector<SurfaceNodeState>& surface,
                             double initial_kinetic, std::vector<std::string>& warnings) const;

  // Checkpoints, in the order of the run's progress: the soil's peaks, the mesh quality, the wheels.
  void visit_peaks(Archive& a) { results_.visit(a); }
  void visit_quality(Archive& a) { quality_.visit(a); }
  void visit_wheels(Archive& a);

 private:
  // One wheel's measures, from its x at t = 0, one bottom sample a history row.
  struct WheelRecord {
    const WheelInstance* wheel;
    WheelPeaks peaks;
    WheelMeasures measures;
    double x_start = 0.0;
    BottomSettlementHistory bottom;
    WheelRecord(const WheelInstance& w, double gravity);
    const std::string& prefix() const;
    double column(const HistoryRecord& row, const char* name) const { return row.value(prefix(), name); }
    std::string about(const std::string& warning) const;
  };
  nlohmann::json wheel_results(const WheelRecord& w, const HistoryRecord& last,
                               const std::vector<SurfaceNodeState>& surface, std::vector<std::string>& warnings) const;
  void add_rut(const WheelRecord& w, const HistoryRecord& last, const std::vector<SurfaceNodeState>& surface,
               nlohmann::json& peaks) const;
  void add_bottom_settlement(const WheelRecord& w, const HistoryRecord& last, nlohmann::json& peaks,
                             std::vector<std::string>& warnings) const;

  const Simulation& sim_;
  ResultsTracker results_;
  MeshQualityTracker quality_;
  std::vector<WheelRecord> wheels_;
};

}  // namespace wheelsoil
