#include "run/checkpoint.hpp"

#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "output/output_files.hpp"

namespace wheelsoil {

namespace {
// Format 7: the soil's reference coordinates, its shifts and the window's record (a domain that
// follows the wheel, model.md 2.11) and the soil energies' kinetic energy carried out of it.
// Format 6: the records of a named wheel's parts carry its name (several wheels on one soil), and
// the run's progress holds the peaks and measures of each wheel. Format 5: the arrays an ALE soil's
// remap changes. Format 4: the contact holds points (surface nodes and edge points, model.md 5.2), not node
// indices, and its report the place of each on its edge. Format 3: the soil's energies hold the firm base's stored energy (model.md 4.5) and the run's
// progress the bottom's settlement history. Format 2: the central difference's half-step
// velocities are stored after the kick of the step to come (solver/integrator.hpp), not before it
// as in format 1.
constexpr char kCheckpointMagic[] = "wheelsoil-checkpoint-7";
constexpr char kFormerMagicPrefix[] = "wheelsoil-checkpoint-";
}  // namespace

bool run_completed(const std::filesystem::path& run_directory) {
  std::ifstream in(run_directory / "summary.json");
  if (!in) return false;
  const nlohmann::json summary = nlohmann::json::parse(in, nullptr, false);
  if (!summary.is_object() || !summary.contains("run") || !summary["run"].is_object()) return false;
  const nlohmann::json& run = summary["run"];
  return run.contains("status") && run["status"] == "completed";
}

ArchiveWriter begin_checkpoint(const CheckpointInfo& info) {
  ArchiveWriter a;
  a.text("magic", kCheckpointMagic);
  nlohmann::json meta;
  meta["version"] = info.version;
  meta["scenario_hash"] = info.scenario_hash;
  meta["scenario_file"] = info.scenario_file ? info.scenario_file->string() : std::string();
  meta["overrides"] = info.overrides;
  meta["step"] = info.step;
  meta["time"] = info.time;
  a.text("meta", meta.dump());
  return a;
}

void write_checkpoint(const std::filesystem::path& run_directory, const ArchiveWriter& archive) {
  write_file_atomically(run_directory / "checkpoint.bin", archive.bytes());
}

ArchiveReader open_checkpoint(const std::filesystem::path& run_directory, CheckpointInfo& info) {
  const std::filesystem::path file = run_directory / "checkpoint.bin";
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw CheckpointError(file.string() +
                          ": no checkpoint to restart from (was the run started with --checkpoint-every, or "
                          "interrupted?)");
  std::stringstream bytes;
  bytes << in.rdbuf();
  ArchiveReader a(bytes.str());
  const std::string magic = a.text("magic");
  if (magic != kCheckpointMagic) {
    if (magic.rfind(kFormerMagicPrefix, 0) == 0)
      throw CheckpointError(file.string() + " is a checkpoint of another format (\"" + magic + "\"; this wheelsoil reads \"" +
                            kCheckpointMagic + "\"): restart it with the wheelsoil that wrote it, or run the scenario again");
    throw CheckpointError(file.string() + " is not a wheelsoil checkpoint");
  }
  // A damaged header is a checkpoint that cannot be used (exit 2, "cannot restart"), not an
  // internal error.
  try {
    const nlohmann::json meta = nlohmann::json::parse(a.text("meta"));
    info.version = meta.at("version").get<std::string>();
    info.scenario_hash = meta.at("scenario_hash").get<std::uint64_t>();
    const std::string scenario_file = meta.at("scenario_file").get<std::string>();
    if (!scenario_file.empty()) info.scenario_file = scenario_file;
    info.overrides = meta.at("overrides").get<std::vector<std::string>>();
    info.step = meta.at("step").get<long long>();
    info.time = meta.at("time").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw CheckpointError(file.string() + " is damaged (its meta record: " + e.what() + ")");
  }
  return a;
}

CheckpointInfo read_checkpoint_info(const std::filesystem::path& run_directory) {
  CheckpointInfo info;
  open_checkpoint(run_directory, info);
  return info;
}

}  // namespace wheelsoil
