#include "run/run_guards.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string_view>

namespace wheelsoil {

namespace {

// First node with a non-finite displacement, velocity or acceleration, or -1.
long long first_non_finite_node(const SoilModel& soil) {
  const NodalState& s = soil.nodes();
  if (soil.nodes_finite()) return -1;
  for (std::size_t n = 0; n < soil.node_count(); ++n)
    if (!std::isfinite(s.ux[n] + s.uy[n] + s.vx[n] + s.vy[n] + s.ax[n] + s.ay[n])) return (long long)n;
  return -1;
}

std::string at(long long step, double t) {
  std::ostringstream s;
  s << "step " << step << ", t = " << t << " s";
  return s.str();
}

}  // namespace

std::optional<std::string> RunGuards::check(long long step, const HistoryRecord& row, const SoilModel& soil,
                                            const Integrator& integrator,
                                            const std::vector<const SoilContactInterface*>& contacts) {
  const StructuredMesh& mesh = soil.mesh();
  const double t = row.time();
  const double kinetic = row.total(ColumnRole::kinetic), work = row.total(ColumnRole::external_work);
  if (const long long n = first_non_finite_node(soil); n >= 0 || !std::isfinite(kinetic + work)) {
    std::ostringstream s;
    s << "non-finite value at " << at(step, t);
    if (n >= 0) s << ", node " << n << " (i=" << n % (mesh.imax + 1) << ", j=" << n / (mesh.imax + 1) << ")";
    else s << " in the wheel state";
    s << ": the solution diverged; likely cause: a time step above the stability limit "
         "(reduce solver.safety, at most 1) or a mesh too coarse for the sinkage";
    return s.str();
  }
  const double supplied = std::max(std::abs(work + initial_kinetic_), limits_.energy_floor);
  // With the energy-consistent internal work, a diverging solution keeps kinetic + internal work
  // close to the energy supplied (the internal work goes negative as fast as the kinetic energy
  // grows), so their sum would not trip the guard. Stored plus dissipated strain energy cannot be
  // negative: only its positive part counts.
  const double energy = kinetic + std::max(row.total(ColumnRole::internal), 0.0);
  if (energy > limits_.energy_growth_factor * supplied) {
    std::ostringstream s;
    s << "energy growth at " << at(step, t) << ": kinetic + strain energy " << energy << " J/m is more than "
      << limits_.energy_growth_factor << " times the energy supplied (" << supplied
      << " J/m), near element " << soil.critical_element()
      << "; likely cause: a time step above the stability limit (reduce solver.safety, at most 1)";
    return s.str();
  }
  if (integrator.stable_dt() < limits_.time_step_collapse * initial_stable_dt_) {
    const std::size_t e = soil.critical_element();
    std::ostringstream s;
    s << "time-step collapse at " << at(step, t) << ": the stable time step " << integrator.stable_dt()
      << " s is below " << limits_.time_step_collapse << " of the initial " << initial_stable_dt_
      << " s, set by element " << e << " (i=" << e % std::size_t(mesh.imax) << ", j=" << e / std::size_t(mesh.imax)
      << "), which is collapsing; likely cause: a mesh too coarse for the deformation under the wheel";
    return s.str();
  }
  // A wheel deeper than its own diameter below the original surface has passed through the soil
  // (between contact points, or with the surface it carried, model.md 5.2): what follows is no longer
  // wheel-soil interaction. Every wheel's column (its prefix names it); none without a wheel.
  for (const HistoryColumn& c : row.columns()) {
    if (std::string_view(c.name) != "sinkage_ratio" || !(c.value > limits_.sinkage_ratio_through)) continue;
    const std::string_view prefix(c.prefix);
    const std::string wheel =
        prefix.empty() ? "wheel" : "wheel " + std::string(prefix.substr(0, prefix.size() - 1));
    std::ostringstream s;
    s << "the " << wheel << " went through the soil surface at " << at(step, t) << ": sinkage "
      << c.value << " radii, deeper than its diameter; likely cause: a mesh too coarse for the "
         "flow of the soil under the wheel (domain.refine), or a time step too large for the "
         "contact (reduce solver.safety)";
    return s.str();
  }
  unsettled_run_.resize(contacts.size(), 0);
  for (std::size_t k = 0; k < contacts.size(); ++k)
    if (auto reason = check_contact(k, step, row, *contacts[k])) return reason;
  return std::nullopt;
}

std::optional<std::string> RunGuards::check_contact(std::size_t k, long long step, const HistoryRecord& row,
                                                    const SoilContactInterface& contact) {
  const double t = row.time();
  const InstanceName& name = contact.body().instance();
  int& unsettled = unsettled_run_[k];
  unsettled = contact.observables().stick_slip_settled ? 0 : unsettled + 1;
  if (unsettled >= limits_.unsettled_contact_steps) {
    const ContactObservables& o = contact.observables();
    std::ostringstream s;
    s << (name.named() ? "the wheel " + name.name() + "'s contact" : std::string("contact")) << " iterations did not settle at "
      << at(step, t) << " for " << unsettled << " consecutive steps (contact nodes " << o.first_node << ".."
      << o.last_node
      << "): stick and slip states keep changing; likely cause: a time step too large for the "
         "contact (reduce solver.safety) or too few contact.max_iterations";
    return s.str();
  }
  return std::nullopt;
}

}  // namespace wheelsoil
