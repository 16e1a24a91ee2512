#include "output/surface_rut.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "material/plastic_state.hpp"
#include "output/output_files.hpp"

namespace wheelsoil {

namespace {

// -sum_j eps_p,yy h_j down the column of elements (i, j), j = 0..jmax-1.
double column_plastic_settlement(const SoilModel& soil, const PlasticState& plastic, int i) {
  const StructuredMesh& m = soil.mesh();
  const double* eyy = plastic.plastic_strain(1);
  double settlement = 0.0;
  for (int j = 0; j < m.jmax; ++j) {
    const auto nd = m.element_nodes(m.element(i, j));
    const double h = 0.5 * ((m.y[nd[3]] - m.y[nd[0]]) + (m.y[nd[2]] - m.y[nd[1]]));
    settlement -= eyy[m.element(i, j)] * h;
  }
  return settlement;
}

}  // namespace

std::vector<SurfaceNodeState> surface_state(const SoilModel& soil) {
  const StructuredMesh& m = soil.mesh();
  const PlasticState* plastic = soil.constitutive_model().plastic_state();
  std::vector<SurfaceNodeState> out;
  for (int i = 0; i <= m.imax; ++i) {
    const std::size_t n = m.node(i, 0);
    double uy_plastic = std::numeric_limits<double>::quiet_NaN();
    if (plastic) {
      // The mean of the columns on either side (one at the ends).
      const int left = std::max(i - 1, 0), right = std::min(i, m.imax - 1);
      uy_plastic = 0.5 * (column_plastic_settlement(soil, *plastic, left) +
                          column_plastic_settlement(soil, *plastic, right));
    }
    out.push_back({m.x[n], soil.x(n), soil.nodes().ux[n], soil.nodes().uy[n], uy_plastic});
  }
  return out;
}

std::optional<RutMeasure> measure_rut(const std::vector<SurfaceNodeState>& surface,
                                      double x_touchdown, double x_rear, double contact_length) {
  const double from = x_touchdown + contact_length, to = x_rear - contact_length;
  double sum = 0.0;
  int count = 0;
  for (const SurfaceNodeState& s : surface)
    if (s.x0 >= from && s.x0 <= to) sum += s.uy, ++count;
  if (count == 0) return std::nullopt;
  return RutMeasure{sum / count, from, to, count};
}

void write_surface_csv(const std::filesystem::path& file,
                       const std::vector<SurfaceNodeState>& surface) {
  const bool plastic = !surface.empty() && !std::isnan(surface.front().uy_plastic);
  std::string text = plastic ? "i,x0,x,ux,uy,uy_plastic\n" : "i,x0,x,ux,uy\n";
  char line[256];
  for (std::size_t i = 0; i < surface.size(); ++i) {
    const SurfaceNodeState& s = surface[i];
    int n = std::snprintf(line, sizeof line, "%zu,%.10g,%.10g,%.10g,%.10g", i, s.x0, s.x, s.ux, s.uy);
    if (plastic) n += std::snprintf(line + n, sizeof line - std::size_t(n), ",%.10g", s.uy_plastic);
    text += std::string(line) + "\n";
  }
  write_file_atomically(file, text);
}

}  // namespace wheelsoil
