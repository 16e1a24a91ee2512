#include "grid/soil_mesh.hpp"

#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>

#include "grid/grid_spec.hpp"
#include "mesh/grid_quality.hpp"
#include "mesh/mesh_refinement.hpp"
#include "scenario/input_error.hpp"

namespace wheelsoil {

namespace {

// Refuses a domain.grid that is not a readable file, saying what a relative path is relative to.
void check_grid_file(const Scenario& s) {
  const std::filesystem::path& p = *s.domain.grid_file;
  std::error_code ec;
  if (std::filesystem::is_regular_file(p, ec)) return;
  const std::string folder = s.file ? "'" + s.file->parent_path().string() + "'"
                                    : std::string("none: the working directory");
  throw InputError((s.file ? s.file->string() : std::string("<scenario>")) +
                   ": key 'domain.grid': expected a grid file (model.md 6.4); a relative path is "
                   "relative to the folder of the scenario file (" +
                   folder + "); found '" + p.string() + "', which is not a readable file");
}

// The grid file's or the surface curve's grid spec, refined: the per-line packing of a grid
// file ([grid] line_packing_y, model.md 6.4) is divided by the refinement to keep its grading.
GridSpec generated_grid_spec(const Scenario& s) {
  const DomainParameters& d = s.domain;
  if (d.grid_file) {
    check_grid_file(s);
    GridSpec spec = load_grid_file(*d.grid_file);
    spec.nodes_x = refined_line_count(spec.nodes_x, d.refine);
    spec.nodes_y = refined_line_count(spec.nodes_y, d.refine);
    spec.line_packing_x *= 1.0 / double(d.refine);
    spec.line_packing_y *= 1.0 / double(d.refine);
    return spec;
  }
  const std::filesystem::path source = s.file ? *s.file : std::filesystem::path("<scenario>");
  const int nodes_x = refined_line_count(d.nodes_x, d.refine);
  const int nodes_y = refined_line_count(d.nodes_y, d.refine);
  return grid_spec_for_surface(
      d.length, d.depth, nodes_x, nodes_y, packing_per_interval(d.packing_x, nodes_x - 1),
      packing_per_interval(d.packing_y, nodes_y - 1), *d.surface_curve, source);
}

}  // namespace

ColumnMesher column_mesher(const Scenario& s) {
  const DomainParameters& d = s.domain;
  const int nodes_x = refined_line_count(d.nodes_x, d.refine);
  const int nodes_y = refined_line_count(d.nodes_y, d.refine);
  ColumnMesher::Surface surface;
  if (d.surface_curve) {
    const std::filesystem::path source = s.file ? *s.file : std::filesystem::path("<scenario>");
    const double runway_end = d.length + d.runway_length.value_or(0.0);
    try {
      BoundaryCurve curve = runway_surface_curve(d.length / double(nodes_x - 1), runway_end, *d.surface_curve, source);
      // Beyond the curve's end (the last columns a run may reach past the runway), its end value.
      surface = [curve = std::move(curve)](double x) { return curve.y_at(x); };
    } catch (const GridInputError& e) {
      throw InputError(e.what());
    }
  }
  return ColumnMesher(d.length, d.depth, nodes_x, nodes_y, packing_per_interval(d.packing_y, nodes_y - 1),
                      std::move(surface));
}

StructuredMesh build_mesh(const Scenario& s) {
  const DomainParameters& d = s.domain;
  if (d.follow_wheel) return column_mesher(s).window();
  if (!d.grid_file && !d.surface_curve) return rectangle_mesh(d);  // checked by read_domain
  StructuredMesh mesh;
  try {
    mesh = generate_grid(generated_grid_spec(s)).mesh;
  } catch (const GridInputError& e) {
    throw InputError(e.what());
  }
  const GridCellCheck check = check_grid_cells(mesh);
  if (check.passes()) return mesh;
  char min_cell_size[32];
  std::snprintf(min_cell_size, sizeof min_cell_size, "%.3g", kMinCellSizeRatio);
  const std::string scenario = s.file ? s.file->string() : std::string("<scenario>");
  const std::string keys =
      d.grid_file
          ? "key 'domain.grid' (" + d.grid_file->string() +
                ": its [grid] nodes_x, nodes_y, packing_x, packing_y and boundaries)"
          : "keys 'domain.surface', 'domain.nodes_x', 'domain.nodes_y', 'domain.packing_x', "
            "'domain.packing_y'";
  throw InputError(
      scenario + ": " + keys + ", domain.refine = " + std::to_string(d.refine) +
      ": expected a generated grid without cells below " + std::string(min_cell_size) +
      " of the mean cell size, inverted or degenerate (model.md 6.1); found " + check.problem() +
      ". A weaker packing (packing_y / 2), fewer grid lines or a smoother boundary "
      "gives cells of more even size; `wheelsoil grid` shows the grid");
}

}  // namespace wheelsoil
