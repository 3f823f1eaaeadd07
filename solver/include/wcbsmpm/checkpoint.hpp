// Checkpoint files: the exact state of a run, so that a restarted run continues bit-identically.
#pragma once

#include "wcbsmpm/particles.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace wcbsmpm {

/// Everything besides the particles that the time loop needs to continue.
struct RunProgress {
  std::string case_source;        ///< the case file's path as first given
  std::string case_toml;          ///< the resolved case (with overrides) as TOML
  int dim = 2;
  double time = 0.0;              ///< s
  double clock_error = 0.0;       ///< the compensated clock's running error
  std::int64_t n_steps = 0;
  std::int64_t next_sample = 1;   ///< index of the next probe sample time
  std::int64_t last_sampled_step = -1;
  std::int64_t next_listed_snapshot = 0;
  std::int64_t next_periodic_snapshot = 0;
  double max_cfl_seen = 0.0;
  std::string probe_rows;         ///< probes.csv so far, header included
  std::vector<double> snapshot_times;
  std::vector<std::string> snapshot_files;
  std::string pressure_rows;          ///< pressure.csv so far, header included (empty without it)
  std::vector<double> pressure_latest;  ///< the sensors' last readings (Pa)
  std::vector<double> pressure_sums;    ///< their sums since the last pressure.csv row
  std::int64_t pressure_steps_in_sum = 0;
  std::int64_t pressure_next_row = 1;
};

/// Write progress and particles to path (atomically). Binary, little-endian
/// doubles copied exactly: a restart sees the very same bits.
template <int Dim>
void write_checkpoint(const std::filesystem::path& path, const RunProgress& progress, const Particles<Dim>& particles);

/// Read only the progress part (to find the case and dimension).
RunProgress read_checkpoint_progress(const std::filesystem::path& path);

/// Read the particles of a checkpoint of dimension Dim.
template <int Dim>
Particles<Dim> read_checkpoint_particles(const std::filesystem::path& path);

}  // namespace wcbsmpm
