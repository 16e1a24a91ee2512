#pragma once
// Virtual gauges (model.md 12): at initial positions (x, y); per probe and output step, the nearest
// node's displacement and velocity and the containing element's stress, in probes.csv with the
// columns time, probe, x, y, ux, uy, vx, vy, sxx, syy, sxy.
#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "solver/soil_model.hpp"

namespace wheelsoil {

class ProbeWriter {
 public:
  // Locates the probes in the initial mesh. Throws std::invalid_argument for a probe outside it.
  ProbeWriter(const SoilModel& soil, const std::vector<std::array<double, 2>>& probes);
  ~ProbeWriter();
  ProbeWriter(const ProbeWriter&) = delete;
  ProbeWriter& operator=(const ProbeWriter&) = delete;
  // Writes the header; with offset >= 0 (a restart) truncates the file to it and appends.
  void open(const std::filesystem::path& file, long offset = -1);
  long position();  // file size after a flush, -1 when there are no probes
  void write(const SoilModel& soil, double time);
  void flush();
  bool empty() const { return probes_.empty(); }

 private:
  struct Probe {
    double x, y;
    std::size_t node, element;
    double node_x0;  // the node's reference x at the start: a window that follows the wheel moves it
  };
  std::vector<Probe> probes_;
  std::FILE* file_ = nullptr;
  std::string row_;  // the text of a step's rows, made before they are written
};

// Index of the element of the initial mesh that contains (x, y), or the one with the nearest
// centroid when none does (a point on the boundary).
std::size_t locate_element(const StructuredMesh& mesh, double x, double y);

}  // namespace wheelsoil
