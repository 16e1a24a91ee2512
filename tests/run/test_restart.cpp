// Interrupt, checkpoint and restart (model.md 11), through the wheelsoil binary:
// - a landing sent SIGINT stops promptly with exit status 1, run.status "interrupted", its outputs
//   and DIR/checkpoint.bin; `wheelsoil run --restart DIR` completes it, and the joined history,
//   contacts and field list equal those of an uninterrupted run byte for byte (same thread count);
// - a run with --checkpoint-every that completed, restarted: nothing is computed or written (exit
//   0, a message saying the run is complete; its files, summary.json included, stay byte for byte
//   and are not rewritten);
// - a checkpoint is refused for another scenario, for another program version, for another
//   checkpoint format, when damaged or truncated, and when there is none (exit 2, a clear message,
//   the run directory left as it was).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "wheelsoil/version.hpp"

#include "test_program.hpp"

namespace {

namespace fs = std::filesystem;
using clock_type = std::chrono::steady_clock;

std::string read_bytes(const fs::path& file) { return wheelsoil::testing::read_file(file); }

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("wheelsoil_restart_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  return dir;
}

struct Result {
  int status = -1;
  std::string output;
};

// Runs `wheelsoil ARGS`, stdout and stderr captured.
Result wheelsoil(const std::string& arguments, const fs::path& log) {
  const std::string command = std::string(WHEELSOIL_BINARY) + " " + arguments + " > " + log.string() + " 2>&1";
  const int raw = std::system(command.c_str());
  Result r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.output = read_bytes(log);
  fs::remove(log);
  return r;
}

nlohmann::json summary_of(const fs::path& dir) { return nlohmann::json::parse(read_bytes(dir / "summary.json")); }

// The reference landing on a mesh above the parallel threshold (180 x 36 elements): about 200
// steps to 0.012 s, long enough to be interrupted. Fields at 0, 0.006 s and at the end. One
// thread: the state does not depend on the thread count (test_determinism.cpp), and two threads
// on a loaded two-core machine spin in OpenMP barriers (seconds instead of a fraction of one).
std::vector<std::string> fine_landing(double end_time, bool figures = false) {
  return {"--quiet",           "--threads",        "1",
          "--set",             figures ? "output.figures=true" : "output.figures=false",
          "--set",             "domain.nodes_x=181",
          "--set",             "domain.nodes_y=37",
          "--set",             "wheel.touchdown_node=44",
          "--set",             "domain.packing_y=2.7",
          "--set",             "output.snapshot_times=[0.006]",
          "--set",             "solver.end_time=" + std::to_string(end_time)};
}

std::string joined(const std::vector<std::string>& args) {
  std::string s;
  for (const auto& a : args) s += " '" + a + "'";
  return s;
}

struct Interrupted {
  int status = -1;
  double seconds_after_signal = 0.0;
  bool signalled = false;  // the signal was sent while the run was in its time loop
};

// Starts `wheelsoil run ARGS -o DIR`, waits until the time loop runs (history.csv has a row after
// its header and the t = 0 row), sends `signal_number` and waits for the exit.
Interrupted run_and_interrupt(const std::vector<std::string>& args, const fs::path& dir, int signal_number = SIGINT,
                              const fs::path& log = "/dev/null") {
  std::vector<std::string> argv_strings{WHEELSOIL_BINARY, "run"};
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  argv_strings.insert(argv_strings.end(), {"-o", dir.string()});
  std::vector<char*> argv;
  for (auto& a : argv_strings) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    // Child: quiet, then the program.
    if (std::freopen("/dev/null", "w", stdout) == nullptr || std::freopen(log.c_str(), "w", stderr) == nullptr) _exit(127);
    execv(argv[0], argv.data());
    _exit(127);
  }
  Interrupted r;
  if (pid < 0) return r;
  // The handlers are installed before history.csv is opened; a few rows mean steps are running.
  const auto deadline = clock_type::now() + std::chrono::seconds(120);
  int status = 0;
  bool exited = false;
  while (clock_type::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid) {
      exited = true;
      break;
    }
    std::error_code ec;
    if (fs::file_size(dir / "history.csv", ec) > 2000 && !ec) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  if (!exited) {
    r.signalled = true;
    kill(pid, signal_number);
    const auto sent = clock_type::now();
    waitpid(pid, &status, 0);
    r.seconds_after_signal = std::chrono::duration<double>(clock_type::now() - sent).count();
  }
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

TEST(Restart, InterruptedLandingRestartsToTheUninterruptedHistory) {
  const fs::path reference = fresh_dir("reference"), dir = fresh_dir("interrupted");
  // A run that finishes before the signal is sent is retried longer.
  double end_time = 0.012;
  Interrupted stop;
  for (int attempt = 0; attempt < 4; ++attempt, end_time *= 2.0) {
    fs::remove_all(dir);
    stop = run_and_interrupt(fine_landing(end_time), dir);
    if (stop.signalled) break;
  }
  ASSERT_TRUE(stop.signalled) << "the run ended before it could be interrupted";
  EXPECT_EQ(stop.status, 1);
  EXPECT_LT(stop.seconds_after_signal, 5.0);  // stops at the end of the current step
  const nlohmann::json stopped = summary_of(dir);
  EXPECT_EQ(stopped["run"]["status"], "interrupted");
  EXPECT_LT(stopped["results"]["end_time"].get<double>(), end_time);
  ASSERT_TRUE(fs::exists(dir / "checkpoint.bin"));
  EXPECT_GT(read_bytes(dir / "history.csv").size(), 2000u);
  std::printf("  interrupted at t = %.5f s of %.3f s (%lld steps), exit %.3f s after SIGINT\n",
              stopped["results"]["end_time"].get<double>(), end_time, stopped["results"]["steps"].get<long long>(),
              stop.seconds_after_signal);

  const Result restarted = wheelsoil("run --restart " + dir.string() + " --threads 1 --quiet", dir.string() + ".log");
  ASSERT_EQ(restarted.status, 0) << restarted.output;
  EXPECT_EQ(summary_of(dir)["run"]["status"], "completed");

  const Result full = wheelsoil("run" + joined(fine_landing(end_time)) + " -o " + reference.string(),
                                reference.string() + ".log");
  ASSERT_EQ(full.status, 0) << full.output;
  EXPECT_EQ(summary_of(reference)["results"]["steps"], summary_of(dir)["results"]["steps"]);
  for (const char* file : {"history.csv", "contacts.csv", "fields.pvd"}) {
    const std::string a = read_bytes(reference / file), b = read_bytes(dir / file);
    EXPECT_FALSE(a.empty()) << file;
    EXPECT_TRUE(a == b) << file << " of the restarted run differs from the uninterrupted run's (" << b.size()
                        << " vs " << a.size() << " bytes)";
  }
  // The last field snapshot is the same state.
  EXPECT_TRUE(read_bytes(reference / "fields/field_0002.vtu") == read_bytes(dir / "fields/field_0002.vtu"));
  fs::remove_all(reference);
  fs::remove_all(dir);
}

TEST(Restart, SigtermStopsTheRunLikeSigintWithoutDrawingFigures) {
  const fs::path dir = fresh_dir("sigterm");
  double end_time = 0.012;
  Interrupted stop;
  for (int attempt = 0; attempt < 4; ++attempt, end_time *= 2.0) {
    fs::remove_all(dir);
    stop = run_and_interrupt(fine_landing(end_time, true), dir, SIGTERM, dir.string() + ".log");
    if (stop.signalled) break;
  }
  ASSERT_TRUE(stop.signalled) << "the run ended before it could be interrupted";
  EXPECT_EQ(stop.status, 1);
  EXPECT_LT(stop.seconds_after_signal, 5.0);
  // A stopped run skips its figures (seconds of drawing on a large mesh) and names the command
  // that draws them.
  EXPECT_FALSE(fs::exists(dir / "report.html"));
  const std::string log = read_bytes(dir.string() + ".log");
  EXPECT_NE(log.find("wheelsoil plot " + dir.string()), std::string::npos) << log;
  const nlohmann::json stopped = summary_of(dir);
  EXPECT_EQ(stopped["run"]["status"], "interrupted");
  EXPECT_EQ(stopped["results"]["end_reason"].get<std::string>().rfind("signal SIGTERM at step ", 0), 0u)
      << stopped["results"]["end_reason"];
  EXPECT_TRUE(fs::exists(dir / "checkpoint.bin"));
  fs::remove_all(dir);
}

// The reference landing on its own small mesh (about 4 steps per ms).
const std::string kSmall = " --quiet --threads 1 --set output.figures=false --set output.snapshot_times=[0.01,0.02]";

TEST(Restart, RestartOfACompletedRunComputesNothing) {
  const fs::path dir = fresh_dir("completed");
  const Result first = wheelsoil("run" + kSmall + " --set solver.end_time=0.025 --checkpoint-every 0.01 -o " + dir.string(), dir.string() + ".log");
  ASSERT_EQ(first.status, 0) << first.output;
  ASSERT_TRUE(fs::exists(dir / "checkpoint.bin"));
  const std::string history = read_bytes(dir / "history.csv"),
                    contacts = read_bytes(dir / "contacts.csv"),
                    pvd = read_bytes(dir / "fields.pvd"),
                    summary = read_bytes(dir / "summary.json");
  const auto history_written = fs::last_write_time(dir / "history.csv");
  const auto summary_written = fs::last_write_time(dir / "summary.json");
  // The last checkpoint is at t = 0.02 s; recomputing from it would rewrite the history's tail
  // and summary.json (another wall_seconds). Without --quiet the program says why it stops.
  const Result again =
      wheelsoil("run --restart " + dir.string() + " --threads 1", dir.string() + ".log");
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_NE(again.output.find("is complete"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("--overwrite"), std::string::npos) << again.output;
  EXPECT_TRUE(read_bytes(dir / "summary.json") == summary);
  EXPECT_TRUE(read_bytes(dir / "history.csv") == history);
  EXPECT_TRUE(read_bytes(dir / "contacts.csv") == contacts);
  EXPECT_TRUE(read_bytes(dir / "fields.pvd") == pvd);
  EXPECT_TRUE(fs::last_write_time(dir / "history.csv") == history_written);
  EXPECT_TRUE(fs::last_write_time(dir / "summary.json") == summary_written);
  fs::remove_all(dir);
}

// A run that completed without --checkpoint-every has no checkpoint: its restart has nothing to
// continue either, computes nothing and exits 0 (README), instead of asking for a checkpoint.
TEST(Restart, RestartOfACompletedRunWithoutCheckpointComputesNothing) {
  const fs::path dir = fresh_dir("completed-no-checkpoint");
  const Result first = wheelsoil("run" + kSmall + " --set solver.end_time=0.01 -o " + dir.string(), dir.string() + ".log");
  ASSERT_EQ(first.status, 0) << first.output;
  ASSERT_FALSE(fs::exists(dir / "checkpoint.bin"));
  const std::string summary = read_bytes(dir / "summary.json"), history = read_bytes(dir / "history.csv");
  const Result again = wheelsoil("run --restart " + dir.string(), dir.string() + ".log");
  EXPECT_EQ(again.status, 0) << again.output;
  EXPECT_NE(again.output.find("is complete"), std::string::npos) << again.output;
  EXPECT_TRUE(read_bytes(dir / "summary.json") == summary);
  EXPECT_TRUE(read_bytes(dir / "history.csv") == history);
  fs::remove_all(dir);
}

TEST(Restart, CheckpointOfAnotherScenarioOrVersionIsRefused) {
  const fs::path dir = fresh_dir("refused");
  const Result first =
      wheelsoil("run" + kSmall + " --set solver.end_time=0.01 --checkpoint-every 0.005 -o " + dir.string(),
                dir.string() + ".log");
  ASSERT_EQ(first.status, 0) << first.output;
  // As if interrupted after its last checkpoint: a completed run's restart computes nothing
  // before it reads any checkpoint (RestartOfACompletedRun...), so the refusals are those of a
  // run that has something to continue.
  std::string interrupted = read_bytes(dir / "summary.json");
  const std::string completed = "\"status\": \"completed\"";
  ASSERT_NE(interrupted.find(completed), std::string::npos);
  interrupted.replace(interrupted.find(completed), completed.size(), "\"status\": \"interrupted\"");
  std::ofstream(dir / "summary.json", std::ios::binary | std::ios::trunc) << interrupted;
  const std::string history = read_bytes(dir / "history.csv"), summary = read_bytes(dir / "summary.json");

  // Another scenario: the --set options given replace the original ones, so the inputs differ.
  const Result other = wheelsoil("run --restart " + dir.string() + " --quiet --set wheel.radius=0.5",
                                 dir.string() + ".log");
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.output.find("cannot restart"), std::string::npos) << other.output;
  EXPECT_NE(other.output.find("belongs to another scenario"), std::string::npos) << other.output;
  EXPECT_TRUE(read_bytes(dir / "history.csv") == history);
  EXPECT_TRUE(read_bytes(dir / "summary.json") == summary);

  // Another program version: the version in the checkpoint's JSON "meta" record, patched in
  // place with a string of the same length (the record lengths stay valid).
  const std::string original = read_bytes(dir / "checkpoint.bin");
  auto write_checkpoint = [&](const std::string& bytes) {
    std::ofstream out(dir / "checkpoint.bin", std::ios::binary | std::ios::trunc);
    out << bytes;
  };
  std::string checkpoint = original;
  const std::string version(wheelsoil::kVersion);
  const std::string needle = "\"version\":\"" + version + "\"";
  const std::size_t at = checkpoint.find(needle);
  ASSERT_NE(at, std::string::npos);
  std::string patched_version = version;
  for (char& c : patched_version)
    if (c != '.') c = '9';
  ASSERT_NE(patched_version, version);
  checkpoint.replace(at, needle.size(), "\"version\":\"" + patched_version + "\"");
  write_checkpoint(checkpoint);
  const Result old = wheelsoil("run --restart " + dir.string() + " --quiet", dir.string() + ".log");
  EXPECT_EQ(old.status, 2);
  EXPECT_NE(old.output.find("written by wheelsoil " + patched_version), std::string::npos) << old.output;
  EXPECT_NE(old.output.find("this is wheelsoil " + version), std::string::npos) << old.output;
  EXPECT_TRUE(read_bytes(dir / "history.csv") == history);
  EXPECT_TRUE(read_bytes(dir / "summary.json") == summary);

  // A checkpoint of the former format 6 (without the soil's reference coordinates; the magic
  // patched in place, the same length): refused with both formats named, not resumed.
  checkpoint = original;
  const std::size_t magic_at = checkpoint.find("wheelsoil-checkpoint-7");
  ASSERT_NE(magic_at, std::string::npos);
  checkpoint.replace(magic_at, 22, "wheelsoil-checkpoint-6");
  write_checkpoint(checkpoint);
  const Result former = wheelsoil("run --restart " + dir.string() + " --quiet", dir.string() + ".log");
  EXPECT_EQ(former.status, 2);
  EXPECT_NE(former.output.find("another format (\"wheelsoil-checkpoint-6\"; this wheelsoil reads "
                               "\"wheelsoil-checkpoint-7\")"),
            std::string::npos)
      << former.output;
  EXPECT_TRUE(read_bytes(dir / "history.csv") == history);

  // A damaged meta record (not JSON) and a truncated checkpoint: refused, not a crash.
  checkpoint = original;
  checkpoint[checkpoint.find("{\"")] = '#';
  write_checkpoint(checkpoint);
  const Result damaged = wheelsoil("run --restart " + dir.string() + " --quiet", dir.string() + ".log");
  EXPECT_EQ(damaged.status, 2);
  EXPECT_NE(damaged.output.find("cannot restart"), std::string::npos) << damaged.output;
  EXPECT_NE(damaged.output.find("is damaged"), std::string::npos) << damaged.output;
  write_checkpoint(original.substr(0, original.size() / 2));
  const Result truncated = wheelsoil("run --restart " + dir.string() + " --quiet", dir.string() + ".log");
  EXPECT_EQ(truncated.status, 2);
  EXPECT_NE(truncated.output.find("checkpoint is truncated"), std::string::npos) << truncated.output;
  EXPECT_TRUE(read_bytes(dir / "history.csv") == history);
  EXPECT_TRUE(read_bytes(dir / "summary.json") == summary);

  // No checkpoint at all.
  fs::remove(dir / "checkpoint.bin");
  const Result none = wheelsoil("run --restart " + dir.string() + " --quiet", dir.string() + ".log");
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.output.find("no checkpoint to restart from"), std::string::npos) << none.output;
  fs::remove_all(dir);
}

}  // namespace
