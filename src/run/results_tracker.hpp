#pragma once
// Peaks of the history (summary `results`): of each wheel, the peak drag ratio and sinkage ratio
// with their times, the largest number of contact nodes, a landing gear's peaks; of the soil, the
// largest strain energy of the hour-glass energy ratio. From the history records of the run.
#include <algorithm>
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "solver/history_record.hpp"
#include "solver/state_archive.hpp"

namespace wheelsoil {

// The peaks of one wheel's columns (its instance's prefix: "" of the single wheel).
struct WheelPeaks {
  std::string prefix;
  double peak_drag_ratio = -1e300, t_peak_drag = 0.0;
  double peak_sinkage_ratio = -1e300, t_peak_sinkage = 0.0;
  int max_contact_nodes = 0;
  bool any_wheel = false;
  // Landing gear (wheel.motion = "gear"): peaks of the strut, and the spin-up time, the first
  // time after the first contact at which |slip| < 5 %.
  bool any_gear = false;
  double peak_strut_force = -1e300, t_peak_strut_force = 0.0, peak_stroke = -1e300, t_peak_stroke = 0.0;
  double t_first_contact = -1.0, t_spin_up = -1.0;
  // The wheel centre's x at the first row with contact (the touch-down point of the rut,
  // output/surface_rut.hpp); touched_down is false until then.
  bool touched_down = false;
  double x_touchdown = 0.0;

  double value(const HistoryRecord& h, const char* name) const { return h.value(prefix, name); }

  void add_gear(const HistoryRecord& h) {
    const double force = value(h, "strut_force");
    if (!std::isfinite(force)) return;
    any_gear = true;
    if (force > peak_strut_force) peak_strut_force = force, t_peak_strut_force = h.time();
    const double stroke = value(h, "strut_stroke");
    if (stroke > peak_stroke) peak_stroke = stroke, t_peak_stroke = h.time();
    if (t_first_contact < 0.0 && value(h, "n_contact") > 0) t_first_contact = h.time();
    if (t_first_contact >= 0.0 && t_spin_up < 0.0 && std::abs(value(h, "slip")) < 0.05) t_spin_up = h.time();
  }

  void add(const HistoryRecord& h) {
    add_gear(h);
    const double drag_ratio = value(h, "drag_ratio");
    if (!std::isfinite(drag_ratio)) return;
    any_wheel = true;
    const double sinkage_ratio = value(h, "sinkage_ratio");
    if (drag_ratio > peak_drag_ratio) peak_drag_ratio = drag_ratio, t_peak_drag = h.time();
    if (sinkage_ratio > peak_sinkage_ratio) peak_sinkage_ratio = sinkage_ratio, t_peak_sinkage = h.time();
    max_contact_nodes = std::max(max_contact_nodes, int(value(h, "n_contact")));
    if (!touched_down && value(h, "n_contact") > 0) touched_down = true, x_touchdown = value(h, "x_w");
  }
  // Adds the peaks to `j` (nothing before the wheel's first row with a drag ratio).
  void add_results(nlohmann::json& j) const {
    if (!any_wheel) return;
    j["peak_drag_ratio"] = peak_drag_ratio;
    j["t_peak_drag"] = t_peak_drag;
    j["peak_sinkage_ratio"] = peak_sinkage_ratio;
    j["t_peak_sinkage"] = t_peak_sinkage;
    j["max_contact_nodes"] = max_contact_nodes;
    if (any_gear) {
      j["peak_strut_force"] = peak_strut_force;
      j["t_peak_strut_force"] = t_peak_strut_force;
      j["peak_stroke"] = peak_stroke;
      j["t_peak_stroke"] = t_peak_stroke;
      // Time from the first contact to spin-up; null when the wheel never spun up.
      j["spin_up_time"] = t_spin_up >= 0.0 ? nlohmann::json(t_spin_up - t_first_contact) : nlohmann::json(nullptr);
    }
  }
  // Field by field: the struct has padding, whose bytes must not reach the checkpoint.
  void visit(Archive& a) {
    for (double* v : {&peak_drag_ratio, &t_peak_drag, &peak_sinkage_ratio, &t_peak_sinkage}) a.value("results.value", *v);
    a.value("results.max_contact_nodes", max_contact_nodes);
    a.value("results.any_wheel", any_wheel);
    a.value("results.any_gear", any_gear);
    for (double* v : {&peak_strut_force, &t_peak_strut_force, &peak_stroke, &t_peak_stroke, &t_first_contact, &t_spin_up})
      a.value("results.gear", *v);
    a.value("results.touched_down", touched_down);
    a.value("results.x_touchdown", x_touchdown);
  }
};

// The peaks of the soil's columns: the largest strain energy of the hour-glass energy ratio, and
// the largest stored elastic energy.
struct ResultsTracker {
  double max_strain_energy = 0.0;  // J/m, over the history rows
  double max_stored_elastic_energy = 0.0;  // J/m, over the history rows (model.md 3.6)

  void add(const HistoryRecord& h) {
    // The internal energy of the hour-glass ratio: the stress work, stored and dissipated
    // plastically (strain_energy is the part that plastic flow did not dissipate).
    const double plastic = h.has("energy_plastic") ? h.value("energy_plastic") : 0.0;
    max_strain_energy = std::max(max_strain_energy, h.value("strain_energy") + plastic);
    if (h.has("stored_elastic_energy"))
      max_stored_elastic_energy = std::max(max_stored_elastic_energy, h.value("stored_elastic_energy"));
  }
  void visit(Archive& a) {
    a.value("results.max_strain_energy", max_strain_energy);
    a.value("results.max_stored_elastic_energy", max_stored_elastic_energy);
  }
};

}  // namespace wheelsoil
