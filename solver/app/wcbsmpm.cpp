// The wcbsmpm command line: run a case, time the solver (bench/'s harness), list the case keys. No physics here.
#include "wcbsmpm/case_config.hpp"
#include "wcbsmpm/checkpoint.hpp"
#include "wcbsmpm/core_to_core.hpp"
#include "wcbsmpm/cost_benchmark.hpp"
#include "wcbsmpm/output.hpp"
#include "wcbsmpm/log.hpp"
#include "wcbsmpm/runner.hpp"
#include "wcbsmpm/version.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <csignal>
#include <type_traits>
#include <utility>
#include <vector>
#include <filesystem>
#include <cstdio>
#include <iostream>

namespace {

// Exit statuses (documented in --help).
constexpr int exit_bad_input = 1;
constexpr int exit_run_failed = 2;
constexpr int exit_interrupted = 3;

void on_signal(int) { wcbsmpm::request_stop(); }

std::string keys_reference(bool markdown) {
  std::string text;
  if (markdown) {
    text += "| key | type | unit | default | allowed | meaning |\n|---|---|---|---|---|---|\n";
    for (const auto& k : wcbsmpm::case_keys())
      text += fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", k.path, k.type, k.unit, k.fallback, k.range, k.meaning);
  } else {
    for (const auto& k : wcbsmpm::case_keys())
      text += fmt::format("{}\n    {} [{}], default {}, allowed {}\n    {}\n", k.path, k.type, k.unit, k.fallback, k.range, k.meaning);
  }
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{fmt::format(
      "wcbsmpm {} ({}): reference solver of the weakly compressible B-spline material point method (WC-BSMPM)\n"
      "for free-surface flow, as published for dam-break flow (Appl. Math. Mech. 44, 2023).\n\n"
      "Exit status: 0 success; {} bad input (one line on stderr names file, key, value, expectation);\n"
      "{} the run went non-finite, left the box or left the density bounds (outputs so far kept,\n"
      "manifest.json status \"failed\"); {} interrupted by SIGINT/SIGTERM or stopped by --stop-at-step\n"
      "(status \"interrupted\", checkpoint.bin written).",
      WCBSMPM_VERSION, WCBSMPM_GIT_HASH, exit_bad_input, exit_run_failed, exit_interrupted)};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(WCBSMPM_VERSION) + " " + WCBSMPM_GIT_HASH);

  std::string case_path, out_dir;
  std::vector<std::string> overrides;
  int threads = 1;
  bool quiet = false;
  CLI::App* run = app.add_subcommand("run",
                                     "Run one case file.\n"
                                     "Writes into DIR: probes.csv (t, T_star, L_star, H_<gauge>, Htop_<gauge>, Hvol_<gauge>,\n"
                                     "L_star_depth, mass, kinetic_energy, max_speed, rho_min, rho_max, front_x, dt, P_<sensor>;\n"
                                     "its '#' lines give units and measurement rules), pressure.csv with pressure sensors,\n"
                                     "snapshots/*.vtu with particles.pvd (velocity, speed,\n"
                                     "pressure, density per particle) and manifest.json (build, resolved case, grid, timing);\n"
                                     "a completed dam break in the Lobovsky tank also gets run.json, the run format\n"
                                     "dambreak-run/1 that wcbsmpm-validate reads for any solver (docs/run_format.md).\n"
                                     "While running, probes.csv is probes.csv.part; a failed run leaves probes.partial.csv.\n"
                                     "Example: wcbsmpm run verification/cases/dambreak_lobovsky_h300.toml --out out \\\n"
                                     "           --set basis.order=3 --set domain.cell=0.01");
  std::string restart;
  run->add_option("CASE", case_path, "case file (TOML); see 'wcbsmpm keys' for every key");
  run->add_option("--restart", restart,
                  "continue an interrupted run from its checkpoint.bin (no CASE, no --set: the checkpoint holds the\n"
                  "resolved case); the continued probes.csv is bit-identical to an uninterrupted run's");
  run->add_option("--out", out_dir, "output folder (created if needed; existing results in it are replaced)")->required();
  run->add_option("--set", overrides,
                  "override a case value, PATH=VALUE, repeatable. PATH: dotted TOML keys, [i] for array-of-table\n"
                  "entries; VALUE: a TOML value (strings quoted). E.g. --set basis.order=3 --set 'block[0].max=[0.6,0.3]'")
      ->take_all();
  run->add_option("--threads", threads, "OpenMP threads (results are bit-identical for any count)")->check(CLI::Range(1, 1024));
  run->add_flag("--quiet", quiet, "no progress line");
  long long stop_at_step = 0;
  run->add_option("--stop-at-step", stop_at_step,
                  "stop after step N (counted from t = 0) as SIGINT does: the outputs due, checkpoint.bin, exit\n"
                  "status 3; continue with --restart (e.g. to split a run under a batch queue's time limit).\n"
                  "A run that ends before step N completes as usual")
      ->check(CLI::PositiveNumber);

  wcbsmpm::CostBenchmarkOptions bench_options;
  std::string bench_out = "bench";
  bool bench_scaling = false, bench_table1 = false;
  CLI::App* bench = app.add_subcommand(
      "bench",
      "Time the solver on the dam break: wall clock, median over windows of steps after a warm-up\n"
      "(50 steps, fewer for very short runs). Two studies:\n"
      "* Table 1 (the paper's; run unless --scaling is given without --table1): ms per step for each\n"
      "  dimension, cell size, order and thread count, --end seconds of flow each. The thread counts of\n"
      "  a configuration each run their own state, with their timing windows in turn (window k on every\n"
      "  count, then window k+1), so the rows compared are timed over the same seconds of the machine.\n"
      "  3D is one cell thick with 2x2x2 particles per cell (the paper's set-up), 2D has 2x2. Writes\n"
      "  DIR/bench.csv: '#' lines (git hash, cores and CPU model, load average before and after,\n"
      "  OMP_WAIT_POLICY and GOMP_SPINCOUNT, and before and after the one-way time of a cache line\n"
      "  between the first two CPUs, which the split rows depend on: on a VM it can change by 3x within\n"
      "  the hour), then one row per (dim, order, cell, threads):\n"
      "  dim,order,cell,n_particles,n_dofs,threads,steps\n"
      "  (timed),ms_per_step (median of the windows),ms_per_step_mean,ms_first_window,ms_last_window,\n"
      "  ns_per_particle_step,rss_start_mib,rss_end_mib (the process's, with every thread count's\n"
      "  state),paper_ms (Table 1: 3D, serial Fortran),speedup (paper_ms / ms_per_step),state_checksum\n"
      "  (FNV-1a of the final particle state: the same on every thread count when the results are\n"
      "  bit-identical),wait_fraction_max,wait_fraction_mean (time a thread waited at the step's\n"
      "  barriers and strip flags and for the region's start and end, over the steps' wall time in the\n"
      "  timed windows: the largest over the threads and their mean; 0 on 1 thread),\n"
      "  grid_update_fraction (the grid loops' share of the step: the clear before the binning and the\n"
      "  two grid updates, mean over the threads, the updates' closing barriers' waits excluded: those\n"
      "  are in the wait fractions),\n"
      "  status (ok or failed),failed_at_s,failure (the step check that failed),\n"
      "  independent_speedup (see below),ms_per_step_low,ms_per_step_high (the windows' order statistics\n"
      "  that cover the median of their distribution with probability >= 95 %: the timing's scatter, with\n"
      "  which the report judges a ratio of two rows near a bound). A run\n"
      "  that fails stops there and keeps its row, timed over the windows before the failure; the\n"
      "  other configurations still run, and the command exits with 2 after writing them all. Also\n"
      "  writes DIR/bench_waits.csv: for each row of more than one thread, each thread's wait at each\n"
      "  sync point of the step (region_start, binning, ordering, p2g_flags, p2g_barrier,\n"
      "  grid_update_barrier, g2p_remap_flags, g2p_remap_barrier, remapped_velocity_barrier,\n"
      "  region_end): dim,order,cell,threads,thread,sync_point,wait_fraction,us_per_step; and\n"
      "  DIR/bench_threads.csv: for every row (a 1-thread row: each loop's cost alone, the baseline of\n"
      "  the others), each thread's share of the particle loops and where its step went:\n"
      "  dim,order,cell,threads,thread,slab_share,block_share (its particles in the scatters' slab and\n"
      "  in the per-particle loops' block, over all threads'),slab_busy_fraction,\n"
      "  block_busy_fraction,grid_fraction,wait_fraction (over the steps' wall time),\n"
      "  slab_ns_per_particle,block_ns_per_particle (busy time per particle and step: equal values\n"
      "  with unequal shares mean a split the balance could not make finer). Prints the table; with\n"
      "  several --threads also each row's speed-up over the 1-thread row (ratio of the medians), its\n"
      "  independent runs' (indep., below) and whether its result is bit-identical to it.\n"
      "  Independent runs: with a 1-thread count and another count T, each round of windows ends with T\n"
      "  independent 1-thread runs of the configuration (states of their own, each on a thread of its\n"
      "  own), stepping at once for as long as that round's 1-thread window took. independent_speedup is\n"
      "  their steps a second together times the 1-thread row's time a step (median over the rounds):\n"
      "  what the machine gave T threads of this work at that time, nothing shared and nothing to wait\n"
      "  for, so the speed-up a split of one run can come to (on a shared VM it moves with the load\n"
      "  and with how fast its vCPUs run together). 1 on 1 thread; empty without a 1-thread count,\n"
      "  without another, or with --no-independent-runs, which saves that window (about 40 % of a 1,2\n"
      "  study's time).\n"
      "* Scaling (--scaling): the 2D case at cell 0.02 m with the box, the water block and the gate x\n"
      "  scaled by k = sqrt(N / 1800) (1800: the particles of the unscaled case; cell, particles per cell\n"
      "  and dt kept, gauges dropped), for each N of --scaling-particles, each order and each thread\n"
      "  count: --scaling-steps timed steps in 10 windows. Writes DIR/scaling.csv ('#' lines as\n"
      "  bench.csv, then scale,order,n_particles,n_dofs,threads,steps,ms_per_step,ns_per_particle_step,\n"
      "  rss_start_mib,rss_end_mib,rss_peak_mib (VmHWM of the configuration),bytes_per_particle\n"
      "  ((rss_end - RSS before the state was built) / n_particles)). Prints the table and, per order and\n"
      "  thread count, the ratio max/min of ns_per_particle_step over the levels.\n"
      "Run times measured on a 2-core AMD EPYC, nothing else running: the default Table 1 study\n"
      "(18 configurations of 20,000 steps, 1 thread) 7 min; --end 1.4 (to T* = 8) about 7 times that;\n"
      "the example below about 4 min (2 min with --no-independent-runs); --scaling --orders 2 50 s; the\n"
      "default --scaling (3 orders) 3 min, nearly all of it in the 1e6 level. Every further thread count\n"
      "adds its own run of each configuration.\n"
      "Other processes on the machine slow the timings: run it alone.\n"
      "The cases are the shipped dam breaks, read from verification/cases under the working directory\n"
      "when it has one, else from the source tree the binary was built from (--cases to point elsewhere).\n"
      "Example: wcbsmpm bench --out b --dims 2,3 --orders 1,2,3 --cells 0.01 --threads 1,2 --end 0.1");
  bench->add_option("--out", bench_out, "output folder for bench.csv, bench_waits.csv, bench_threads.csv and scaling.csv")->capture_default_str();
  bench->add_option("--end", bench_options.end_time_s, "Table 1: simulated time per configuration (s)")
      ->capture_default_str();
  bench->add_option("--dims", bench_options.dims, "Table 1: dimensions")
      ->delimiter(',')
      ->capture_default_str();
  bench->add_option("--orders", bench_options.orders, "B-spline orders (both studies)")
      ->delimiter(',')
      ->capture_default_str();
  bench->add_option("--cells", bench_options.cells_m, "Table 1: cell sizes (m)")
      ->delimiter(',')
      ->capture_default_str();
  bench->add_option("--threads", bench_options.threads,
                    "OpenMP thread counts, e.g. 1,2: each configuration is timed once per count (both\n"
                    "studies)")
      ->delimiter(',')
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  bench->add_option("--window", bench_options.window_steps, "Table 1: steps per timing window")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  bool no_independent_runs = false;
  bench->add_flag("--no-independent-runs", no_independent_runs,
                  "Table 1: skip the independent runs that measure what each thread count could reach (independent_speedup)");
  std::string bench_cases_dir;
  bench->add_option("--cases", bench_cases_dir,
                    fmt::format("folder of the shipped cases {} and\n"
                                "{}; default: verification/cases under the working directory if it\n"
                                "exists (the project root), else the source tree's {}",
                                wcbsmpm::bench_case_2d_name, wcbsmpm::bench_case_3d_name, wcbsmpm::source_cases_dir()));
  bench->add_option("--case-2d", bench_options.case_2d, "2D case (both studies), used as given")
      ->default_str(fmt::format("{} in the --cases folder", wcbsmpm::bench_case_2d_name));
  bench->add_option("--case-3d", bench_options.case_3d, "3D case (Table 1), used as given")
      ->default_str(fmt::format("{} in the --cases folder", wcbsmpm::bench_case_3d_name));
  bench->add_flag("--scaling", bench_scaling,
                  "run the scaling study (cost and memory per particle as the 2D box grows); the Table 1\n"
                  "study is then skipped unless --table1 is given too");
  bench->add_flag("--table1", bench_table1, "with --scaling: run the Table 1 study as well");
  bench->add_option("--scaling-particles", bench_options.scaling_particles,
                    "scaling: target particle counts (the box is scaled to the nearest whole cells)")
      ->delimiter(',')
      ->check(CLI::Range(1.0, 5.0e7))
      ->capture_default_str();
  bench->add_option("--scaling-steps", bench_options.scaling_steps, "scaling: timed steps per level")
      ->check(CLI::Range(10LL, 100000000LL))
      ->capture_default_str();

  bool markdown = false;
  CLI::App* keys = app.add_subcommand("keys", "List every case-file key: type, unit, default, allowed values, meaning.");
  keys->add_flag("--markdown", markdown, "as a Markdown table");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line, like every other bad input.
    std::fprintf(stderr, "error: %s (see 'wcbsmpm --help')\n", e.what());
    return exit_bad_input;
  }

  if (*keys) {
    std::fputs(keys_reference(markdown).c_str(), stdout);
    return 0;
  }

  if (*bench) {
    bench_options.independent_runs = !no_independent_runs;
    try {
      if (bench_options.case_2d.empty())
        bench_options.case_2d = wcbsmpm::bench_case_path(wcbsmpm::bench_case_2d_name, bench_cases_dir);
      if (bench_options.case_3d.empty())
        bench_options.case_3d = wcbsmpm::bench_case_path(wcbsmpm::bench_case_3d_name, bench_cases_dir);
      const auto log_info = [](const std::string& m) { wcbsmpm::log::info(m); };
      const std::filesystem::path out(bench_out);
      // One study: its rows, timed between two load readings, written to DIR/csv_name and to the files of
      // `more` (name, its CSV), and printed.
      using CostFile = std::pair<const char*, decltype(&wcbsmpm::cost_waits_csv)>;
      const auto run_study = [&](const char* csv_name, auto study, auto csv, auto text,
                                 const std::vector<CostFile>& more) {
        wcbsmpm::BenchConditions conditions{WCBSMPM_GIT_HASH, wcbsmpm::machine_description(),
                                            wcbsmpm::load_average(), "", wcbsmpm::core_to_core_description(), ""};
        const auto rows = study(bench_options, log_info);
        conditions.load_after = wcbsmpm::load_average();
        conditions.core_to_core_after = wcbsmpm::core_to_core_description();
        std::filesystem::create_directories(out);
        wcbsmpm::write_file_atomically(out / csv_name, csv(rows, conditions));
        if constexpr (std::is_same_v<std::decay_t<decltype(rows)>, std::vector<wcbsmpm::CostRow>>)
          for (const auto& [name, more_csv] : more) wcbsmpm::write_file_atomically(out / name, more_csv(rows, conditions));
        std::fputs(text(rows).c_str(), stdout);
        return rows;
      };
      int failed = 0;
      if (!bench_scaling || bench_table1)
        for (const auto& r : run_study("bench.csv", wcbsmpm::run_cost_benchmark, wcbsmpm::cost_table_csv,
                                       wcbsmpm::cost_table_text,
                                       {{"bench_waits.csv", wcbsmpm::cost_waits_csv},
                                        {"bench_threads.csv", wcbsmpm::cost_threads_csv}}))
          if (!r.failure.empty()) {
            ++failed;
            std::fprintf(stderr, "error: bench: %dD q = %d Δ = %g m on %d thread(s) failed at t = %g s: %s\n", r.dim,
                         r.order, r.cell_m, r.threads, r.failed_at_s, r.failure.c_str());
          }
      if (bench_scaling)
        run_study("scaling.csv", wcbsmpm::run_scaling_benchmark, wcbsmpm::scaling_table_csv, wcbsmpm::scaling_table_text,
                  {});
      // The other rows are written and printed; a failed configuration still fails the command.
      return failed > 0 ? exit_run_failed : 0;
    } catch (const wcbsmpm::CaseError& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return exit_bad_input;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return exit_run_failed;
    }
  }

  std::string command_line;
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);
  try {
    if (restart.empty() == case_path.empty())
      throw wcbsmpm::CaseError("give either a CASE file or --restart CHECKPOINT (see 'wcbsmpm run --help')");
    if (!restart.empty() && !overrides.empty())
      throw wcbsmpm::CaseError("--set cannot change a restarted run: the checkpoint holds its case");
    wcbsmpm::CaseConfig config;
    if (restart.empty()) {
      config = wcbsmpm::load_case(case_path, overrides);
    } else {
      wcbsmpm::RunProgress progress;
      try {
        progress = wcbsmpm::read_checkpoint_progress(restart);
      } catch (const std::runtime_error& e) {
        throw wcbsmpm::CaseError(e.what());
      }
      config = wcbsmpm::parse_case(progress.case_toml, progress.case_source);
    }
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    const auto summary = wcbsmpm::run_case(config, {out_dir, threads, quiet, command_line, restart, stop_at_step});
    wcbsmpm::log::info(fmt::format("done: {} steps to t = {:.6g} s, {} particles, {:.4f} ms/step, {:.1f} s wall; outputs in {}",
                                   summary.n_steps, summary.end_time_s, summary.n_particles, summary.ms_per_step,
                                   summary.wall_time_s, out_dir));
    return 0;
  } catch (const wcbsmpm::CaseError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return exit_bad_input;
  } catch (const wcbsmpm::RunFailure& e) {
    wcbsmpm::log::end_progress();
    std::fprintf(stderr, "error: %s\n", e.what());
    return e.interrupted() ? exit_interrupted : exit_run_failed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return exit_run_failed;
  }
}
