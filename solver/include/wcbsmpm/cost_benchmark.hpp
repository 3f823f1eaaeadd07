// The cost study of the paper's Table 1: ms per step of the dam break by order, cell size and dimension.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace wcbsmpm {

struct CostBenchmarkOptions {
  std::string case_2d;                       ///< the 2D dam-break case file
  std::string case_3d;                       ///< the 3D one-cell-thick case file
  std::vector<int> dims{2, 3};
  std::vector<int> orders{1, 2, 3};
  std::vector<double> cells_m{0.04, 0.02, 0.01};
  double end_time_s = 0.2;                   ///< simulated time per configuration (s)
  int threads = 1;
  int window_steps = 500;                    ///< steps per timing window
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
  double ns_per_particle_step = 0.0;
  double rss_start_mib = 0.0;     ///< resident memory after set-up
  double rss_end_mib = 0.0;       ///< resident memory at the end of the run
  double paper_ms = 0.0;          ///< the paper's Table 1 (3D, serial Fortran), 0 if not tabulated
};

/// The paper's Table 1 (SPEC §5): ms of CPU per step, serial Intel Fortran on a
/// Xeon Gold 6226R, 3D one cell thick, 2×2×2 particles per cell. 0 when the
/// cell size is not in the table.
double paper_table_1_ms(int order, double cell_m);

/// Run every configuration; progress(message) is called before each.
std::vector<CostRow> run_cost_benchmark(const CostBenchmarkOptions& options,
                                        const std::function<void(const std::string&)>& progress);

/// bench.csv: a '#' header block, then dim,order,cell,n_particles,n_dofs,threads,steps,ms_per_step,...
std::string cost_table_csv(const std::vector<CostRow>& rows, const std::string& git_hash);

}  // namespace wcbsmpm
