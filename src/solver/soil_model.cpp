#include "solver/soil_model.hpp"

#include <malloc.h>
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <iomanip>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "boundary/transmitting_boundary.hpp"
#include "material/incremental_rotation.hpp"
#include "material/plastic_state.hpp"
#include "solver/dof_updates.hpp"
#include "solver/element_geometry.hpp"
#include "solver/element_quality.hpp"
#include "solver/flanagan_belytschko.hpp"
#include "solver/node_kernels.hpp"
#include "solver/soil_sides.hpp"

namespace wheelsoil {

namespace {

std::string inverted_text(std::size_t e, int ei, int ej, double a, const ElementGeometry& g) {
  const std::array<double, 4> jac = corner_jacobians(g);
  std::ostringstream s;
  s << std::setprecision(4) << "element " << e << " (i=" << ei << ", j=" << ej << ") is inverted (area " << a
    << " m^2; corner Jacobians";
  for (int k = 0; k < 4; ++k) s << (k ? ", " : " ") << "J" << k + 1 << " = " << jac[std::size_t(k)];
  s << " m^2 at the corners";
  for (int k = 0; k < 4; ++k) s << (k ? ", " : " ") << "(" << g.x[k] << ", " << g.y[k] << ")";
  s << " m)";
  return s.str();
}

}  // namespace

const ChoiceWords<Kinematics>& kinematics_words() {
  static const ChoiceWords<Kinematics> words{{"small-strain", Kinematics::small_strain},
                                             {"updated-lagrangian", Kinematics::updated_lagrangian}};
  return words;
}

const ChoiceWords<HourglassControl>& hourglass_words() {
  static const ChoiceWords<HourglassControl> words{
      {"flanagan-belytschko", HourglassControl::flanagan_belytschko},
      {"flanagan-belytschko-viscous", HourglassControl::flanagan_belytschko_viscous},
      {"assumed-strain", HourglassControl::assumed_strain},
      {"last-harkness", HourglassControl::last_harkness},
      {"none", HourglassControl::none}};
  return words;
}

InvertedElementError::InvertedElementError(std::size_t e, int ei, int ej, double a, const ElementGeometry& g)
    : std::runtime_error(inverted_text(e, ei, ej, a, g)),
      element(e),
      i(ei),
      j(ej),
      area(a),
      corners(g),
      corner_jacobian(corner_jacobians(g)) {}

namespace {

// Largest angle, rad, that an edge of a roller side may make with the coordinate axis along the
// side. A roller prescribes the velocity component along the other axis (4.3), which is the
// normal one only on an axis-aligned side; on a side inclined by theta it would leave a normal
// velocity of order theta v_t and suppress a tangential one of the same order. 1e-6 rad lies far
// above the round-off of a straight side that a grid generator produces in floating point
// (coordinate errors of 1e-16 of the domain size over edges of at least 1e-4 of it: below
// 1e-11 rad) and far below any inclination meant as geometry (1e-6 rad is a 10 micrometre offset
// over a 10 m side), and the error it admits, 1e-6 of the tangential velocity, lies far below
// the discretisation error of any usable grid.
constexpr double kRollerAxisTolerance = 1e-6;

// Largest angle between an edge of the side (initial geometry) and the axis along the side
// (x for surface and bottom, y for rear and front), rad, in [0, pi/2].
double largest_axis_angle(const StructuredMesh& mesh, BoundarySide side) {
  const bool along_x = runs_along_x(side);
  double largest = 0.0;
  for (int s = 0; s < side_edge_count(mesh, side); ++s) {
    const std::size_t a = side_node(mesh, side, s), b = side_node(mesh, side, s + 1);
    const double dx = std::abs(mesh.x[b] - mesh.x[a]), dy = std::abs(mesh.y[b] - mesh.y[a]);
    largest = std::max(largest, along_x ? std::atan2(dy, dx) : std::atan2(dx, dy));
  }
  return largest;
}

// A roller side must be axis-aligned (kRollerAxisTolerance); throws std::invalid_argument
// naming the side, the largest angle and the remedy otherwise.
void require_axis_aligned_roller(const StructuredMesh& mesh, BoundarySide side) {
  const double angle = largest_axis_angle(mesh, side);
  if (angle <= kRollerAxisTolerance) return;
  const bool along_x = runs_along_x(side);
  std::ostringstream message;
  message.precision(3);
  message << "the " << boundary_side_name(side) << " side is a roller, but an edge of it makes "
          << angle << " rad with the " << (along_x ? 'x' : 'y') << " axis (at most "
          << kRollerAxisTolerance << " rad allowed): a roller prescribes the "
          << (along_x ? 'y' : 'x')
          << " velocity, which is the normal one only on an axis-aligned side; use fixed or "
             "transmitting, or straighten the side";
  throw std::invalid_argument(message.str());
}

// The allocator's placement of the field arrays. glibc maps every allocation above 128 KiB on
// pages of its own, so that the arrays of a large mesh (one double per node or element) all
// start at the same offset in a 4 KiB page; the processor then takes the loads of one array for
// loads of the data just stored to another at the same page offset (4K aliasing) and waits for
// them: at 400 x 100 elements this cost 30 % of a step (docs/performance.md). Allocations up to
// 32 MiB (4 million nodes) are taken from the heap instead, one after the other, at offsets that
// differ. Set once per process, before the first model allocates its arrays.
void place_field_arrays_on_the_heap() {
  static const bool placed = [] { return mallopt(M_MMAP_THRESHOLD, 32 << 20) == 1; }();
  (void)placed;
}

}  // namespace

SoilModel::SoilModel(StructuredMesh mesh, std::unique_ptr<ConstitutiveModel> model,
                     SoilSettings settings, BoundaryConditions boundaries)
    : mesh_(std::move(mesh)),
      model_(std::move(model)),
      settings_(settings),
      boundaries_(boundaries) {
  place_field_arrays_on_the_heap();
  std::vector<double>(mesh_.x).swap(mesh_.x);  // the mesh's copies, placed as the rest
  std::vector<double>(mesh_.y).swap(mesh_.y);
  if (mesh_.imax < 1 || mesh_.jmax < 1) throw std::invalid_argument("mesh has no elements");
  parallel_ = mesh_.element_count() >= kParallelThreshold;
  if (!(settings_.density > 0.0)) throw std::invalid_argument("soil density must be positive");
  if (!(settings_.hourglass_strength >= 0.0 && settings_.hourglass_strength <= 1.0))
    throw std::invalid_argument("hourglass_strength must lie in [0, 1]");
  if (settings_.mesh_motion == MeshMotion::ale && settings_.kinematics != Kinematics::updated_lagrangian)
    throw std::invalid_argument("an ALE soil needs updated-Lagrangian kinematics");
  for (BoundarySide s : kAllSides)
    if (boundaries_[s] == BoundaryType::roller) require_axis_aligned_roller(mesh_, s);
  const std::size_t nn = mesh_.node_count(), ne = mesh_.element_count();
  for (auto* v : {&nodes_.ux, &nodes_.uy, &nodes_.vx,   &nodes_.vy, &nodes_.ax, &nodes_.ay,
                  &nodes_.fx, &nodes_.fy, &nodes_.mass, &fres_x_,   &fres_y_,   &fbnd_x_,
                  &fbnd_y_,   &ux_prev_,  &uy_prev_,    &fint_x_,   &fint_y_,   &fload_x_,
                  &fload_y_,  &dash_x_,   &dash_y_,     &fhg_x_,    &fhg_y_,    &fconst_y_,
                  &fbase_x_,  &fbase_y_})
    v->assign(nn, 0.0);
  nodes_.fixed_x.assign(nn, 0);
  nodes_.fixed_y.assign(nn, 0);
  for (auto* v : {&area0_, &area_, &density_, &gx13_, &gx24_, &gy13_, &gy24_,  &exx_,  &eyy_,
                  &exy_,   &sxx_,  &syy_,     &sxy_,  &szz_,  &sxx0_, &syy0_,  &sxy0_, &szz0_,
                  &f1x_,   &f1y_,  &f2x_,     &f2y_,  &hgx_,  &hgy_,  &hg_qx_, &hg_qy_})
    v->assign(ne, 0.0);
  for (auto& m : mk_) m.assign(ne, 0.0);
  if (hourglass_forces_active()) hg_c13_.assign(ne, 0.0), hg_c24_.assign(ne, 0.0);
  make_element_chunks();
  interior_row_done_.assign(std::size_t(mesh_.jmax + 1), 0);
  reserve_row_buffers(thread_team().size());
  const std::size_t blocks = chunks_.size();
  block_min_dt2_.assign(blocks, 0.0);
  block_inverted_.assign(blocks, -1);
  block_quality_.assign(blocks, ChunkStability{});
  row_sums_.assign(std::size_t(mesh_.jmax + 1), 0.0);
  row_energy_.assign(kEnergyTerms * std::size_t(mesh_.jmax + 1), 0.0);
  row_work_.assign(std::size_t(mesh_.jmax + 1), NodeWorkCoefficients{});
  coupled_.assign(nn, 0);
  on_boundary_.assign(nn, 0);
  inv_mass_.assign(nn, 0.0);
  model_->allocate_history(ne);
  state_variables_ = model_->state_variables();
  compute_initial_state();
}

ElementFields SoilModel::fields_view() {
  return {exx_.data(), eyy_.data(), exy_.data(), sxx_.data(),
          syy_.data(), sxy_.data(), szz_.data()};
}

double SoilModel::evaluate_forces(double t, double dt_since_last, const SoilDrift* drift) {
  // The central difference's evaluation of an undamped soil makes the interior nodes'
  // accelerations in its gather (node_kernels.hpp, interior_node_accelerations).
  interior_accelerated_ = drift != nullptr && settings_.damping == 0.0;
  accelerated_with_ = drift ? *drift : SoilDrift{};
  element_pass(dt_since_last, drift);
  for (std::size_t b = 0; b < block_inverted_.size(); ++b) {
    if (block_inverted_[b] >= 0) {
      const std::size_t e = std::size_t(block_inverted_[b]);
      throw InvertedElementError(e, int(e % std::size_t(mesh_.imax)),
                                 int(e / std::size_t(mesh_.imax)), area_[e], current_geometry(e));
    }
  }
  double min_dt2 = std::numeric_limits<double>::infinity();
  for (std::size_t b = 0; b < block_min_dt2_.size(); ++b) {
    if (block_min_dt2_[b] < min_dt2) min_dt2 = block_min_dt2_[b], critical_chunk_ = b;
  }
  node_pass(t);
  if (measures_quality_now()) measure_mesh_quality();
  first_evaluation_ = false;
  element_updates_ += element_count();
  if (base_inverse_dt2_ > 0.0) return 1.0 / std::sqrt(1.0 / min_dt2 + base_inverse_dt2_);
  return std::sqrt(min_dt2);
}

std::vector<std::vector<double>*> SoilModel::state_arrays() {
  return {&nodes_.ux, &nodes_.uy, &nodes_.vx, &nodes_.vy, &nodes_.ax, &nodes_.ay,
          &nodes_.fx, &nodes_.fy, &ux_prev_,  &uy_prev_,  &exx_,      &eyy_,
          &exy_,      &sxx_,      &syy_,      &sxy_,      &szz_,      &area_,
          &density_,  &hg_qx_,    &hg_qy_,    &fhg_x_,    &fhg_y_,
          // What the remap of an ALE soil changes (model.md 2.10), constant otherwise.
          &area0_, &mk_[0], &mk_[1], &mk_[2], &mk_[3], &nodes_.mass, &inv_mass_, &fres_x_, &fres_y_,
          &fconst_y_, &sxx0_, &syy0_, &sxy0_, &szz0_,
          // What the shifts of a window that follows the wheel change (model.md 2.11).
          &mesh_.x, &mesh_.y};
}

void SoilModel::visit(Archive& a) {
  for (auto* v : state_arrays()) a.array("soil.array", *v);
  a.raw("soil.model_history", model_->history_data(), model_->history_size() * sizeof(double));
  a.value("soil.energies", energies_);
  a.value("soil.first_evaluation", first_evaluation_);
  a.value("soil.element_updates", element_updates_);
  a.value("soil.kinetic_after_update", kinetic_after_update_);
  a.value("soil.remaps", remaps_);
  a.value("soil.departed_dissipation", departed_dissipation_);
  // The last shape and hour-glass measurement (2.9), which the history reports until the next.
  for (double* v : {&quality_.min_scaled_jacobian, &quality_.min_corner_angle_deg, &quality_.max_corner_angle_deg,
                    &quality_.max_aspect_ratio, &quality_.worst_corner_angle_deg, &quality_.worst_centroid_x,
                    &quality_.hourglass_stored, &quality_.elastic_stored})
    a.value("soil.quality", *v);
  a.value("soil.quality.worst_element", quality_.worst_element);
}

bool SoilModel::nodes_finite() const {
  // On the team as the last pass left it (its size changes only in thread_team()).
  const std::size_t row = std::size_t(mesh_.imax) + 1;
  std::atomic<bool> finite{true};
  auto scan = [&](std::size_t m) {
    const auto [j0, j1] = node_rows_of(m);
    const std::size_t n0 = j0 * row, count = (j1 - j0) * row;
    if (!wheelsoil::nodes_finite(nodes_.ux.data() + n0, nodes_.uy.data() + n0,
                                 nodes_.vx.data() + n0, nodes_.vy.data() + n0,
                                 nodes_.ax.data() + n0, nodes_.ay.data() + n0, count))
      finite.store(false, std::memory_order_relaxed);
  };
  team_->run(scan);
  return finite.load(std::memory_order_relaxed);
}

std::size_t SoilModel::critical_element() const {
  // The first element of the critical chunk whose squared stable step, evaluated as the element
  // pass does (element_kernels.cpp), equals the chunk's smallest.
  const ElementChunk& chunk = chunks_[critical_chunk_];
  const double c11 = stable_modulus_;  // the one the element pass took
  for (std::size_t e = chunk.e0; e < chunk.e0 + chunk.count; ++e) {
    const auto nd = mesh_.element_nodes(e);
    ElementGeometry g;
    for (int q = 0; q < 4; ++q) g.x[q] = x(nd[std::size_t(q)]), g.y[q] = y(nd[std::size_t(q)]);
    if (g.shortest_distance2() * density_[e] / c11 == block_min_dt2_[critical_chunk_]) return e;
  }
  return chunk.e0;
}

ElementGeometry SoilModel::current_geometry(std::size_t e) const {
  const auto nd = mesh_.element_nodes(e);
  ElementGeometry g;
  for (int q = 0; q < 4; ++q) g.x[q] = x(nd[std::size_t(q)]), g.y[q] = y(nd[std::size_t(q)]);
  return g;
}

void SoilModel::measure_mesh_quality() {
  // The chunks' extremes, then the element of the smallest scaled Jacobian in its chunk, found as
  // the kernel found it (element_quality.hpp), on the geometry of the evaluation.
  MeshQuality& m = quality_;
  m = MeshQuality{};
  double min_sine = 1e300, max_cosine = -1e300, min_cosine = 1e300;
  std::size_t worst_chunk = 0;
  for (std::size_t b = 0; b < block_quality_.size(); ++b) {
    const ChunkStability& q = block_quality_[b];
    if (q.min_sine < min_sine) min_sine = q.min_sine, worst_chunk = b;
    max_cosine = std::max(max_cosine, q.max_cosine);
    min_cosine = std::min(min_cosine, q.min_cosine);
    m.max_aspect_ratio = std::max(m.max_aspect_ratio, q.max_aspect);
    m.hourglass_stored += q.hourglass_stored;  // in chunk order
  }
  constexpr double deg = 180.0 / 3.14159265358979323846;
  m.min_scaled_jacobian = min_sine;
  m.min_corner_angle_deg = std::acos(std::clamp(max_cosine, -1.0, 1.0)) * deg;
  m.max_corner_angle_deg = std::acos(std::clamp(min_cosine, -1.0, 1.0)) * deg;
  const ElementChunk& chunk = chunks_[worst_chunk];
  m.worst_element = chunk.e0;
  for (std::size_t e = chunk.e0; e < chunk.e0 + chunk.count; ++e)
    if (element_quality(current_geometry(e)).min_sine == min_sine) {
      m.worst_element = e;
      break;
    }
  const ElementGeometry g = current_geometry(m.worst_element);
  m.worst_centroid_x = 0.25 * (g.x[0] + g.x[1] + g.x[2] + g.x[3]);
  m.worst_corner_angle_deg = worst_corner_angle_deg(g);
  m.elastic_stored = model_->stored_energy(fields_view(), {sxx0_.data(), syy0_.data(), sxy0_.data(), szz0_.data()},
                                           area_.data(), 0, element_count());
}

double SoilModel::sum_rows(const std::vector<double>& rows) {
  double total = 0.0;  // in row order: the same result for any thread count
  for (double r : rows) total += r;
  return total;
}

double SoilModel::kinetic_energy() const {
  double ke = 0.0;
  for (std::size_t n = 0; n < node_count(); ++n)
    ke += 0.5 * nodes_.mass[n] * (nodes_.vx[n] * nodes_.vx[n] + nodes_.vy[n] * nodes_.vy[n]);
  return ke;
}

double SoilModel::plastic_dissipation() const {
  const PlasticState* plastic = model_->plastic_state();
  // With the columns that left a window that follows the wheel (model.md 2.11).
  return plastic ? plastic->total_dissipation() + departed_dissipation_ : 0.0;
}

double SoilModel::constant_force_work() const {
  // The exact work of these constant forces, W = sum (m g + f_res) . u, equals the booked one
  // up to the half update still to come; the booked one is used so that the balance is exact.
  return energies_.constant_force_work;
}

// E' = E / (1 - nu^2) of plane strain, C11 (1 - nu_bar^2) with nu_bar = nu / (1 - nu): the modulus
// of a bending strain whose lateral stress is free (2.7.3).
double SoilModel::bending_modulus() const {
  const double nu = model_->poisson_ratio(), nu_bar = nu / (1.0 - nu);
  return model_->constrained_modulus() * (1.0 - nu_bar * nu_bar);
}

double SoilModel::dilatational_wave_speed() const {
  return std::sqrt(model_->constrained_modulus() / settings_.density);
}
double SoilModel::shear_wave_speed() const {
  return std::sqrt(model_->shear_modulus() / settings_.density);
}

}  // namespace wheelsoil
