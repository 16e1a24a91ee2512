#include "output/surface_rut.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "output/output_files.hpp"

namespace wheelsoil {

std::vector<SurfaceNodeState> surface_state(const SoilModel& soil) {
  const StructuredMesh& m = soil.mesh();
  std::vector<SurfaceNodeState> out;
  for (int i = 0; i <= m.imax; ++i) {
    const std::size_t n = m.node(i, 0);
    out.push_back({m.x[n], soil.x(n), soil.nodes().ux[n], soil.nodes().uy[n], m.y[n]});
  }
  return out;
}

std::optional<RutMeasure> measure_rut(const std::vector<SurfaceNodeState>& surface,
                                      double x_touchdown, double x_rear, double contact_length) {
  const double from = x_touchdown + contact_length, to = x_rear - contact_length;
  double sum = 0.0, deepest = -HUGE_VAL;
  int count = 0;
  for (const SurfaceNodeState& s : surface)
    if (s.x0 >= from && s.x0 <= to) sum += s.uy, deepest = std::max(deepest, s.uy), ++count;
  if (count == 0) return std::nullopt;
  return RutMeasure{sum / count, deepest, from, to, count};
}

std::string rut_missing_reason(double x_touchdown, double x_rear, double contact_length) {
  char text[320];
  const double travel = x_rear - x_touchdown;
  if (travel < 2.0 * contact_length)
    std::snprintf(text, sizeof text,
                  "no stretch behind the wheel: the rear of its contact patch is %.3g m %s the touch-down "
                  "point, less than the two contact lengths (2 x %.3g m) left out where it came down and "
                  "where it still presses",
                  std::abs(travel), travel >= 0.0 ? "past" : "behind", contact_length);
  else
    std::snprintf(text, sizeof text, "no surface node in the stretch behind the wheel, x0 in [%.4g, %.4g] m",
                  x_touchdown + contact_length, x_rear - contact_length);
  return text;
}

const char* rut_kind(bool plastic_soil) { return plastic_soil ? "rut" : "residual depression"; }

void write_surface_csv(const std::filesystem::path& file,
                       const std::vector<SurfaceNodeState>& surface) {
  std::string text = "i,x0,x,ux,uy,y0\n";
  char line[200];
  for (std::size_t i = 0; i < surface.size(); ++i) {
    const SurfaceNodeState& s = surface[i];
    std::snprintf(line, sizeof line, "%zu,%.10g,%.10g,%.10g,%.10g,%.10g\n", i, s.x0, s.x, s.ux, s.uy, s.y0);
    text += line;
  }
  write_file_atomically(file, text);
}

}  // namespace wheelsoil
