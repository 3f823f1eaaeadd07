// The cost study: runs the dam break per configuration and times windows of steps.
#include "wcbsmpm/cost_benchmark.hpp"

#include "wcbsmpm/case_config.hpp"
#include "wcbsmpm/setup.hpp"
#include "wcbsmpm/stepper.hpp"

#include <fmt/format.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <unistd.h>

namespace wcbsmpm {
namespace {

double resident_mib() {
  std::ifstream statm("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  statm >> pages_total >> pages_resident;
  return static_cast<double>(pages_resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

template <int Dim, int Order>
CostRow measure(const CaseConfig& config, const CostBenchmarkOptions& options) {
  const auto fluid = make_fluid(config);
  auto grid = make_grid<Dim>(config);
  auto particles = make_particles<Dim>(config, grid, fluid.eos);
  Stepper<Dim, Order> stepper(std::move(grid), std::move(particles), fluid, make_vector<Dim>(config.gravity_m_per_s2),
                              make_gate(config), config.relative_mass_threshold);
  CostRow row;
  row.dim = Dim;
  row.order = Order;
  row.cell_m = config.cell_size_m;
  row.n_particles = stepper.particles().n_particles();
  row.n_dofs = stepper.grid().n_dofs();
  row.threads = options.threads;
  row.paper_ms = paper_table_1_ms(Order, config.cell_size_m);
  const double dt = *config.time_step_s;
  const auto n_steps = static_cast<long long>(std::llround(config.end_time_s / dt));
  const int warm_up = std::min<long long>(50, n_steps / 10);
  for (int k = 0; k < warm_up; ++k) stepper.step(dt);
  row.rss_start_mib = resident_mib();
  using clock = std::chrono::steady_clock;
  std::vector<double> window_ms;
  const auto start = clock::now();
  for (long long done = warm_up; done < n_steps;) {
    const long long w = std::min<long long>(options.window_steps, n_steps - done);
    const auto t0 = clock::now();
    for (long long k = 0; k < w; ++k) stepper.step(dt);
    window_ms.push_back(std::chrono::duration<double, std::milli>(clock::now() - t0).count() / static_cast<double>(w));
    done += w;
    if (stepper.failure().failed) throw std::runtime_error(fmt::format("bench: the run failed: {}", stepper.failure().what));
  }
  const double total_ms = std::chrono::duration<double, std::milli>(clock::now() - start).count();
  row.rss_end_mib = resident_mib();
  row.steps = n_steps - warm_up;
  row.ms_per_step_mean = total_ms / static_cast<double>(std::max<long long>(1, row.steps));
  row.ms_per_step_first_window = window_ms.front();
  row.ms_per_step_last_window = window_ms.back();
  std::vector<double> sorted = window_ms;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  row.ms_per_step = sorted[sorted.size() / 2];
  row.ns_per_particle_step = 1e6 * row.ms_per_step / static_cast<double>(row.n_particles);
  return row;
}

template <int Dim>
CostRow measure_order(const CaseConfig& config, const CostBenchmarkOptions& options) {
  switch (config.order) {
    case 1: return measure<Dim, 1>(config, options);
    case 2: return measure<Dim, 2>(config, options);
    case 3: return measure<Dim, 3>(config, options);
    case 4: return measure<Dim, 4>(config, options);
    default: return measure<Dim, 5>(config, options);
  }
}

}  // namespace

double paper_table_1_ms(int order, double cell_m) {
  static const double table[3][3] = {{15.802, 24.296, 36.592}, {3.590, 5.890, 9.032}, {0.949, 1.636, 2.070}};
  const double cells[3] = {0.01, 0.02, 0.04};
  if (order < 1 || order > 3) return 0.0;
  for (int i = 0; i < 3; ++i)
    if (std::abs(cell_m - cells[i]) < 1e-9) return table[i][order - 1];
  return 0.0;
}

std::vector<CostRow> run_cost_benchmark(const CostBenchmarkOptions& options,
                                        const std::function<void(const std::string&)>& progress) {
#ifdef _OPENMP
  omp_set_num_threads(options.threads);
#endif
  std::vector<CostRow> rows;
  for (const int dim : options.dims)
    for (const double cell : options.cells_m)
      for (const int order : options.orders) {
        std::vector<std::string> set = {fmt::format("basis.order={}", order), fmt::format("domain.cell={}", cell),
                                        fmt::format("time.end={}", options.end_time_s), "output.snapshot_times=[]"};
        if (dim == 3) {  // the paper's set-up: one cell thick at every Δ
          set.push_back(fmt::format("domain.size=[1.61, 0.6, {}]", cell));
          set.push_back(fmt::format("block[0].max=[0.6, 0.3, {}]", cell));
        }
        const CaseConfig config = load_case(dim == 2 ? options.case_2d : options.case_3d, set);
        if (!config.time_step_s) throw CaseError("bench: the dam-break case must use a fixed time.dt");
        progress(fmt::format("bench: {}D q = {} Δ = {} m, {} s of flow on {} thread(s)", dim, order, cell,
                             options.end_time_s, options.threads));
        rows.push_back(dim == 2 ? measure_order<2>(config, options) : measure_order<3>(config, options));
      }
  return rows;
}

std::string cost_table_csv(const std::vector<CostRow>& rows, const std::string& git_hash) {
  std::string text = fmt::format(
      "# wcbsmpm bench: cost per step of the Lobovsky dam break (the paper's Table 1 set-up), git {}\n"
      "# ms_per_step: median over windows of steps (wall clock, after a warm-up); ms_per_step_mean: whole span\n"
      "# paper_ms: the paper's Table 1 (3D one cell thick, serial Intel Fortran, Xeon Gold 6226R); speedup = paper_ms / ms_per_step\n"
      "dim,order,cell,n_particles,n_dofs,threads,steps,ms_per_step,ms_per_step_mean,ms_first_window,ms_last_window,"
      "ns_per_particle_step,rss_start_mib,rss_end_mib,paper_ms,speedup\n",
      git_hash);
  for (const auto& r : rows)
    text += fmt::format("{},{},{},{},{},{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.4g},{:.4g},{},{:.4g}\n", r.dim, r.order,
                        r.cell_m, r.n_particles, r.n_dofs, r.threads, r.steps, r.ms_per_step, r.ms_per_step_mean,
                        r.ms_per_step_first_window, r.ms_per_step_last_window, r.ns_per_particle_step, r.rss_start_mib,
                        r.rss_end_mib, r.paper_ms, r.paper_ms > 0.0 ? r.paper_ms / r.ms_per_step : 0.0);
  return text;
}

}  // namespace wcbsmpm
