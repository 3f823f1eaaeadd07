// The cost study of `wcbsmpm bench`: runs the dam break per configuration and times windows of steps.
#include "wcbsmpm/cost_benchmark.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "wcbsmpm/independent_runs.hpp"
#include "wcbsmpm/setup.hpp"
#include "wcbsmpm/stepper.hpp"
#ifdef _OPENMP
#include <omp.h>
#endif

#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <tuple>
#include <utility>

namespace wcbsmpm {
namespace {

double resident_mib() {
  std::ifstream statm("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  statm >> pages_total >> pages_resident;
  return static_cast<double>(pages_resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

/// VmHWM of /proc/self/status (MiB), 0 if the kernel does not report it.
double peak_resident_mib() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // "VmHWM:  1234 kB"
  return 0.0;
}

/// Makes VmHWM the peak of what follows rather than of the whole process (Linux ≥ 4.0; where
/// clear_refs is not writable, VmHWM stays the process's peak so far).
void reset_peak_resident() {
  std::ofstream clear_refs("/proc/self/clear_refs");
  if (clear_refs) clear_refs << "5";
}

template <typename T>
void fnv1a(std::uint64_t& hash, const T* data, std::size_t count) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < count * sizeof(T); ++i) {
    hash ^= bytes[i];
    hash *= 0x100000001b3ULL;
  }
}

template <int Dim>
std::uint64_t state_checksum(const Particles<Dim>& particles) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  const std::size_t n = particles.n_particles();
  fnv1a(hash, particles.x_p.data(), n);
  fnv1a(hash, particles.v_p.data(), n);
  fnv1a(hash, particles.rho_p.data(), n);
  return hash;
}

/// The median of a non-empty list (the upper one of an even count).
double median(std::vector<double> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

/// `count` steps of dt in one parallel region (Stepper::step_while), as run_case() steps; fewer after a failed one.
template <int Dim, int Order>
void steps_in_one_region(Stepper<Dim, Order>& stepper, double dt, long long count) {
  if (count <= 0 || stepper.failure().failed) return;
  long long done = 0;
  stepper.step_while(dt, [&] { return ++done < count ? dt : 0.0; });
}

/// How many steps measure() takes: untimed warm-up, then timed windows of `window` steps.
struct StepPlan {
  long long warm_up = 0;
  long long timed = 1;
  long long window = 500;
  bool independent_runs = true;  // time each count's independent runs (CostRow::independent_speedup)
};

struct Measurement {
  CostRow row;
  double rss_before_setup_mib = 0.0;
  double rss_peak_mib = 0.0;
};

/// Times one configuration on every count of `threads`: one state per count, each warmed up on its own
/// count, then the timing windows in turn (window k on every count, then window k + 1). The counts
/// compared are so timed seconds apart over the same stretch of the flow, under the same load and the
/// same phase of a shared machine, not one whole run after the other. With plan.independent_runs and a
/// 1-thread count, each round ends with a window of independent runs per count T > 1 (T 1-thread states of
/// their own, step_independently) as long as that round's 1-thread window. The memory columns are the
/// process's, with every count's state in it and the independent runs'.
template <int Dim, int Order>
std::vector<Measurement> measure(const CaseConfig& config, const std::vector<int>& threads, const StepPlan& plan) {
#ifdef __GLIBC__
  malloc_trim(0);  // hand back the heap a previous configuration freed, or it hides this one's memory
#endif
  reset_peak_resident();
  const double rss_before_setup_mib = resident_mib();
  const auto set_threads = [](int count) {
#ifdef _OPENMP
    omp_set_num_threads(count);
#else
    (void)count;
#endif
  };
  const auto fluid = make_fluid(config);
  const double dt = *config.time_step_s;
  // A state of the configuration, warmed up on `count` threads.
  const auto warmed_up_state = [&](int count) {
    auto grid = make_grid<Dim>(config);
    auto particles = make_particles<Dim>(config, grid, fluid.eos);
    auto stepper = std::make_unique<Stepper<Dim, Order>>(
        std::move(grid), std::move(particles), fluid, make_vector<Dim>(config.gravity_m_per_s2),
        make_gate(config), config.relative_mass_threshold, StepChecks{}, make_wall_contacts(config));
    set_threads(count);
    steps_in_one_region(*stepper, dt, plan.warm_up);
    return stepper;
  };
  std::vector<std::unique_ptr<Stepper<Dim, Order>>> steppers;
  for (const int count : threads) steppers.push_back(warmed_up_state(count));
  // The independent runs: count T > 1 has T states of its own, each stepped on one thread.
  const auto one_thread = std::find(threads.begin(), threads.end(), 1);
  const bool time_independent = plan.independent_runs && one_thread != threads.end() &&
                                std::any_of(threads.begin(), threads.end(), [](int count) { return count > 1; });
  const auto serial_index = static_cast<std::size_t>(one_thread - threads.begin());
  std::vector<std::vector<std::unique_ptr<Stepper<Dim, Order>>>> independent(threads.size());
  for (std::size_t i = 0; i < threads.size() && time_independent; ++i)
    for (int r = 0; r < threads[i] && threads[i] > 1; ++r) independent[i].push_back(warmed_up_state(1));
  const double rss_start_mib = resident_mib();
  for (auto& stepper : steppers) stepper->reset_times();  // the waits of the timed windows only
  using clock = std::chrono::steady_clock;
  std::vector<std::vector<double>> window_ms(threads.size());
  std::vector<double> total_ms(threads.size(), 0.0);
  std::vector<long long> timed_steps(threads.size(), 0);
  std::vector<std::vector<double>> independent_speedups(threads.size());
  std::vector<bool> independent_failed(threads.size(), false);
  long long independent_rounds = 0;
  // A failed step ends the configuration: the states are bit-identical, so every count fails there. The
  // window that failed is not timed.
  const auto failed = [&] {
    return std::any_of(steppers.begin(), steppers.end(), [](const auto& s) { return s->failure().failed; });
  };
  for (long long done = 0; done < plan.timed && !failed();) {
    const long long w = std::min(plan.window, plan.timed - done);
    for (std::size_t i = 0; i < threads.size() && !failed(); ++i) {
      set_threads(threads[i]);
      Stepper<Dim, Order>& stepper = *steppers[i];
      const auto t0 = clock::now();
      steps_in_one_region(stepper, dt, w);
      const double ms = std::chrono::duration<double, std::milli>(clock::now() - t0).count();
      if (stepper.failure().failed) break;
      window_ms[i].push_back(ms / static_cast<double>(w));
      total_ms[i] += ms;
      timed_steps[i] += w;
    }
    // The independent runs, after the round's windows (every count took its window unless one failed), each
    // for as long as the round's 1-thread window took.
    if (time_independent && !failed()) {
      const double serial_s = 1e-3 * window_ms[serial_index].back() * static_cast<double>(w);
      ++independent_rounds;
      for (std::size_t i = 0; i < threads.size(); ++i) {
        if (independent[i].empty() || independent_failed[i]) continue;
        const std::vector<RunTime> runs = step_independently(independent[i], dt, serial_s);
        independent_failed[i] = std::any_of(independent[i].begin(), independent[i].end(),
                                            [](const auto& s) { return s->failure().failed; });
        if (!independent_failed[i])
          independent_speedups[i].push_back(combined_speedup(serial_s / static_cast<double>(w), runs));
      }
    }
    done += w;
  }
  const double rss_end_mib = resident_mib(), rss_peak_mib = peak_resident_mib();
  const auto first_failed =
      std::find_if(steppers.begin(), steppers.end(), [](const auto& s) { return s->failure().failed; });
  std::vector<Measurement> measurements(threads.size());
  for (std::size_t i = 0; i < threads.size(); ++i) {
    Measurement& m = measurements[i];
    m.rss_before_setup_mib = rss_before_setup_mib;
    m.rss_peak_mib = rss_peak_mib;
    CostRow& row = m.row;
    row.dim = Dim;
    row.order = Order;
    row.cell_m = config.cell_size_m;
    row.n_particles = steppers[i]->particles().n_particles();
    row.n_dofs = steppers[i]->grid().n_dofs();
    row.threads = threads[i];
    row.paper_ms = paper_table_1_ms(Order, config.cell_size_m);
    row.rss_start_mib = rss_start_mib;
    row.rss_end_mib = rss_end_mib;
    row.steps = timed_steps[i];
    if (first_failed != steppers.end()) {  // every count's row: their states are the same
      row.failure = (*first_failed)->failure().what;
      row.failed_at_s = (*first_failed)->time();
    }
    const double no_window = std::numeric_limits<double>::quiet_NaN();  // failed in the warm-up or first window
    row.ms_per_step_mean = row.steps > 0 ? total_ms[i] / static_cast<double>(row.steps) : no_window;
    row.ms_per_step_first_window = window_ms[i].empty() ? no_window : window_ms[i].front();
    row.ms_per_step_last_window = window_ms[i].empty() ? no_window : window_ms[i].back();
    row.ms_per_step = no_window;
    row.ms_per_step_low = row.ms_per_step_high = no_window;
    if (!window_ms[i].empty()) {
      row.ms_per_step = median(window_ms[i]);
      std::tie(row.ms_per_step_low, row.ms_per_step_high) = median_interval(window_ms[i]);
    }
    if (i == serial_index && independent_rounds > 0) row.independent_speedup = 1.0;  // itself, by definition
    if (!independent_speedups[i].empty()) row.independent_speedup = median(independent_speedups[i]);
    row.ns_per_particle_step = 1e6 * row.ms_per_step / static_cast<double>(row.n_particles);
    row.state_checksum = state_checksum(steppers[i]->particles());
    if (const double step_s = steppers[i]->step_seconds(); step_s > 0.0) {
      double wait_sum = 0.0, grid_sum = 0.0, slab_particles = 0.0, block_particles = 0.0;
      for (int t = 0; t < threads[i]; ++t) {
        const ThreadTimes times = steppers[i]->thread_times(t);
        auto& at = row.wait_fraction_at.emplace_back();
        for (std::size_t k = 0; k < n_sync_points; ++k) at[k] = times.waiting_at[k] / step_s;
        row.wait_fraction_max = std::max(row.wait_fraction_max, times.waiting / step_s);
        wait_sum += times.waiting / step_s;
        grid_sum += times.grid / step_s;
        const auto per_particle_ns = [](double busy, double particles) {
          return particles > 0.0 ? 1e9 * busy / particles : 0.0;
        };
        row.thread_loads.push_back({times.slab_particles, times.block_particles, times.slab_busy / step_s,
                                    times.block_busy / step_s, times.grid / step_s, times.waiting / step_s,
                                    per_particle_ns(times.slab_busy, times.slab_particles),
                                    per_particle_ns(times.block_busy, times.block_particles)});
        slab_particles += times.slab_particles;
        block_particles += times.block_particles;
      }
      for (auto& load : row.thread_loads) {  // the particle counts become shares
        load.slab_share = slab_particles > 0.0 ? load.slab_share / slab_particles : 0.0;
        load.block_share = block_particles > 0.0 ? load.block_share / block_particles : 0.0;
      }
      row.wait_fraction_mean = wait_sum / threads[i];
      row.grid_update_fraction = grid_sum / threads[i];
    }
  }
  return measurements;
}

template <int Dim>
std::vector<Measurement> measure_order(const CaseConfig& config, const std::vector<int>& threads,
                                       const StepPlan& plan) {
  switch (config.order) {
    case 1: return measure<Dim, 1>(config, threads, plan);
    case 2: return measure<Dim, 2>(config, threads, plan);
    case 3: return measure<Dim, 3>(config, threads, plan);
    case 4: return measure<Dim, 4>(config, threads, plan);
    default: return measure<Dim, 5>(config, threads, plan);
  }
}

std::vector<Measurement> measure_case(const CaseConfig& config, const std::vector<int>& threads,
                                      const StepPlan& plan) {
  return config.dim == 2 ? measure_order<2>(config, threads, plan) : measure_order<3>(config, threads, plan);
}

// How libgomp's threads wait (read once at its start-up): on a loaded machine a thread that spins at a barrier
// keeps its core while its partner waits for one, and the 2-thread rows change by several times with it.
std::string wait_policy() {
  const auto value = [](const char* name) {
    const char* v = std::getenv(name);
    return v ? std::string(v) : std::string("unset");
  };
  return fmt::format("OMP_WAIT_POLICY {}, GOMP_SPINCOUNT {}", value("OMP_WAIT_POLICY"), value("GOMP_SPINCOUNT"));
}

std::string conditions_header(const BenchConditions& c) {
  return fmt::format("# git {}; machine: {}\n# load average (1, 5, 15 min) before: {}; after: {}\n# threads wait: {}\n"
                     "# a cache line from core to core (one way) before: {}; after: {}\n",
                     c.git_hash, c.machine, c.load_before, c.load_after, wait_policy(), c.core_to_core_before,
                     c.core_to_core_after);
}

}  // namespace

std::pair<double, double> median_interval(std::vector<double> values) {
  const auto n = static_cast<long long>(values.size());
  if (n == 0) return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  std::sort(values.begin(), values.end());
  long long k = 1;
  // P(B ≤ j), summed term by term, each C(n, j) 2^−n in logs (2^−n underflows past 1074 values).
  const double log_all = std::lgamma(static_cast<double>(n) + 1.0) - static_cast<double>(n) * std::log(2.0);
  double at_most_j = 0.0;
  for (long long j = 0; j < n; ++j) {
    at_most_j += std::exp(log_all - std::lgamma(static_cast<double>(j) + 1.0) - std::lgamma(static_cast<double>(n - j) + 1.0));
    if (2.0 * at_most_j > 0.05) break;
    k = j + 1;  // coverage 1 − 2 P(B < k) ≥ 95 %
  }
  k = std::min(k, (n + 1) / 2);
  return {values[static_cast<std::size_t>(k - 1)], values[static_cast<std::size_t>(n - k)]};
}

std::string source_cases_dir() { return WCBSMPM_CASES_DIR; }

std::string bench_case_path(const std::string& name, const std::string& cases_dir) {
  namespace fs = std::filesystem;
  if (!cases_dir.empty()) return (fs::path(cases_dir) / name).string();
  const fs::path in_root = fs::path("verification/cases") / name;
  std::error_code ec;
  if (fs::exists(in_root, ec)) return in_root.string();
  return (fs::path(source_cases_dir()) / name).string();
}

std::string machine_description() {
  cpu_set_t set;
  CPU_ZERO(&set);
  // nproc's count: the CPUs this process may run on.
  const long cores =
      sched_getaffinity(0, sizeof(set), &set) == 0 ? CPU_COUNT(&set) : sysconf(_SC_NPROCESSORS_ONLN);
  std::string model = "unknown CPU";
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);)
    if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos) {
      model = line.substr(line.find(':') + 1);
      model.erase(0, model.find_first_not_of(" \t"));
      break;
    }
  return fmt::format("{} cores ({})", cores, model);
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");  // "0.52 0.58 0.59 1/123 4567"
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return fmt::format("{} {} {}", one, five, fifteen);
}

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
  std::vector<CostRow> rows;
  for (const int dim : options.dims)
    for (const double cell : options.cells_m)
      for (const int order : options.orders) {
        std::vector<std::string> set = {
            fmt::format("basis.order={}", order), fmt::format("domain.cell={}", cell),
            fmt::format("time.end={}", options.end_time_s), "output.snapshot_times=[]",
            // The wall pressure sensors sit on the shipped 0.02 m slab (a thinner one has no room for their
            // faces); the step timed here does not read them.
            "pressure_probe=[]"};
        if (dim == 3) {  // the paper's set-up: one cell thick at every Δ
          set.push_back(fmt::format("domain.size=[1.61, 0.6, {}]", cell));
          set.push_back(fmt::format("block[0].max=[0.6, 0.3, {}]", cell));
        }
        const CaseConfig config = load_case(dim == 2 ? options.case_2d : options.case_3d, set);
        if (!config.time_step_s) throw CaseError("bench: the dam-break case must use a fixed time.dt");
        const auto n_steps = static_cast<long long>(std::llround(config.end_time_s / *config.time_step_s));
        StepPlan plan;
        plan.warm_up = std::min<long long>(50, n_steps / 10);
        plan.timed = std::max<long long>(1, n_steps - plan.warm_up);
        plan.window = options.window_steps;
        plan.independent_runs = options.independent_runs;
        // Thread counts innermost, their windows in turn: the rows to compare are timed over the same
        // seconds of the machine.
        progress(fmt::format("bench: {}D q = {} Δ = {} m, {} s of flow on {} thread(s){}", dim, order, cell,
                             options.end_time_s, fmt::join(options.threads, ", "),
                             options.threads.size() > 1 ? ", windows in turn" : ""));
        for (const Measurement& m : measure_case(config, options.threads, plan)) rows.push_back(m.row);
      }
  return rows;
}

std::string cost_table_csv(const std::vector<CostRow>& rows, const BenchConditions& conditions) {
  std::string text =
      "# wcbsmpm bench: cost per step of the Lobovsky dam break (the paper's Table 1 set-up)\n" +
      conditions_header(conditions) +
      "# ms_per_step: median over windows of steps (wall clock, after a warm-up);\n"
      "# ms_per_step_mean: the whole measured span / steps\n"
      "# paper_ms: the paper's Table 1 (3D one cell thick, serial Intel Fortran, Xeon Gold 6226R); "
      "speedup = paper_ms / ms_per_step\n"
      "# state_checksum: FNV-1a of the final particle positions, velocities and densities (equal on every "
      "thread count when the results are bit-identical)\n"
      "# wait_fraction_max, wait_fraction_mean: time a thread waited (barriers and strip flags of the step's "
      "schedule, the region's start and end) / the steps' wall time, over the timed windows; the largest "
      "over the threads and their mean\n"
      "# grid_update_fraction: the grid loops' share of the steps (the clear and the two grid updates, mean "
      "over the threads); the waits at their closing barriers are in the wait fractions, not in it\n"
      "# status: ok, or failed (the run stopped at the step that failed, at simulated time failed_at_s, for "
      "the reason in failure; the timings are those of the windows before it)\n"
      "# independent_speedup: the speed-up over the 1-thread row that `threads` independent 1-thread runs of the "
      "same configuration reached together, each on a thread of its own, stepping for as long as each round's "
      "1-thread window (median over the rounds): what the machine gave that many threads of this work, nothing "
      "shared and nothing to wait for; 1 on 1 thread; empty when not measured (no 1-thread row, no other "
      "thread count, or --no-independent-runs)\n"
      "# ms_per_step_low, ms_per_step_high: the windows' order statistics around their median that cover the "
      "median of their distribution with probability >= 95 % (distribution-free; the windows' range below 6 "
      "windows): the timing's scatter, for judging a ratio of two rows near a bound\n"
      "dim,order,cell,n_particles,n_dofs,threads,steps,ms_per_step,ms_per_step_mean,ms_first_window,"
      "ms_last_window,ns_per_particle_step,rss_start_mib,rss_end_mib,paper_ms,speedup,state_checksum,"
      "wait_fraction_max,wait_fraction_mean,grid_update_fraction,status,failed_at_s,failure,independent_speedup,"
      "ms_per_step_low,ms_per_step_high\n";
  for (const auto& r : rows)
    text += fmt::format(
        "{},{},{},{},{},{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.4g},{:.4g},{},{:.4g},{:016x},{:.4f},{:.4f},{:.4f},{},{},"
        "{},{},{:.6g},{:.6g}\n",
        r.dim,
        r.order, r.cell_m, r.n_particles, r.n_dofs, r.threads, r.steps, r.ms_per_step, r.ms_per_step_mean,
        r.ms_per_step_first_window, r.ms_per_step_last_window, r.ns_per_particle_step, r.rss_start_mib,
        r.rss_end_mib, r.paper_ms, r.paper_ms > 0.0 ? r.paper_ms / r.ms_per_step : 0.0, r.state_checksum,
        r.wait_fraction_max, r.wait_fraction_mean, r.grid_update_fraction, r.failure.empty() ? "ok" : "failed", r.failure.empty() ? "" : fmt::format("{:.6g}", r.failed_at_s),
        r.failure, std::isnan(r.independent_speedup) ? "" : fmt::format("{:.4f}", r.independent_speedup),
        r.ms_per_step_low, r.ms_per_step_high);
  return text;
}

std::string cost_waits_csv(const std::vector<CostRow>& rows, const BenchConditions& conditions) {
  std::string text =
      "# wcbsmpm bench: where the threads of a step wait (the rows of bench.csv with more than one thread)\n" +
      conditions_header(conditions) +
      "# per thread and sync point, in the order a step passes them: region_start (a worker's wake-up), the "
      "schedule build's two barriers (binning, ordering), P2G's strip flags and closing barrier, the grid "
      "update's barrier, G2P + remap's flags and barrier, the remapped velocity's barrier, region_end (the "
      "join)\n"
      "# wait_fraction: the thread's wait there / the steps' wall time, over the timed windows (a thread's "
      "rows add up to its wait fraction in bench.csv); us_per_step: wait_fraction × bench.csv's ms_per_step_mean, "
      "in microseconds\n"
      "dim,order,cell,threads,thread,sync_point,wait_fraction,us_per_step\n";
  for (const auto& r : rows) {
    if (r.threads < 2) continue;
    for (std::size_t t = 0; t < r.wait_fraction_at.size(); ++t)
      for (std::size_t k = 0; k < n_sync_points; ++k)
        text += fmt::format("{},{},{},{},{},{},{:.5f},{:.4g}\n", r.dim, r.order, r.cell_m, r.threads, t,
                            sync_point_names[k], r.wait_fraction_at[t][k],
                            1e3 * r.wait_fraction_at[t][k] * r.ms_per_step_mean);
  }
  return text;
}

std::string cost_threads_csv(const std::vector<CostRow>& rows, const BenchConditions& conditions) {
  std::string text =
      "# wcbsmpm bench: each thread's share of the particle loops and where its step went (every row of "
      "bench.csv: a 1-thread row gives each loop's time per particle alone, the others' baseline)\n" +
      conditions_header(conditions) +
      "# slab_share, block_share: the particles of its slab (the two scatters) and of its block (weights, binning, "
      "stress), summed over the timed steps, over all threads'\n"
      "# *_fraction: its busy time in the scatters and in the per-particle loops, its time in the grid loops "
      "(the clear and the two updates) and its waits, over the steps' wall time (the rest: the clock reads and "
      "the step's serial part)\n"
      "# *_ns_per_particle: its busy time per particle of its slab or block, per step; equal values with unequal "
      "shares mean a split that could not follow the balance (a slab boundary moves by whole columns)\n"
      "dim,order,cell,threads,thread,slab_share,block_share,slab_busy_fraction,block_busy_fraction,grid_fraction,"
      "wait_fraction,slab_ns_per_particle,block_ns_per_particle\n";
  for (const auto& r : rows) {
    for (std::size_t t = 0; t < r.thread_loads.size(); ++t) {
      const auto& l = r.thread_loads[t];
      text += fmt::format("{},{},{},{},{},{:.5f},{:.5f},{:.5f},{:.5f},{:.5f},{:.5f},{:.4g},{:.4g}\n", r.dim, r.order,
                          r.cell_m, r.threads, t, l.slab_share, l.block_share, l.slab_busy_fraction,
                          l.block_busy_fraction, l.grid_fraction, l.wait_fraction, l.slab_ns_per_particle,
                          l.block_ns_per_particle);
    }
  }
  return text;
}

std::string cost_table_text(const std::vector<CostRow>& rows) {
  bool several_thread_counts = false;
  for (const auto& r : rows)
    several_thread_counts = several_thread_counts || r.threads != rows.front().threads;
  std::string table = fmt::format("{:>3} {:>5} {:>6} {:>9} {:>7} {:>10} {:>10} {:>8}", "dim", "order", "cell",
                                  "particles", "threads", "ms/step", "paper ms", "speedup");
  if (several_thread_counts)
    table += fmt::format(" {:>20} {:>8} {:>14} {:>11}", "speed-up vs 1 thread", "indep.", "same as 1 thr.",
                         "waiting max");
  table += "\n";
  for (const auto& r : rows) {
    const bool timed = !std::isnan(r.ms_per_step);  // a run that failed before its first window is not
    table += fmt::format("{:>3} {:>5} {:>6} {:>9} {:>7} {:>10} {:>10} {:>8}", r.dim, r.order, r.cell_m,
                         r.n_particles, r.threads, timed ? fmt::format("{:.4f}", r.ms_per_step) : "-",
                         r.paper_ms > 0 ? fmt::format("{:.3f}", r.paper_ms) : "-",
                         r.paper_ms > 0 && timed ? fmt::format("{:.1f}x", r.paper_ms / r.ms_per_step) : "-");
    if (!r.failure.empty()) {
      table += fmt::format("  FAILED at t = {:.6g} s: {} ({} steps timed)\n", r.failed_at_s, r.failure, r.steps);
      continue;
    }
    if (several_thread_counts) {
      const auto serial = std::find_if(rows.begin(), rows.end(), [&r](const CostRow& s) {
        return s.threads == 1 && s.dim == r.dim && s.order == r.order &&
               std::abs(s.cell_m - r.cell_m) < 1e-12;
      });
      const bool compare = r.threads > 1 && serial != rows.end();
      table += fmt::format(
          " {:>20} {:>8} {:>14} {:>11}", compare ? fmt::format("{:.2f}x", serial->ms_per_step / r.ms_per_step) : "-",
          compare && !std::isnan(r.independent_speedup) ? fmt::format("{:.2f}x", r.independent_speedup) : "-",
          compare ? (serial->state_checksum == r.state_checksum ? "bit-identical" : "DIFFERENT") : "-",
          r.threads > 1 ? fmt::format("{:.1f} %", 100.0 * r.wait_fraction_max) : "-");
    }
    table += "\n";
  }
  return table;
}

std::size_t count_particles(const CaseConfig& config) {
  const auto fluid = make_fluid(config);
  if (config.dim == 2) return make_particles<2>(config, make_grid<2>(config), fluid.eos).n_particles();
  return make_particles<3>(config, make_grid<3>(config), fluid.eos).n_particles();
}

double scaling_factor(double target_particles, std::size_t base_particles) {
  return std::sqrt(target_particles / static_cast<double>(base_particles));
}

CaseConfig scaled_dambreak_case(const CaseConfig& base, double scale, long long steps) {
  if (!base.time_step_s) throw CaseError("bench: the scaling study needs a case with a fixed time.dt");
  CaseConfig c = base;
  for (int a = 0; a < 2; ++a) {  // x and y only: a 3D one-cell-thick case stays one cell thick
    const auto i = static_cast<std::size_t>(a);
    c.domain_size_m[i] *= scale;
    for (auto& block : c.blocks) {
      block.min_m[i] *= scale;
      block.max_m[i] *= scale;
    }
  }
  c.gate_x_m *= scale;
  c.reference_height_m *= scale;
  c.gauges.clear();
  c.pressure_probes.clear();  // on the scaled box's wall they would be elsewhere; nothing here reads them
  c.pressure_interval_s = 0.0;
  c.snapshot_times_s.clear();
  c.snapshot_interval_s = 0.0;
  c.end_time_s = static_cast<double>(steps) * *c.time_step_s;
  c.source = fmt::format("{} (scaled ×{:.4g})", base.source, scale);
  return c;
}

std::vector<std::string> scaled_case_overrides(const CaseConfig& scaled) {
  const auto list = [](const std::vector<double>& v) { return fmt::format("[{}]", fmt::join(v, ", ")); };
  std::vector<std::string> set = {fmt::format("domain.size={}", list(scaled.domain_size_m)), "gauge=[]",
                                  "pressure_probe=[]", "output.snapshot_times=[]", "output.vtu_dt=0.0",
                                  fmt::format("time.end={}", scaled.end_time_s),
                                  fmt::format("reference.h0={}", scaled.reference_height_m)};
  for (std::size_t b = 0; b < scaled.blocks.size(); ++b) {
    set.push_back(fmt::format("block[{}].min={}", b, list(scaled.blocks[b].min_m)));
    set.push_back(fmt::format("block[{}].max={}", b, list(scaled.blocks[b].max_m)));
  }
  if (scaled.has_gate) set.push_back(fmt::format("gate.x={}", scaled.gate_x_m));
  return set;
}

std::vector<ScalingRow> run_scaling_benchmark(const CostBenchmarkOptions& options,
                                              const std::function<void(const std::string&)>& progress) {
  StepPlan plan;
  plan.warm_up = 50;
  plan.timed = options.scaling_steps;
  plan.window = std::max<long long>(1, options.scaling_steps / 10);  // a median over 10 windows
  plan.independent_runs = false;  // scaling.csv has no column for it
  const auto base_set = [](int order) {
    return std::vector<std::string>{fmt::format("basis.order={}", order),
                                    fmt::format("domain.cell={}", scaling_cell_m),
                                    "output.snapshot_times=[]"};
  };
  const std::size_t base_particles =
      count_particles(load_case(options.case_2d, base_set(options.orders.front())));
  if (base_particles == 0) throw CaseError(fmt::format("bench: {} has no particles", options.case_2d));
  std::vector<ScalingRow> rows;
  for (const double target : options.scaling_particles) {
    const double scale = scaling_factor(target, base_particles);
    for (const int order : options.orders) {
      const CaseConfig base = load_case(options.case_2d, base_set(order));
      const CaseConfig config = scaled_dambreak_case(base, scale, plan.warm_up + plan.timed);
      // The rules of the case file (block inside the box, particle and DOF limits) hold for the scaled case.
      std::vector<std::string> set = base_set(order);
      for (auto& s : scaled_case_overrides(config)) set.push_back(std::move(s));
      load_case(options.case_2d, set);
      for (const int threads : options.threads) {
        progress(fmt::format("bench --scaling: {} particles (box ×{:.3g}), q = {}, {} steps on {} thread(s)",
                             fmt::format("{:.0f}", target), scale, order, plan.timed, threads));
        const Measurement m = measure_case(config, {threads}, plan).front();  // alone: its own memory
        if (!m.row.failure.empty())
          throw std::runtime_error(fmt::format("bench --scaling: the run of {} particles, q = {} failed at t = {:.6g} s: {}",
                                               m.row.n_particles, order, m.row.failed_at_s, m.row.failure));
        ScalingRow r;
        r.scale = scale;
        r.order = order;
        r.n_particles = m.row.n_particles;
        r.n_dofs = m.row.n_dofs;
        r.threads = threads;
        r.steps = m.row.steps;
        r.ms_per_step = m.row.ms_per_step;
        r.ns_per_particle_step = m.row.ns_per_particle_step;
        r.rss_start_mib = m.row.rss_start_mib;
        r.rss_end_mib = m.row.rss_end_mib;
        r.rss_peak_mib = m.rss_peak_mib;
        r.bytes_per_particle = (m.row.rss_end_mib - m.rss_before_setup_mib) * 1024.0 * 1024.0 /
                               static_cast<double>(m.row.n_particles);
        rows.push_back(r);
      }
    }
  }
  return rows;
}

std::string scaling_table_csv(const std::vector<ScalingRow>& rows, const BenchConditions& conditions) {
  std::string text =
      "# wcbsmpm bench --scaling: cost per particle per step as the 2D dam break's box grows (Δ = 0.02 m)\n" +
      conditions_header(conditions) +
      "# scale: box, water block and gate x are scale × the case's (Δ, particles per cell, Δt kept)\n"
      "# ms_per_step: median over windows of steps (wall clock, after a warm-up)\n"
      "# rss_peak_mib: VmHWM of the configuration; bytes_per_particle: (rss_end − RSS before the state was "
      "built) / n_particles\n"
      "scale,order,n_particles,n_dofs,threads,steps,ms_per_step,ns_per_particle_step,"
      "rss_start_mib,rss_end_mib,rss_peak_mib,bytes_per_particle\n";
  for (const auto& r : rows)
    text += fmt::format("{:.6g},{},{},{},{},{},{:.6g},{:.6g},{:.4g},{:.4g},{:.4g},{:.4g}\n", r.scale, r.order,
                        r.n_particles, r.n_dofs, r.threads, r.steps, r.ms_per_step, r.ns_per_particle_step,
                        r.rss_start_mib, r.rss_end_mib, r.rss_peak_mib, r.bytes_per_particle);
  return text;
}

std::string scaling_table_text(const std::vector<ScalingRow>& rows) {
  std::string table = fmt::format("{:>7} {:>5} {:>7} {:>9} {:>9} {:>10} {:>12} {:>9} {:>9} {:>9} {:>10}\n",
                                  "scale", "order", "threads", "particles", "DOFs", "ms/step", "ns/(p·step)",
                                  "RSS0 MiB", "RSS1 MiB", "peak MiB", "B/particle");
  for (const auto& r : rows)
    table += fmt::format(
        "{:>7.3f} {:>5} {:>7} {:>9} {:>9} {:>10.4f} {:>12.1f} {:>9.1f} {:>9.1f} {:>9.1f} {:>10.0f}\n",
        r.scale, r.order, r.threads, r.n_particles, r.n_dofs, r.ms_per_step, r.ns_per_particle_step,
        r.rss_start_mib, r.rss_end_mib, r.rss_peak_mib, r.bytes_per_particle);
  // The target: ns per particle-step flat within ±25 % over the levels.
  std::map<std::pair<int, int>, std::vector<const ScalingRow*>> by_order_threads;
  for (const auto& r : rows) by_order_threads[{r.order, r.threads}].push_back(&r);
  for (const auto& [key, levels] : by_order_threads) {
    const auto [lo, hi] = std::minmax_element(levels.begin(), levels.end(), [](const auto* a, const auto* b) {
      return a->ns_per_particle_step < b->ns_per_particle_step;
    });
    table += fmt::format(
        "q = {}, {} thread(s): ns per particle-step max/min = {:.2f} over {} level(s) "
        "({} to {} particles)\n",
        key.first, key.second, (*hi)->ns_per_particle_step / (*lo)->ns_per_particle_step, levels.size(),
        levels.front()->n_particles, levels.back()->n_particles);
  }
  return table;
}

}  // namespace wcbsmpm
