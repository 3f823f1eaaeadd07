// run_case(): one case from start to end, with probes, snapshots, manifest and progress.
#pragma once

#include "wcbsmpm/case_config.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>

namespace wcbsmpm {

struct RunOptions {
  std::filesystem::path out_dir;
  int threads = 1;
  bool quiet = false;
  std::string command_line;  ///< recorded in the manifest
  std::filesystem::path restart_from;  ///< a checkpoint to continue from (empty: a new run)
  long long stop_at_step = 0;  ///< after this step (counted from t = 0), stop as an interrupt does; 0: never
};

struct RunSummary {
  long long n_steps = 0;
  double end_time_s = 0.0;
  double ms_per_step = 0.0;
  double wall_time_s = 0.0;
  std::size_t n_particles = 0;
};

/// The run went bad (non-finite state, particle out of the box, density out
/// of range) or was interrupted; what was written before is kept and the
/// manifest says so.
class RunFailure : public std::runtime_error {
 public:
  RunFailure(const std::string& what, bool interrupted) : std::runtime_error(what), interrupted_(interrupted) {}
  bool interrupted() const { return interrupted_; }

 private:
  bool interrupted_;
};

/// Run a validated case into options.out_dir (created if needed).
RunSummary run_case(const CaseConfig& config, const RunOptions& options);

/// Ask a running run_case() to stop at the end of the current step (safe to
/// call from a signal handler).
void request_stop();

}  // namespace wcbsmpm
