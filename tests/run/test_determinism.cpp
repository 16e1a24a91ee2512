// Determinism across thread counts: the same scenario gives a bit-identical final state
// for 1 and 2 OpenMP threads. The landing runs on a mesh above SoilModel's parallel threshold
// (4096 elements: 180 x 36 here), so the element and node kernels really run on 2 threads.
//
// The two runs are compared with each other, not with a stored golden hash: the hash of the
// final state changes with any change of the numerics, and what must hold is only that the thread
// count does not change it. The hash is FNV-1a over the bytes of the nodal arrays ux, uy, vx, vy
// and the element stresses sxx, syy, szz, sxy, plus a second one over the whole saved state of the
// soil, the wheel and the integrator (the checkpoint records: energies, material history, contact
// nodes, ...).
#include <gtest/gtest.h>
#include <omp.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run/simulation.hpp"
#include "scenario/scenario.hpp"
#include "solver/state_archive.hpp"

#include "test_program.hpp"

namespace wheelsoil {
namespace {

namespace fs = std::filesystem;

struct Fnv1a {
  std::uint64_t h = 1469598103934665603ULL;
  void add(const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < bytes; ++k) h = (h ^ p[k]) * 1099511628211ULL;
  }
  void add(const std::vector<double>& v) { add(v.data(), v.size() * sizeof(double)); }
};

const std::vector<std::string> kFineLanding{"domain.nodes_x=181", "domain.nodes_y=37", "wheel.touchdown_node=44",
                                            "domain.packing_y=2.7", "output.vtk=false", "output.figures=false"};

// The records of an archive (ArchiveWriter's layout: u32 tag length, tag, u64 length, bytes), as
// "index tag" and the hash of the bytes, to name the first record that differs.
std::vector<std::pair<std::string, std::uint64_t>> records_of(const std::string& bytes) {
  std::vector<std::pair<std::string, std::uint64_t>> records;
  std::size_t pos = 0;
  while (pos + 4 <= bytes.size()) {
    std::uint32_t tag_len = 0;
    std::uint64_t len = 0;
    std::memcpy(&tag_len, bytes.data() + pos, 4);
    const std::string tag = bytes.substr(pos + 4, tag_len);
    std::memcpy(&len, bytes.data() + pos + 4 + tag_len, 8);
    pos += 4 + tag_len + 8;
    Fnv1a h;
    h.add(bytes.data() + pos, std::size_t(len));
    pos += std::size_t(len);
    records.emplace_back(std::to_string(records.size()) + " " + tag, h.h);
  }
  return records;
}

struct FinalState {
  std::vector<std::pair<std::string, std::uint64_t>> records;
  std::uint64_t fields = 0, archive = 0;
  double time = 0.0;
  bool parallel_mesh = false;
};

// Advances the fine landing `steps` steps on `threads` threads and hashes the state.
FinalState run_on(int threads, int steps) {
  const int previous = omp_get_max_threads();
  omp_set_num_threads(threads);
  Simulation sim(load_scenario(std::nullopt, kFineLanding));
  for (int s = 0; s < steps; ++s) sim.step();
  FinalState f;
  const SoilModel& soil = sim.soil();
  const NodalState& n = soil.nodes();
  Fnv1a fields;
  for (const auto* v : {&n.ux, &n.uy, &n.vx, &n.vy, &soil.sxx(), &soil.syy(), &soil.szz(), &soil.sxy()}) fields.add(*v);
  f.fields = fields.h;
  ArchiveWriter a;
  Archive archive_state(a);
  sim.visit(archive_state);
  // contact.report is an array of ContactNodeReport, a struct with padding (an int next to
  // doubles): its padding bytes are uninitialised, so the raw record differs from run to run even
  // when every field is equal. It is left out of the archive hash and hashed field by field.
  f.records.clear();
  Fnv1a archive;
  for (const auto& [tag, hash] : records_of(a.bytes()))
    if (tag.find("contact.report") == std::string::npos) {
      f.records.emplace_back(tag, hash);
      archive.add(&hash, sizeof hash);
    }
  if (sim.contact())
    for (const ContactNodeReport& c : sim.contact()->contact_nodes()) {
      const int state = int(c.state);
      archive.add(&c.i, sizeof c.i);
      for (double v : {c.x, c.y, c.angle_deg, c.normal_force, c.tangential_force}) archive.add(&v, sizeof v);
      archive.add(&state, sizeof state);
    }
  f.archive = archive.h;
  f.time = sim.integrator().time();
  f.parallel_mesh = soil.element_count() >= 4096;
  omp_set_num_threads(previous);
  return f;
}

TEST(Determinism, FinalStateIsBitIdenticalForOneAndTwoThreads) {
  // 60 steps: about 3.5 ms of the landing, the wheel in contact and sinking.
  const FinalState one = run_on(1, 60), two = run_on(2, 60);
  ASSERT_TRUE(one.parallel_mesh);
  std::printf("  t = %.6f s: state hash %016llx (1 thread), %016llx (2 threads)\n", one.time,
              (unsigned long long)one.fields, (unsigned long long)two.fields);
  EXPECT_EQ(one.time, two.time);
  EXPECT_EQ(one.fields, two.fields);
  EXPECT_EQ(one.archive, two.archive);
  ASSERT_EQ(one.records.size(), two.records.size());
  for (std::size_t k = 0; k < one.records.size(); ++k)
    if (one.records[k] != two.records[k]) {
      ADD_FAILURE() << "checkpoint record " << one.records[k].first << " differs between 1 and 2 threads";
    }
  // The hash sees a change of the state (it is not constant).
  EXPECT_NE(one.fields, run_on(1, 0).fields);
}

std::string read_bytes(const fs::path& file) { return wheelsoil::testing::read_file(file); }

// The outputs of the program, too: history.csv and contacts.csv of `wheelsoil run --threads 1`
// and `--threads 2` are identical byte for byte.
TEST(Determinism, HistoryOfTheProgramIsIdenticalForOneAndTwoThreads) {
  std::string sets;
  for (const auto& s : kFineLanding) sets += " --set " + s;
  sets += " --set solver.end_time=0.004";
  std::vector<fs::path> dirs;
  for (int threads : {1, 2}) {
    const fs::path dir = fs::temp_directory_path() /
                         ("wheelsoil_determinism_" + std::to_string(threads) + "_" + std::to_string(getpid()));
    fs::remove_all(dir);
    const std::string command = std::string(WHEELSOIL_BINARY) + " run --quiet --threads " + std::to_string(threads) +
                                sets + " -o " + dir.string() + " > /dev/null 2>&1";
    const int raw = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << command;
    dirs.push_back(dir);
  }
  for (const char* file : {"history.csv", "contacts.csv"}) {
    const std::string a = read_bytes(dirs[0] / file), b = read_bytes(dirs[1] / file);
    EXPECT_FALSE(a.empty()) << file;
    EXPECT_TRUE(a == b) << file << " differs between 1 and 2 threads";
  }
  for (const auto& d : dirs) fs::remove_all(d);
}

}  // namespace
}  // namespace wheelsoil
