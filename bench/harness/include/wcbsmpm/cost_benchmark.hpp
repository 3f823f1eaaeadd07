// The cost study of the paper's Table 1: ms per step of the dam break by order, cell size and dimension,
// the speed-up on more threads, and the cost per particle as the 2D box grows (the scaling study).
#pragma once

#include "wcbsmpm/case_config.hpp"
#include "wcbsmpm/thread_times.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace wcbsmpm {

/// The shipped cases `wcbsmpm bench` times by default (file names in verification/cases).
inline constexpr const char* bench_case_2d_name = "dambreak_lobovsky_h300.toml";
inline constexpr const char* bench_case_3d_name = "dambreak_lobovsky_h300_3d.toml";

/// verification/cases of the source tree this binary was built from (an absolute path, compiled in).
std::string source_cases_dir();

/// Where `wcbsmpm bench` reads the shipped case `name`: cases_dir/name when cases_dir is given; otherwise
/// verification/cases/name when that exists under the working directory (the project root), else
/// source_cases_dir()/name. So the verb finds its cases from any working directory.
std::string bench_case_path(const std::string& name, const std::string& cases_dir = "");

struct CostBenchmarkOptions {
  std::string case_2d;                       ///< the 2D dam-break case file
  std::string case_3d;                       ///< the 3D one-cell-thick case file
  std::vector<int> dims{2, 3};
  std::vector<int> orders{1, 2, 3};
  std::vector<double> cells_m{0.04, 0.02, 0.01};
  double end_time_s = 0.2;                   ///< simulated time per configuration (s)
  std::vector<int> threads{1};               ///< every configuration is timed once per count, windows in turn
  int window_steps = 500;                    ///< steps per timing window
  /// With a 1-thread count among `threads`: after each round of windows, a window of independent 1-thread
  /// runs for each other count (CostRow::independent_speedup).
  bool independent_runs = true;
  /// Scaling study: target particle counts (2D box scaled at Δ = 0.02 m), timed steps per level.
  std::vector<double> scaling_particles{1e3, 1e4, 1e5, 1e6};
  long long scaling_steps = 300;
};

/// One configuration's measured cost.
struct CostRow {
  int dim = 2;
  int order = 2;
  double cell_m = 0.02;
  std::size_t n_particles = 0;
  std::size_t n_dofs = 0;
  int threads = 1;
  long long steps = 0;
  double ms_per_step = 0.0;       ///< median over the timing windows (wall clock)
  double ms_per_step_mean = 0.0;  ///< whole measured span / steps (wall clock)
  double ms_per_step_first_window = 0.0;
  double ms_per_step_last_window = 0.0;
  /// A distribution-free interval of ms_per_step, the median of the windows (median_interval): it covers
  /// the median of the windows' distribution with probability ≥ 95 % (at 6 windows or more).
  double ms_per_step_low = std::numeric_limits<double>::quiet_NaN();
  double ms_per_step_high = std::numeric_limits<double>::quiet_NaN();
  double ns_per_particle_step = 0.0;
  double rss_start_mib = 0.0;     ///< resident memory after set-up (the process's: every thread count's state)
  double rss_end_mib = 0.0;       ///< resident memory at the end of the run (likewise)
  double paper_ms = 0.0;          ///< the paper's Table 1 (3D, serial Fortran), 0 if not tabulated
  /// FNV-1a of the final particle positions, velocities and densities: equal on every thread count
  /// when the results are bit-identical.
  std::uint64_t state_checksum = 0;
  /// Time the threads waited, as a fraction of the steps' wall time over the timed windows: at the
  /// schedule's barriers and strip flags and for the region's start and end (ThreadTimes::waiting);
  /// the largest over the threads and their mean (0 on 1 thread).
  double wait_fraction_max = 0.0;
  double wait_fraction_mean = 0.0;
  /// Each thread's waits per sync point (ThreadTimes::waiting_at) over the steps' wall time:
  /// [thread][SyncPoint]; a thread's entries add up to its share of wait_fraction_max and _mean.
  std::vector<std::array<double, n_sync_points>> wait_fraction_at;
  /// The two grid updates' share of the steps (mean over the threads), up to their closing barriers
  /// (ThreadTimes::grid): the waits at those barriers are in the wait fractions.
  double grid_update_fraction = 0.0;
  /// The speed-up over the 1-thread row that `threads` independent 1-thread runs of the same configuration
  /// reached together (median over the rounds; independent_runs.hpp): each round, after the rows' windows,
  /// the runs step at once, each on a thread of its own, for as long as the 1-thread window took. What the
  /// machine gave that many threads of this work at that time, with nothing shared and nothing to wait for: the
  /// speed-up a split of one run can come to. 1 on 1 thread; NaN without a 1-thread count or another
  /// count, with CostBenchmarkOptions::independent_runs off, or when no round completed.
  double independent_speedup = std::numeric_limits<double>::quiet_NaN();
  /// What each thread's loops took over the timed windows (ThreadTimes), for the balance: [thread].
  struct ThreadLoad {
    double slab_share = 0.0;           ///< its slab's particles / all threads' (the scatters' split), over the steps
    double block_share = 0.0;          ///< likewise its block's (the weights, the binning and the stress loop)
    double slab_busy_fraction = 0.0;   ///< its busy time in the scatters / the steps' wall time
    double block_busy_fraction = 0.0;  ///< its busy time in the per-particle loops / the steps' wall time
    double grid_fraction = 0.0;        ///< its time in the grid updates / the steps' wall time
    double wait_fraction = 0.0;        ///< its waits / the steps' wall time (its row of wait_fraction_at, summed)
    double slab_ns_per_particle = 0.0;   ///< its scatter busy time per particle of its slab and step (ns)
    double block_ns_per_particle = 0.0;  ///< its per-particle loops' busy time per particle of its block and step (ns)
  };
  std::vector<ThreadLoad> thread_loads;
  /// Empty when every step ran. Otherwise the stepper's failure ("particle left the box", ...): the
  /// run stopped at the step that failed, and the timings are those of the windows before it.
  std::string failure;
  double failed_at_s = 0.0;       ///< simulated time of the step that failed (when failure is set)
};

/// One level of the scaling study.
struct ScalingRow {
  double scale = 1.0;             ///< k: box, water block and gate x are k times the case's
  int order = 2;
  std::size_t n_particles = 0;
  std::size_t n_dofs = 0;
  int threads = 1;
  long long steps = 0;            ///< timed steps (after the warm-up)
  double ms_per_step = 0.0;       ///< median over the timing windows (wall clock)
  double ns_per_particle_step = 0.0;
  double rss_start_mib = 0.0;     ///< after set-up and warm-up
  double rss_end_mib = 0.0;
  double rss_peak_mib = 0.0;      ///< VmHWM of /proc/self/status
  double bytes_per_particle = 0.0;  ///< (rss_end − resident memory before the state was built) / particles
};

/// Where and when the timings were taken (printed in the '#' header of the CSV files).
struct BenchConditions {
  std::string git_hash;
  std::string machine;            ///< "N cores (CPU model)"
  std::string load_before;        ///< the three load averages of /proc/loadavg
  std::string load_after;
  std::string core_to_core_before;  ///< core_to_core_description() before and after the study
  std::string core_to_core_after;
};

/// nproc and the CPU model of /proc/cpuinfo, e.g. "2 cores (AMD EPYC)".
std::string machine_description();
/// The 1-, 5- and 15-minute load averages of /proc/loadavg.
std::string load_average();

/// The paper's Table 1 (SPEC §5): ms of CPU per step, serial Intel Fortran on a
/// Xeon Gold 6226R, 3D one cell thick, 2×2×2 particles per cell. 0 when the
/// cell size is not in the table.
double paper_table_1_ms(int order, double cell_m);

/// The order statistics [x_(k), x_(n+1−k)] of n values: a distribution-free interval of their distribution's
/// median, which it covers unless k or more values fall on one side of it, probability 2·P(B < k) for B
/// Binomial(n, 1/2). k is the largest with coverage ≥ 95 % (n = 19 windows: k = 5, 98 %); below 6 values no k
/// reaches 95 % and the interval is the range (coverage 1 − 2^(1−n)); NaN for none.
std::pair<double, double> median_interval(std::vector<double> values);

/// Run every configuration of Table 1 (dims × cells × orders × threads, threads innermost: one state
/// per thread count, their timing windows in turn); progress(message) is called before each configuration.
/// A configuration whose run fails keeps its row (CostRow::failure) and the study goes on.
std::vector<CostRow> run_cost_benchmark(const CostBenchmarkOptions& options,
                                        const std::function<void(const std::string&)>& progress);

/// bench.csv: a '#' header block, then dim,order,cell,n_particles,n_dofs,threads,steps,ms_per_step,...,
/// state_checksum,wait_fraction_max,wait_fraction_mean,grid_update_fraction,status ("ok" or "failed"),
/// failed_at_s,failure (both empty when ok),independent_speedup (empty when not measured).
std::string cost_table_csv(const std::vector<CostRow>& rows, const BenchConditions& conditions);

/// bench_waits.csv: the same '#' header block, then dim,order,cell,threads,thread,sync_point,wait_fraction,
/// us_per_step: each configuration's waits per thread and sync point (CostRow::wait_fraction_at; sync_point
/// one of sync_point_names, in the order a step passes them), as a fraction of the steps' wall time and in µs a
/// step. Rows for configurations of more than one thread only (a lone thread waits for nobody).
std::string cost_waits_csv(const std::vector<CostRow>& rows, const BenchConditions& conditions);

/// bench_threads.csv: the same '#' header block, then dim,order,cell,threads,thread,slab_share,block_share,
/// slab_busy_fraction,block_busy_fraction,grid_fraction,wait_fraction,slab_ns_per_particle,block_ns_per_particle:
/// each thread's share of the particle loops and where its step went (CostRow::thread_loads), for every
/// configuration: its 1-thread row is each loop's time per particle alone, against which the others' show what
/// the split adds. Equal ns per particle with unequal shares is a split that could not follow the balance (a slab
/// moves by whole columns); unequal ns per particle, a slower core or costlier particles.
std::string cost_threads_csv(const std::vector<CostRow>& rows, const BenchConditions& conditions);

/// The table printed on stdout; with several thread counts, each row with threads > 1 gets its speed-up
/// over the 1-thread row of the same configuration (ratio of the medians) and whether the results match.
std::string cost_table_text(const std::vector<CostRow>& rows);

/// The cell size of the scaling study (the case's Δ = 0.02 m; Δ, ppc and Δt are never scaled).
inline constexpr double scaling_cell_m = 0.02;

/// Particles the solver builds for config (it builds them: the exact count, rounding included).
std::size_t count_particles(const CaseConfig& config);

/// k = √(target / base): in 2D (and 3D one cell thick) the particle count grows with the area.
double scaling_factor(double target_particles, std::size_t base_particles);

/// The scaling study's case: base with the box, the water blocks, the gate x and the reference height
/// scaled by scale in x and y (z, the 3D thickness, is kept); Δ, ppc, Δt kept; gauges dropped (a
/// smaller box may not hold them, and the bench does not probe); no snapshots; time.end = steps·Δt.
/// base must use a fixed Δt.
CaseConfig scaled_dambreak_case(const CaseConfig& base, double scale, long long steps);

/// The --set overrides that turn base's case file into scaled (as made by scaled_dambreak_case), so
/// that load_case(file, base overrides + these) checks it against every rule of the case file.
std::vector<std::string> scaled_case_overrides(const CaseConfig& scaled);

/// The scaling study: per target count (in the order given), per order, per thread count.
std::vector<ScalingRow> run_scaling_benchmark(const CostBenchmarkOptions& options,
                                              const std::function<void(const std::string&)>& progress);

/// scaling.csv: a '#' header block, then scale,order,n_particles,n_dofs,threads,steps,ms_per_step,...
std::string scaling_table_csv(const std::vector<ScalingRow>& rows, const BenchConditions& conditions);

/// The table printed on stdout, then per order and thread count max/min of ns per particle-step.
std::string scaling_table_text(const std::vector<ScalingRow>& rows);

}  // namespace wcbsmpm
