// SIGINT (or --stop-at-step) mid-run checkpoints and exits 3; --restart continues to a bit-identical probes.csv and pressure.csv. A blow-up stops cleanly.
#include "reference_table.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <spawn.h>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

pid_t spawn(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status)) << "terminated by a signal";
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// On two threads the run's steps share one parallel region, and the checkpoint, the failure record and the
// RunFailure that ends the run happen between two steps inside it (Stepper::step_while).
std::vector<std::string> run_args(const fs::path& out, const std::string& threads,
                                  const std::string& end_s = WCBSMPM_RUN_END_S) {
  return {WCBSMPM_CLI, "run", std::string(WCBSMPM_CASES_DIR) + "/dambreak_lobovsky_h300.toml", "--out", out.string(),
          "--quiet", "--threads", threads, "--set", "domain.cell=0.04",
          "--set", "time.end=" + end_s, "--set", "output.vtu_dt=0.05",
          "--set", "output.snapshot_times=[]"};
}

std::vector<std::string> restart_args(const fs::path& out, const std::string& threads) {
  return {WCBSMPM_CLI, "run", "--restart", (out / "checkpoint.bin").string(), "--out", out.string(), "--quiet",
          "--threads", threads};
}

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

// The parameter: the thread count, as --threads takes it.
class OnThreads : public testing::TestWithParam<int> {
 protected:
  std::string threads() const { return std::to_string(GetParam()); }
};
class Interrupt : public OnThreads {};
class BlowUp : public OnThreads {};
INSTANTIATE_TEST_SUITE_P(Threads, Interrupt, testing::Values(1, 2));
INSTANTIATE_TEST_SUITE_P(Threads, BlowUp, testing::Values(1, 2));

TEST_P(Interrupt, CheckpointAndRestartReproduceTheUninterruptedRunBitForBit) {
  const fs::path base = fs::path(WCBSMPM_RUNS_DIR) / ("interrupt_" + threads() + "threads");
  fs::remove_all(base);
  const fs::path whole = base / "whole", cut = base / "cut";
  ASSERT_EQ(wait_exit(spawn(run_args(whole, threads()))), 0);
  const std::string expected = slurp(whole / "probes.csv");
  const std::string expected_pressure = slurp(whole / "pressure.csv");  // the shipped case's wall sensors
  ASSERT_FALSE(expected_pressure.empty());
  const auto n_rows = std::count(expected.begin(), expected.end(), '\n');

  // Interrupt once about a third of the rows are written.
  const pid_t pid = spawn(run_args(cut, threads()));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    const std::string part = slurp(cut / "probes.csv.part");
    if (std::count(part.begin(), part.end(), '\n') > n_rows / 3) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, SIGINT);
  EXPECT_EQ(wait_exit(pid), 3) << "interrupted runs exit with status 3";
  ASSERT_TRUE(fs::exists(cut / "checkpoint.bin"));
  EXPECT_FALSE(fs::exists(cut / "probes.csv")) << "an interrupted run must not leave a finished-looking probes.csv";
  EXPECT_TRUE(fs::exists(cut / "probes.partial.csv"));
  EXPECT_FALSE(fs::exists(cut / "pressure.csv"));
  EXPECT_TRUE(fs::exists(cut / "pressure.partial.csv"));
  std::ifstream manifest_in(cut / "manifest.json");
  EXPECT_EQ(nlohmann::json::parse(manifest_in)["status"], "interrupted");
  const std::string partial = slurp(cut / "probes.partial.csv");
  EXPECT_LT(std::count(partial.begin(), partial.end(), '\n'), n_rows) << "interrupted too late to test anything";
  EXPECT_EQ(expected.compare(0, partial.size(), partial), 0) << "rows before the interrupt differ";

  ASSERT_EQ(wait_exit(spawn(restart_args(cut, threads()))), 0);
  EXPECT_TRUE(slurp(cut / "probes.csv") == expected) << "restarted probes.csv differs from the uninterrupted run";
  // Its means over the sampling interval too: the checkpoint keeps the sums of the interrupted interval.
  EXPECT_TRUE(slurp(cut / "pressure.csv") == expected_pressure) << "restarted pressure.csv differs";
}

// A SIGINT lands at a random step: one that takes a probe row is one in 200 here (output.dt / Δt), too rare for the
// test above to catch. --stop-at-step stops at a chosen one, as SIGINT does. Step 5000 (t = 0.05 s) takes a probe
// row and a snapshot (output.dt = 2 ms, vtu_dt = 50 ms, Δt = 10 µs); the restart stops again one step later, where
// nothing is due, then runs to the end. Seen to fail with the checkpoint taken before the step's outputs: the row
// and the snapshot of t = 0.05 s came after the last restart's first step, at t = 0.05002 s.
TEST_P(Interrupt, StopsAtAStepThatTakesOutputsAndRestartsToTheUninterruptedRun) {
  const fs::path base = fs::path(WCBSMPM_RUNS_DIR) / ("stop_at_step_" + threads() + "threads");
  fs::remove_all(base);
  const fs::path whole = base / "whole", cut = base / "cut";
  const std::string end_s = "0.06";  // 6000 steps: past step 5001 and the next row, short for the sanitizer build
  ASSERT_EQ(wait_exit(spawn(run_args(whole, threads(), end_s))), 0);

  ASSERT_EQ(wait_exit(spawn(with(run_args(cut, threads(), end_s), {"--stop-at-step", "5000"}))), 3);
  std::ifstream manifest_in(cut / "manifest.json");
  const auto manifest = nlohmann::json::parse(manifest_in);
  EXPECT_EQ(manifest["status"], "interrupted");
  EXPECT_EQ(manifest["n_steps"], 5000);
  EXPECT_NE(manifest["failure"].get<std::string>().find("stopped after step 5000"), std::string::npos);
  const auto partial = wcbsmpm::tables::read_column((cut / "probes.partial.csv").string(), "t");
  ASSERT_FALSE(partial.empty());
  EXPECT_NEAR(partial.back(), 0.05, 1e-9) << "the row due at the stop's step is in the checkpoint's rows";
  EXPECT_TRUE(fs::exists(cut / "snapshots/particles_000005000.vtu")) << "the snapshot due at the stop's step";

  // A stop at or before the checkpoint's step is bad input, and leaves the checkpoint as it was.
  const std::string checkpoint = slurp(cut / "checkpoint.bin");
  EXPECT_EQ(wait_exit(spawn(with(restart_args(cut, threads()), {"--stop-at-step", "5000"}))), 1);
  EXPECT_TRUE(slurp(cut / "checkpoint.bin") == checkpoint);

  ASSERT_EQ(wait_exit(spawn(with(restart_args(cut, threads()), {"--stop-at-step", "5001"}))), 3);
  ASSERT_EQ(wait_exit(spawn(restart_args(cut, threads()))), 0);
  EXPECT_TRUE(slurp(cut / "probes.csv") == slurp(whole / "probes.csv")) << "restarted probes.csv differs";
  EXPECT_TRUE(slurp(cut / "pressure.csv") == slurp(whole / "pressure.csv")) << "restarted pressure.csv differs";
  EXPECT_TRUE(slurp(cut / "particles.pvd") == slurp(whole / "particles.pvd")) << "the snapshots differ in time or name";
  EXPECT_TRUE(slurp(cut / "snapshots/particles_000005000.vtu") == slurp(whole / "snapshots/particles_000005000.vtu"));
}

TEST_P(BlowUp, StopsWithinOneStepNamingStepAndTimeAndKeepsProbesReadable) {
  // Δt forced to 40× the CFL limit: the explicit scheme is unstable and must
  // be caught at the first non-finite, out-of-box or out-of-range state.
  const fs::path out = fs::path(WCBSMPM_RUNS_DIR) / ("blow_up_" + threads() + "threads");
  fs::remove_all(out);
  fs::create_directories(out);
  auto args = run_args(out, threads());
  for (const char* s : {"time.dt=4.0e-3", "time.force=true", "output.dt=4.0e-3"}) {
    args.push_back("--set");
    args.push_back(s);
  }
  const std::string command = [&] {
    std::string c;
    for (const auto& a : args) c += "'" + a + "' ";
    return c + "2> '" + (out / "stderr.txt").string() + "'";
  }();
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  const std::string message = slurp(out / "stderr.txt");
  EXPECT_NE(message.find("at step "), std::string::npos) << message;
  EXPECT_NE(message.find("t = "), std::string::npos) << message;
  EXPECT_NE(message.find("particle "), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(out / "probes.csv"));
  EXPECT_TRUE(fs::exists(out / "snapshots/failure.vtu"));
  std::ifstream manifest_in(out / "manifest.json");
  const auto manifest = nlohmann::json::parse(manifest_in);
  EXPECT_EQ(manifest["status"], "failed");
  // The probes written before the failure parse as a table.
  const auto t = wcbsmpm::tables::read_column((out / "probes.partial.csv").string(), "t");
  EXPECT_GE(t.size(), 1u);
  EXPECT_LE(manifest["n_steps"].get<long>(), static_cast<long>(0.25 / 4.0e-3) + 1);
}

}  // namespace
