// `wcbsmpm bench`'s set-up, not its timings (performance is never asserted in tests): the scaled case of
// the scaling study, the states of the thread counts timed in turn, the layout of bench.csv and of the
// printed table, and where the verb finds its cases.
#include "wcbsmpm/core_to_core.hpp"
#include "wcbsmpm/cost_benchmark.hpp"
#include "wcbsmpm/independent_runs.hpp"
#include "wcbsmpm/setup.hpp"

#include <gtest/gtest.h>

#include <sched.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

using wcbsmpm::CaseConfig;

const std::string case_2d = std::string(WCBSMPM_CASES_DIR) + "/dambreak_lobovsky_h300.toml";
const std::vector<std::string> base_set = {"domain.cell=0.02", "output.snapshot_times=[]"};
constexpr long long steps = 350;  // the default warm-up + --scaling-steps

CaseConfig base_case() { return wcbsmpm::load_case(case_2d, base_set); }

TEST(ScalingCase, BaseIsTheUnscaledCaseAtTwoCentimetres) {
  const CaseConfig base = base_case();
  EXPECT_EQ(base.cell_size_m, wcbsmpm::scaling_cell_m);
  // N0 of `wcbsmpm bench --help`: 60 × 30 particles (2×2 per cell, 0.6 m × 0.3 m).
  EXPECT_EQ(wcbsmpm::count_particles(base), 1800u);
}

class ScaledToTarget : public ::testing::TestWithParam<double> {};

TEST_P(ScaledToTarget, HasTheTargetCountWithinWholeCells) {
  const double target = GetParam();
  const CaseConfig base = base_case();
  const double k = wcbsmpm::scaling_factor(target, wcbsmpm::count_particles(base));
  const CaseConfig scaled = wcbsmpm::scaled_dambreak_case(base, k, steps);
  // Box and block round to whole cells and particle rows per axis: an error of order 1/√N, under 5 % for
  // N ≥ 1e3.
  EXPECT_NEAR(static_cast<double>(wcbsmpm::count_particles(scaled)), target, 0.05 * target);
}

TEST_P(ScaledToTarget, KeepsCellParticlesPerCellAndTimeStep) {
  const CaseConfig base = base_case();
  const double k = wcbsmpm::scaling_factor(GetParam(), wcbsmpm::count_particles(base));
  const CaseConfig scaled = wcbsmpm::scaled_dambreak_case(base, k, steps);
  EXPECT_EQ(scaled.dim, 2);
  EXPECT_EQ(scaled.cell_size_m, base.cell_size_m);
  EXPECT_EQ(*scaled.time_step_s, *base.time_step_s);
  ASSERT_EQ(scaled.blocks.size(), base.blocks.size());
  for (std::size_t b = 0; b < base.blocks.size(); ++b)
    EXPECT_EQ(scaled.blocks[b].particles_per_cell, base.blocks[b].particles_per_cell);
  EXPECT_DOUBLE_EQ(scaled.end_time_s, static_cast<double>(steps) * *base.time_step_s);
  // One factor for box, water and gate: the same dam break, only larger or smaller.
  EXPECT_DOUBLE_EQ(scaled.domain_size_m[0] / base.domain_size_m[0], k);
  EXPECT_DOUBLE_EQ(scaled.domain_size_m[1] / base.domain_size_m[1], k);
  EXPECT_DOUBLE_EQ(scaled.blocks[0].max_m[0] / base.blocks[0].max_m[0], k);
  EXPECT_DOUBLE_EQ(scaled.blocks[0].max_m[1] / base.blocks[0].max_m[1], k);
  EXPECT_DOUBLE_EQ(scaled.gate_x_m / base.gate_x_m, k);
}

TEST_P(ScaledToTarget, LiesInsideItsBox) {
  const CaseConfig base = base_case();
  const double k = wcbsmpm::scaling_factor(GetParam(), wcbsmpm::count_particles(base));
  const CaseConfig scaled = wcbsmpm::scaled_dambreak_case(base, k, steps);
  EXPECT_TRUE(scaled.gauges.empty());
  EXPECT_TRUE(scaled.pressure_probes.empty());
  EXPECT_TRUE(scaled.snapshot_times_s.empty());
  ASSERT_TRUE(scaled.has_gate);
  EXPECT_GT(scaled.gate_x_m, 0.0);
  EXPECT_LT(scaled.gate_x_m, scaled.domain_size_m[0]);
  const auto fluid = wcbsmpm::make_fluid(scaled);
  const auto grid = wcbsmpm::make_grid<2>(scaled);
  const auto particles = wcbsmpm::make_particles<2>(scaled, grid, fluid.eos);
  ASSERT_GT(particles.n_particles(), 0u);
  for (const auto& x : particles.x_p)
    for (int a = 0; a < 2; ++a) {
      ASSERT_GT(x[a], 0.0);
      ASSERT_LT(x[a], scaled.domain_size_m[static_cast<std::size_t>(a)]);
    }
  // Behind the gate: the gate holds the water at t = 0 as in the unscaled case.
  for (const auto& x : particles.x_p) ASSERT_LT(x[0], scaled.gate_x_m);
}

TEST_P(ScaledToTarget, LoadsAndValidatesAsACaseFile) {
  const CaseConfig base = base_case();
  const double k = wcbsmpm::scaling_factor(GetParam(), wcbsmpm::count_particles(base));
  const CaseConfig scaled = wcbsmpm::scaled_dambreak_case(base, k, steps);
  std::vector<std::string> set = base_set;
  for (const auto& s : wcbsmpm::scaled_case_overrides(scaled)) set.push_back(s);
  CaseConfig loaded;
  ASSERT_NO_THROW(loaded = wcbsmpm::load_case(case_2d, set));
  // The overrides describe the struct exactly (shortest round-trip numbers).
  EXPECT_EQ(loaded.domain_size_m, scaled.domain_size_m);
  ASSERT_EQ(loaded.blocks.size(), scaled.blocks.size());
  for (std::size_t b = 0; b < scaled.blocks.size(); ++b) {
    EXPECT_EQ(loaded.blocks[b].min_m, scaled.blocks[b].min_m);
    EXPECT_EQ(loaded.blocks[b].max_m, scaled.blocks[b].max_m);
  }
  EXPECT_EQ(loaded.gate_x_m, scaled.gate_x_m);
  EXPECT_EQ(loaded.gate_speed_m_per_s, scaled.gate_speed_m_per_s);
  EXPECT_EQ(loaded.reference_height_m, scaled.reference_height_m);
  EXPECT_EQ(loaded.end_time_s, scaled.end_time_s);
  EXPECT_TRUE(loaded.gauges.empty());
  EXPECT_EQ(wcbsmpm::count_particles(loaded), wcbsmpm::count_particles(scaled));
}

std::string level_name(const ::testing::TestParamInfo<double>& level) {
  return "N" + std::to_string(static_cast<long>(level.param));
}

// The default levels of --scaling-particles.
INSTANTIATE_TEST_SUITE_P(DefaultLevels, ScaledToTarget, ::testing::Values(1e3, 1e4, 1e5, 1e6), level_name);

TEST(ScalingCase, ScaleOneIsTheCaseItself) {
  const CaseConfig base = base_case();
  const CaseConfig same = wcbsmpm::scaled_dambreak_case(base, 1.0, steps);
  EXPECT_EQ(same.domain_size_m, base.domain_size_m);
  EXPECT_EQ(same.blocks[0].min_m, base.blocks[0].min_m);
  EXPECT_EQ(same.blocks[0].max_m, base.blocks[0].max_m);
  EXPECT_EQ(same.gate_x_m, base.gate_x_m);
  EXPECT_EQ(wcbsmpm::count_particles(same), wcbsmpm::count_particles(base));
}

wcbsmpm::CostRow row(int threads, double ms, std::uint64_t checksum) {
  wcbsmpm::CostRow r;
  r.dim = 3;
  r.order = 2;
  r.cell_m = 0.01;
  r.n_particles = 38640;
  r.threads = threads;
  r.ms_per_step = ms;
  r.paper_ms = wcbsmpm::paper_table_1_ms(2, 0.01);
  r.state_checksum = checksum;
  return r;
}

TEST(BenchCsv, KeepsTheColumnsUsersReadInTheirOrder) {
  const std::string csv =
      wcbsmpm::cost_table_csv({row(1, 4.0, 7), row(2, 2.0, 7)}, {"abc", "2 cores", "", "", "", ""});
  const std::string columns =
      "dim,order,cell,n_particles,n_dofs,threads,steps,ms_per_step,ms_per_step_mean,ms_first_window,"
      "ms_last_window,ns_per_particle_step,rss_start_mib,rss_end_mib,paper_ms,speedup,state_checksum,"
      "wait_fraction_max,wait_fraction_mean,grid_update_fraction,status,failed_at_s,failure,independent_speedup,"
      "ms_per_step_low,ms_per_step_high\n";
  EXPECT_NE(csv.find("\n" + columns), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n3,2,0.01,38640,0,1,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n3,2,0.01,38640,0,2,"), std::string::npos) << csv;
}

// The windows' interval of the median (bench.csv's ms_per_step_low and _high): the order statistics the binomial
// argument gives, and coverage measured on samples of a known median.
TEST(MedianInterval, IsTheOrderStatisticsOfTheBinomialBound) {
  std::vector<double> nineteen;
  for (int i = 19; i >= 1; --i) nineteen.push_back(i);  // unsorted on purpose
  EXPECT_EQ(wcbsmpm::median_interval(nineteen), std::make_pair(5.0, 15.0));  // 2 P(B ≤ 4) = 1.9 %, 2 P(B ≤ 5) = 6.4 %
  EXPECT_EQ(wcbsmpm::median_interval({3, 1, 2, 5, 4}), std::make_pair(1.0, 5.0));  // 5 values: no k reaches 95 %
  EXPECT_EQ(wcbsmpm::median_interval({7, 1, 2, 8, 4, 6, 3, 9, 5}), std::make_pair(2.0, 8.0));  // 2 P(B = 0) = 0.4 %
  EXPECT_EQ(wcbsmpm::median_interval({2.5}), std::make_pair(2.5, 2.5));
  EXPECT_TRUE(std::isnan(wcbsmpm::median_interval({}).first));
}

TEST(MedianInterval, CoversTheMedianOfTheDistributionAtLeast95PercentOfTheTime) {
  // 4000 samples of 19 uniform values on [0, 1) (median 0.5): the expected coverage is 98.1 %. The bound: 95 %
  // less 3 standard errors of a 95 % rate over 4000 trials (0.34 %), 94.0 %; k = 6, one order statistic too far
  // in, covers 93.6 % and would fail it on most seeds, k = 5 fails it with probability below 1e-12.
  std::mt19937_64 random(20261225);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  int covered = 0;
  const int trials = 4000;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> sample(19);
    for (double& x : sample) x = uniform(random);
    const auto [low, high] = wcbsmpm::median_interval(sample);
    covered += low <= 0.5 && 0.5 <= high;
  }
  EXPECT_GE(static_cast<double>(covered) / trials, 0.940);
}

/// The first CPU of `all` alone.
cpu_set_t first_cpu_of(const cpu_set_t& all) {
  int cpu = 0;
  while (!CPU_ISSET(cpu, &all)) ++cpu;
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(cpu, &one);
  return one;
}

/// The '#' lines say how fast a cache line went from core to core before and after the study (what the split
/// rows depend on and the independent runs do not: docs/performance_threads.md).
TEST(BenchCsv, GivesTheCoreToCoreTimeBeforeAndAfterTheStudy) {
  const std::string csv = wcbsmpm::cost_table_csv(
      {row(1, 4.0, 7)}, {"abc", "2 cores", "", "", "61.0 ns (CPUs 0 and 1)", "190.5 ns (CPUs 0 and 1)"});
  EXPECT_NE(csv.find("\n# a cache line from core to core (one way) before: 61.0 ns (CPUs 0 and 1); after: 190.5 ns "
                     "(CPUs 0 and 1)\n"),
            std::string::npos)
      << csv;
}

/// With two CPUs the line's trip is measured: finite and positive (no bound on its size: on a loaded machine a
/// trip waits for the other thread to be scheduled). A thread confined to one CPU cannot pin two threads to two:
/// NaN, and the '#' line says so, rather than a number that times the scheduler.
TEST(CoreToCore, IsMeasuredBetweenTwoCpusAndNotOnOne) {
  cpu_set_t all;
  ASSERT_EQ(sched_getaffinity(0, sizeof(all), &all), 0);
  if (CPU_COUNT(&all) >= 2) {
    const double ns = wcbsmpm::core_to_core_ns(200, 3);
    EXPECT_TRUE(std::isfinite(ns));
    EXPECT_GT(ns, 0.0);
    EXPECT_EQ(wcbsmpm::core_to_core_description().find("not measured"), std::string::npos);
  }
  double on_one = 0.0;
  std::string description;
  std::thread confined([&] {
    const cpu_set_t one = first_cpu_of(all);
    if (sched_setaffinity(0, sizeof(one), &one) != 0) return;  // this thread only; its children inherit it
    on_one = wcbsmpm::core_to_core_ns(200, 3);
    description = wcbsmpm::core_to_core_description();
  });
  confined.join();
  EXPECT_TRUE(std::isnan(on_one));
  EXPECT_EQ(description.rfind("not measured", 0), 0u) << description;
}

TEST(BenchTable, ShowsTheSpeedUpOverOneThreadOnlyWithSeveralThreadCounts) {
  EXPECT_EQ(wcbsmpm::cost_table_text({row(1, 4.0, 7)}).find("speed-up vs 1 thread"), std::string::npos);
  const std::string table = wcbsmpm::cost_table_text({row(1, 4.0, 7), row(2, 2.5, 7), row(2, 2.0, 8)});
  EXPECT_NE(table.find("speed-up vs 1 thread"), std::string::npos) << table;
  EXPECT_NE(table.find("1.60x"), std::string::npos) << table;
  EXPECT_NE(table.find("bit-identical"), std::string::npos) << table;
  EXPECT_NE(table.find("DIFFERENT"), std::string::npos) << table;
  EXPECT_NE(table.find("indep."), std::string::npos) << table;
}

/// The 2D q = 2 dam break at Δ = 0.04 m on 1, 2 and 3 threads for 66 steps (a warm-up of 6, then 60 timed) in
/// windows of 7 (9 windows, the last short).
wcbsmpm::CostBenchmarkOptions short_study_on_three_thread_counts() {
  wcbsmpm::CostBenchmarkOptions o;
  o.case_2d = case_2d;
  o.case_3d = std::string(WCBSMPM_CASES_DIR) + "/dambreak_lobovsky_h300_3d.toml";
  o.dims = {2};
  o.orders = {2};
  o.cells_m = {0.04};
  o.threads = {1, 2, 3};
  o.window_steps = 7;
  o.end_time_s = 66 * *wcbsmpm::load_case(case_2d, {"domain.cell=0.04"}).time_step_s;
  return o;
}

/// Table 1 times the thread counts of a configuration in turn, window by window, each on its own
/// state. Run for 60 steps in windows of 7 (9 windows, the last short): every count must have taken
/// every step, and the states must end bit for bit equal, and equal to the state of a 1-thread run
/// alone. A window that stepped one state twice, or skipped one, fails it.
TEST(BenchTable1, ThreadCountsTimedInTurnEachStepTheirOwnStateThroughTheSameSteps) {
  wcbsmpm::CostBenchmarkOptions o = short_study_on_three_thread_counts();
  const auto rows = wcbsmpm::run_cost_benchmark(o, [](const std::string&) {});
  ASSERT_EQ(rows.size(), 3u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE(rows[i].threads);
    EXPECT_EQ(rows[i].threads, o.threads[i]);
    EXPECT_EQ(rows[i].steps, 60);
    EXPECT_EQ(rows[i].n_particles, rows[0].n_particles);
    EXPECT_EQ(rows[i].state_checksum, rows[0].state_checksum);
    EXPECT_GT(rows[i].ms_per_step, 0.0);
  }
  // One configuration alone on one thread ends in the same state as its interleaved run.
  o.threads = {1};
  EXPECT_EQ(wcbsmpm::run_cost_benchmark(o, [](const std::string&) {}).front().state_checksum, rows[0].state_checksum);
}

/// bench_waits.csv itemises bench.csv's wait fractions: each thread's waits per sync point of the step must add up
/// to its total (a wait counted in the total and at no sync point, or at two, fails it), every barrier of the step
/// must have been timed on every thread (two clock reads around a barrier that all threads pass 60 times differ),
/// and the file has one row per thread and sync point of each configuration of more than one thread, in the
/// order a step passes them.
TEST(BenchWaits, ItemiseEachThreadsWaitBySyncPointAddingUpToItsTotal) {
  const wcbsmpm::CostBenchmarkOptions o = short_study_on_three_thread_counts();
  const auto rows = wcbsmpm::run_cost_benchmark(o, [](const std::string&) {});
  ASSERT_EQ(rows.size(), 3u);
  using wcbsmpm::SyncPoint;
  for (const auto& r : rows) {
    SCOPED_TRACE(r.threads);
    ASSERT_EQ(r.wait_fraction_at.size(), static_cast<std::size_t>(r.threads));
    if (r.threads < 2) continue;
    double largest = 0.0, sum = 0.0;
    for (const auto& at : r.wait_fraction_at) {
      double thread_total = 0.0;
      for (const double f : at) {
        EXPECT_GE(f, 0.0);
        thread_total += f;
      }
      for (const SyncPoint barrier : {SyncPoint::binning, SyncPoint::ordering, SyncPoint::p2g_barrier,
                                      SyncPoint::grid_update_barrier, SyncPoint::g2p_remap_barrier,
                                      SyncPoint::remapped_velocity_barrier})
        EXPECT_GT(at[static_cast<std::size_t>(barrier)], 0.0) << wcbsmpm::sync_point_names[static_cast<std::size_t>(barrier)];
      largest = std::max(largest, thread_total);
      sum += thread_total;
    }
    // Sums of 10 doubles against the same waits summed in another order: equal to rounding.
    EXPECT_NEAR(largest, r.wait_fraction_max, 1e-12 * r.wait_fraction_max + 1e-15);
    EXPECT_NEAR(sum / r.threads, r.wait_fraction_mean, 1e-12 * r.wait_fraction_mean + 1e-15);
  }
  const std::string csv = wcbsmpm::cost_waits_csv(rows, {"abc", "2 cores", "", "", "", ""});
  const std::string columns = "dim,order,cell,threads,thread,sync_point,wait_fraction,us_per_step\n";
  const auto data = csv.find(columns);
  ASSERT_NE(data, std::string::npos) << csv;
  std::istringstream lines(csv.substr(data + columns.size()));
  std::vector<std::string> data_rows;
  for (std::string line; std::getline(lines, line);) data_rows.push_back(line);
  ASSERT_EQ(data_rows.size(), (2u + 3u) * wcbsmpm::n_sync_points) << csv;  // the 2- and 3-thread rows' threads
  for (std::size_t k = 0; k < wcbsmpm::n_sync_points; ++k)  // the 2-thread row's thread 0, in step order
    EXPECT_EQ(data_rows[k].rfind(std::string("2,2,0.04,2,0,") + wcbsmpm::sync_point_names[k] + ",", 0), 0u)
        << data_rows[k];
  EXPECT_EQ(data_rows.back().rfind("2,2,0.04,3,2,region_end,", 0), 0u) << data_rows.back();
  EXPECT_EQ(csv.find("\n2,2,0.04,1,"), std::string::npos) << csv;
}

/// bench_threads.csv: each thread's share of the particle loops and where its step went. On 1, 2 and 3 threads
/// the shares of a configuration add up to 1 (every particle in one slab and one block), a thread's busy, grid and
/// waiting fractions to no more than 1 (disjoint intervals of the step), its waits to its row of bench_waits.csv,
/// its busy time per particle is positive where it had particles, and the file has one row per thread of each
/// configuration, the 1-thread one included (the baseline of the others' ns per particle).
TEST(BenchThreads, ShareTheParticlesAmongTheThreadsAndAccountForTheirTime) {
  const auto rows = wcbsmpm::run_cost_benchmark(short_study_on_three_thread_counts(), [](const std::string&) {});
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& r : rows) {
    SCOPED_TRACE(r.threads);
    ASSERT_EQ(r.thread_loads.size(), static_cast<std::size_t>(r.threads));
    double slab = 0.0, block = 0.0;
    for (std::size_t t = 0; t < r.thread_loads.size(); ++t) {
      const auto& l = r.thread_loads[t];
      slab += l.slab_share;
      block += l.block_share;
      EXPECT_LE(l.slab_busy_fraction + l.block_busy_fraction + l.grid_fraction + l.wait_fraction, 1.0);
      double waits = 0.0;
      for (const double f : r.wait_fraction_at[t]) waits += f;
      EXPECT_NEAR(l.wait_fraction, waits, 1e-12 * waits + 1e-15);  // the same waits, summed in another order
      if (l.slab_share > 0.0) {
        EXPECT_GT(l.slab_ns_per_particle, 0.0);
      }
      if (l.block_share > 0.0) {
        EXPECT_GT(l.block_ns_per_particle, 0.0);
      }
    }
    EXPECT_NEAR(slab, 1.0, 1e-12);  // shares of exact particle counts: 1 to rounding
    EXPECT_NEAR(block, 1.0, 1e-12);
  }
  const std::string csv = wcbsmpm::cost_threads_csv(rows, {"abc", "2 cores", "", "", "", ""});
  const std::string columns =
      "dim,order,cell,threads,thread,slab_share,block_share,slab_busy_fraction,block_busy_fraction,grid_fraction,"
      "wait_fraction,slab_ns_per_particle,block_ns_per_particle\n";
  const auto data = csv.find(columns);
  ASSERT_NE(data, std::string::npos) << csv;
  std::istringstream lines(csv.substr(data + columns.size()));
  std::vector<std::string> data_rows;
  for (std::string line; std::getline(lines, line);) data_rows.push_back(line);
  ASSERT_EQ(data_rows.size(), 1u + 2u + 3u) << csv;  // the 1-, 2- and 3-thread rows' threads
  EXPECT_EQ(data_rows.front().rfind("2,2,0.04,1,0,1.00000,1.00000,", 0), 0u) << data_rows.front();
  EXPECT_EQ(data_rows[1].rfind("2,2,0.04,2,0,", 0), 0u) << data_rows[1];
  EXPECT_EQ(data_rows.back().rfind("2,2,0.04,3,2,", 0), 0u) << data_rows.back();
}

/// The independent runs' arithmetic (independent_runs.hpp): the runs' rates add up, in units of the 1-thread row's step.
/// Two runs each as fast as one thread alone give 2; one of them at half that speed 1.5; a run that took no
/// time (it never ran) adds nothing.
TEST(BenchIndependentRuns, AddsTheRunsRatesInStepsOfTheOneThreadRow) {
  const double step_s = 2e-4;  // the 1-thread row: 0.2 ms a step
  EXPECT_DOUBLE_EQ(wcbsmpm::combined_speedup(step_s, {{50, 0.01}, {50, 0.01}}), 2.0);
  EXPECT_DOUBLE_EQ(wcbsmpm::combined_speedup(step_s, {{50, 0.01}, {25, 0.01}}), 1.5);
  EXPECT_DOUBLE_EQ(wcbsmpm::combined_speedup(step_s, {{50, 0.01}, {0, 0.0}}), 1.0);
}

/// The 2D q = 2 dam break at Δ = 0.04 m, 1 and 2 threads, 126 steps (a warm-up of 12, then 114 timed in windows
/// of 19: 6 rounds).
wcbsmpm::CostBenchmarkOptions short_study_for_independent_runs() {
  wcbsmpm::CostBenchmarkOptions o = short_study_on_three_thread_counts();
  o.threads = {1, 2};
  o.window_steps = 19;
  o.end_time_s = 126 * *wcbsmpm::load_case(case_2d, {"domain.cell=0.04"}).time_step_s;
  return o;
}

/// Two independent runs that share one CPU do together what one thread does alone: the process is confined to
/// one CPU (its threads started after inherit it), so the 2-thread row's independent_speedup must be 1. The bound: each run
/// takes its last step after the window's time is up, up to 1/19 more; the rest is what one CPU shared with
/// other processes scatters a window of about 0.5 ms by (the median of 6 rounds is taken), within ±30 %. A
/// speed-up that timed each run from its own start instead of the common release reads 2 here (a run the
/// scheduler starts after the other's window has a window of its own), one in the wrong units orders of
/// magnitude off.
TEST(BenchIndependentRuns, TwoRunsSharingOneCpuReachWhatOneThreadDoes) {
  cpu_set_t all;
  ASSERT_EQ(sched_getaffinity(0, sizeof(all), &all), 0);
  const cpu_set_t one = first_cpu_of(all);
  ASSERT_EQ(sched_setaffinity(0, sizeof(one), &one), 0);
  const auto rows = wcbsmpm::run_cost_benchmark(short_study_for_independent_runs(), [](const std::string&) {});
  sched_setaffinity(0, sizeof(all), &all);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].independent_speedup, 1.0);
  EXPECT_GT(rows[1].independent_speedup, 0.7);
  EXPECT_LT(rows[1].independent_speedup, 1.3 + 1.0 / 19);
  EXPECT_EQ(rows[1].state_checksum, rows[0].state_checksum);  // the independent runs leave the rows' states alone
}

/// The independent runs are timed only against a 1-thread row, for another count, and only when asked: with --no-independent-runs
/// (independent_runs off), without a 1-thread count or with no other it is NaN, and bench.csv leaves the field empty; the
/// 1-thread row's is 1 when they ran.
TEST(BenchIndependentRuns, OnlyAgainstAOneThreadRowAndOnlyWhenAsked) {
  wcbsmpm::CostBenchmarkOptions o = short_study_for_independent_runs();
  o.end_time_s /= 3;  // 2 rounds
  const auto measured = wcbsmpm::run_cost_benchmark(o, [](const std::string&) {});
  ASSERT_EQ(measured.size(), 2u);
  EXPECT_EQ(measured[0].independent_speedup, 1.0);
  EXPECT_TRUE(std::isfinite(measured[1].independent_speedup));
  EXPECT_GT(measured[1].independent_speedup, 0.0);
  const std::string csv = wcbsmpm::cost_table_csv(measured, {"abc", "2 cores", "", "", "", ""});
  EXPECT_NE(csv.find(",ok,,,1.0000,"), std::string::npos) << csv;
  o.independent_runs = false;
  for (const auto& r : wcbsmpm::run_cost_benchmark(o, [](const std::string&) {})) EXPECT_TRUE(std::isnan(r.independent_speedup));
  o.independent_runs = true;
  o.threads = {2};
  const auto alone = wcbsmpm::run_cost_benchmark(o, [](const std::string&) {});
  ASSERT_EQ(alone.size(), 1u);
  EXPECT_TRUE(std::isnan(alone[0].independent_speedup));
  EXPECT_NE(wcbsmpm::cost_table_csv(alone, {"abc", "2 cores", "", "", "", ""}).find(",ok,,,,"), std::string::npos);
  o.threads = {1};
  EXPECT_TRUE(std::isnan(wcbsmpm::run_cost_benchmark(o, [](const std::string&) {}).at(0).independent_speedup));
}

/// A configuration whose run fails keeps its row, marked, and the study goes on: the dam break at
/// Δ = 0.04 m with Δt = 2e-3 s, 5 times the CFL limit (forced), fails within its first steps, at
/// q = 1 and then at q = 2: the study must return the rows of both, each stopped before its end. A
/// bench that threw at the first failure (as it did: a 30-minute study lost all its rows to its last
/// one), or that kept stepping a failed state, fails it. At the case's own Δt every row is ok.
TEST(BenchTable1, AFailedRunKeepsItsRowAndTheStudyGoesOn) {
  std::ifstream in(case_2d);
  std::stringstream text;
  text << in.rdbuf();
  const std::string toml = text.str(), dt_line = "dt = 1.0e-5";
  ASSERT_NE(toml.find(dt_line), std::string::npos);
  const auto dir = std::filesystem::temp_directory_path() / "wcbsmpm_bench_failure_test";
  std::filesystem::create_directories(dir);
  const auto write_case = [&](const std::string& name, const std::string& dt) {
    std::string t = toml;
    t.replace(t.find(dt_line), dt_line.size(), dt);
    std::ofstream(dir / name) << t;
    return (dir / name).string();
  };
  wcbsmpm::CostBenchmarkOptions o;
  o.case_2d = write_case("unstable.toml", "dt = 2.0e-3\nforce = true");
  o.dims = {2};
  o.orders = {1, 2};
  o.cells_m = {0.04};
  o.threads = {1, 2};
  o.window_steps = 5;
  o.end_time_s = 1.0;  // 500 steps at 2e-3 s, 450 after the warm-up of 50: far past the blow-up
  const auto failed = wcbsmpm::run_cost_benchmark(o, [](const std::string&) {});
  ASSERT_EQ(failed.size(), 4u);
  const std::string csv = wcbsmpm::cost_table_csv(failed, {"abc", "2 cores", "", "", "", ""});
  for (const auto& r : failed) {
    SCOPED_TRACE(testing::Message() << "q = " << r.order << ", " << r.threads << " threads");
    EXPECT_FALSE(r.failure.empty());
    EXPECT_GT(r.failed_at_s, 0.0);
    EXPECT_LT(r.failed_at_s, o.end_time_s);
    EXPECT_LT(r.steps, 450);
    EXPECT_NE(csv.find(",failed," + std::to_string(r.failed_at_s).substr(0, 4)), std::string::npos) << csv;
    EXPECT_NE(csv.find("," + r.failure + ","), std::string::npos) << csv;
  }
  EXPECT_NE(wcbsmpm::cost_table_text(failed).find("FAILED at t = "), std::string::npos);

  o.case_2d = write_case("stable.toml", dt_line);
  o.orders = {1};
  o.end_time_s = 60e-5;  // 60 steps: 6 of warm-up, 54 timed
  const auto ok = wcbsmpm::run_cost_benchmark(o, [](const std::string&) {});
  ASSERT_EQ(ok.size(), 2u);
  for (const auto& r : ok) {
    EXPECT_TRUE(r.failure.empty()) << r.failure;
    EXPECT_EQ(r.steps, 54);
  }
  EXPECT_NE(wcbsmpm::cost_table_csv(ok, {"abc", "2 cores", "", "", "", ""}).find(",ok,,,"), std::string::npos);
  std::filesystem::remove_all(dir);
}

/// Runs a test body in another working directory and goes back, also when an assertion returns early.
class WorkingDirectory {
 public:
  explicit WorkingDirectory(const std::filesystem::path& dir) : previous_(std::filesystem::current_path()) {
    std::filesystem::current_path(dir);
  }
  ~WorkingDirectory() { std::filesystem::current_path(previous_); }
  WorkingDirectory(const WorkingDirectory&) = delete;
  WorkingDirectory& operator=(const WorkingDirectory&) = delete;

 private:
  std::filesystem::path previous_;
};

std::filesystem::path fresh_directory(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// `wcbsmpm bench` once stopped with "cannot open the case file" outside the project root: its cases were
/// paths relative to the working directory. In the project root it reads verification/cases as before; in
/// any other folder the source tree's; --cases names the folder outright (even one without the cases).
TEST(BenchCases, FoundFromTheProjectRootFromElsewhereAndFromTheCasesOption) {
  namespace fs = std::filesystem;
  EXPECT_TRUE(fs::equivalent(wcbsmpm::source_cases_dir(), WCBSMPM_CASES_DIR));
  const fs::path elsewhere = fresh_directory("wcbsmpm_bench_cases_elsewhere");
  const fs::path root = fresh_directory("wcbsmpm_bench_cases_root");
  fs::create_directories(root / "verification/cases");
  std::ofstream(root / "verification/cases" / wcbsmpm::bench_case_2d_name) << "dim = 2\n";
  for (const char* name : {wcbsmpm::bench_case_2d_name, wcbsmpm::bench_case_3d_name}) {
    SCOPED_TRACE(name);
    {
      const WorkingDirectory in(elsewhere);
      const std::string found = wcbsmpm::bench_case_path(name);
      EXPECT_EQ(found, (fs::path(wcbsmpm::source_cases_dir()) / name).string());
      EXPECT_TRUE(fs::is_regular_file(found));
      EXPECT_EQ(wcbsmpm::bench_case_path(name, "mine"), (fs::path("mine") / name).string());
    }
    const WorkingDirectory in(root);
    const bool in_root = std::string(name) == wcbsmpm::bench_case_2d_name;  // only the 2D case is there
    EXPECT_EQ(wcbsmpm::bench_case_path(name), in_root ? (fs::path("verification/cases") / name).string()
                                                      : (fs::path(wcbsmpm::source_cases_dir()) / name).string());
  }
  fs::remove_all(elsewhere);
  fs::remove_all(root);
}

/// The verb itself, from a folder that is not the project root, at the smallest settings (2D, q = 1,
/// Δ = 0.04 m, 60 steps): exit 0 and an ok row in DIR/bench.csv; pointed by --cases at a folder without
/// the cases, it is bad input (exit 1) naming the file it could not open.
TEST(BenchCases, TheBenchVerbRunsOutsideTheProjectRoot) {
  const auto dir = fresh_directory("wcbsmpm_bench_cli_elsewhere");
  const auto bench = [&](const std::string& options) {
    const std::string command = "cd '" + dir.string() + "' && '" + WCBSMPM_CLI +
                                "' bench --dims 2 --orders 1 --cells 0.04 --end 6e-4 --window 10 --out out " + options +
                                " > log.txt 2>&1";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  const auto read = [](const std::filesystem::path& file) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  };
  ASSERT_EQ(bench(""), 0) << read(dir / "log.txt");
  const std::string csv = read(dir / "out/bench.csv");
  EXPECT_NE(csv.find("\n2,1,0.04,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",ok,,,,"), std::string::npos) << csv;  // one thread count: no independent runs
  std::filesystem::create_directories(dir / "empty");
  EXPECT_EQ(bench("--cases empty"), 1);
  EXPECT_NE(read(dir / "log.txt").find("empty/dambreak_lobovsky_h300.toml: cannot open the case file"),
            std::string::npos)
      << read(dir / "log.txt");
  std::filesystem::remove_all(dir);
}

/// Table 1's 3D rows set the slab to one cell at every Δ; at Δ = 0.01 m the shipped 3D case's wall pressure sensors
/// (faces on its 0.02 m slab) would not fit, and the bench stopped as bad input before timing anything (the main
/// job's bench, 2026-12-18). The bench drops the sensors: the 3D row at Δ = 0.01 m runs (q = 1, 20 steps).
TEST(BenchCases, TheThreeDimensionalRowRunsOnASlabThinnerThanTheSensors) {
  const auto dir = fresh_directory("wcbsmpm_bench_cli_3d_d001");
  const std::string command = "cd '" + dir.string() + "' && '" + WCBSMPM_CLI +
                              "' bench --dims 3 --orders 1 --cells 0.01 --end 2e-4 --window 5 --out '" +
                              dir.string() + "' > '" + (dir / "log.txt").string() + "' 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream log(dir / "log.txt");
  std::stringstream text;
  text << log.rdbuf();
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << text.str();
  std::ifstream csv(dir / "bench.csv");
  std::stringstream rows;
  rows << csv.rdbuf();
  EXPECT_NE(rows.str().find("\n3,1,0.01,"), std::string::npos) << rows.str();
  std::filesystem::remove_all(dir);
}

}  // namespace
