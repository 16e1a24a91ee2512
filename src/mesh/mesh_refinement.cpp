#include "mesh/mesh_refinement.hpp"

namespace wheelsoil {

int refined_line_count(int lines, int refine) {
  return (lines - 1) * refine + 1;
}

double packing_per_interval(double beta, int intervals) {
  return intervals > 0 ? beta * (1.0 / double(intervals)) : 0.0;
}

}  // namespace wheelsoil
