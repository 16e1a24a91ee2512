#pragma once
// A run described by one TOML scenario file (model.md 9, 12). Every key has a default, so an empty
// file (or no file) is the reference landing of model.md 8 on soil A. docs/scenario.md lists the
// keys.
#include <toml++/toml.h>

#include <array>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "boundary/boundary_conditions.hpp"
#include "gear/gear_parameters.hpp"
#include "material/model_factory.hpp"
#include "mesh/structured_mesh.hpp"
#include "solver/instance_name.hpp"
#include "solver/integrator.hpp"
#include "solver/soil_model.hpp"
#include "wheel/wheel_parameters.hpp"

namespace wheelsoil {

struct DomainParameters {
  double length = 12 * 0.3048;  // m (12 ft, the double of "12 ft")
  double depth = 4 * 0.3048;    // m (4 ft)
  int nodes_x = 45;             // grid lines along x (i = 0..44) before refinement
  int nodes_y = 10;             // grid lines along y (j = 0..9) before refinement
  int refine = 1;               // elements per unrefined element along each direction
  // sinh packing intensities per unit of the normalised coordinate (model.md 6.1): the grading
  // does not depend on the number of grid lines. 2.7 = the thesis's B = 0.3 per line on 9 lines.
  double packing_x = 0.0;
  double packing_y = 2.7;  // packing toward the surface
  std::optional<std::filesystem::path>
      grid_file;                             // a grid file (model.md 6.4) instead of the rectangle
  std::optional<toml::table> surface_curve;  // [domain.surface]: uneven surface curve
  // A window that follows the wheel over a runway (model.md 2.11): its travel, m, after which
  // the run ends, and how far ahead of the contact patch the front stays, m (domain.depth when
  // not given).
  bool follow_wheel = false;
  std::optional<double> runway_length;
  std::optional<double> window_lead;
  double lead() const { return window_lead ? *window_lead : depth; }
};

struct SolverParameters {
  IntegratorKind integrator = IntegratorKind::central_difference;
  double beta = 0.0, gamma = 0.5;
  TimeStepControl time_step;
  double end_time = 0.06;  // s; the thesis's results run to about 0.06 s
  long long max_steps = 10'000'000;
  AleSettings ale;  // [solver.ale], read with solver.mesh_motion = "ale" (model.md 2.10)
};

struct OutputParameters {
  std::filesystem::path directory;  // out/<scenario name> unless given
  int history_every = 1;
  std::vector<double> snapshot_times{0.02};  // s: field and contact snapshots (the thesis's 0.02 s)
  std::optional<double> snapshot_every;      // s
  // s: the figures' time (their snapshot is the one nearest it); none: the snapshot nearest the
  // middle of the run. Read by scripts/plot_run.py from summary.json `inputs`.
  std::optional<double> plot_time;
  std::vector<std::array<double, 2>> probes;  // initial positions of virtual gauges, m
  bool vtk = true;
  // How the snapshots' .vtu files hold their numbers: raw bytes appended after the XML (8 bytes a
  // number, nothing to encode), or base64 inside it (well-formed XML, a third larger and slower).
  enum class VtkEncoding { raw, base64 } vtk_encoding = VtkEncoding::raw;
  bool figures = true;
};

// One wheel of a run: its parameters, its landing gear (wheel.motion = "gear" only) and its name.
struct WheelSpec {
  InstanceName instance;  // unnamed: the single [wheel] table; named: a table of [[wheels]]
  WheelParameters wheel;
  GearParameters gear;
};

struct Scenario {
  std::string title = "Boeing 367-80 main-gear tire landing on unpaved soil A (docs/model.md 8)";
  std::string name = "reference";  // scenario file stem
  std::optional<std::filesystem::path> file;
  std::vector<std::string> overrides;  // the --set assignments applied, in order
  DomainParameters domain;
  SoilModelParameters soil_model;
  SoilSettings soil;
  BoundaryConditions boundaries;
  // The [wheel] table (one unnamed wheel, which wheel.enabled = false leaves out of the run) or
  // the tables of [[wheels]], in their order.
  std::vector<WheelSpec> wheels{WheelSpec{}};
  ContactParameters contact;  // of every wheel
  SolverParameters solver;
  OutputParameters output;
  std::vector<std::string> warnings;  // accepted but unusual values
  nlohmann::json inputs;              // every value in SI, as read (summary.json `inputs`)
  // The SI unit of each quantity of `inputs` by its dotted key ("wheel.radius" -> "m").
  std::map<std::string, std::string> input_units;
};

// Reads a scenario file (none: the defaults) and applies --set KEY=VALUE overrides. Throws
// InputError with file, line, key, expectation and finding.
Scenario load_scenario(const std::optional<std::filesystem::path>& file,
                       const std::vector<std::string>& overrides = {});
// Same from TOML text (tests); `source_name` appears in messages.
Scenario parse_scenario(const std::string& toml_text, const std::string& source_name,
                        const std::vector<std::string>& overrides = {});

// Applies one "dotted.key=VALUE" override to a TOML table: VALUE is read as a TOML value, a
// bare word that is not one is taken as a string (model.md 12).
void apply_override(toml::table& root, const std::string& assignment);

// The rectangle of `domain` (model.md 6.1): refined line counts, per-interval packing factors.
StructuredMesh rectangle_mesh(const DomainParameters& domain);

}  // namespace wheelsoil
