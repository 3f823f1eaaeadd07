// The wcbsmpm command line: run a case, list the case keys. No physics here.
#include "wcbsmpm/case_config.hpp"
#include "wcbsmpm/checkpoint.hpp"
#include "wcbsmpm/cost_benchmark.hpp"
#include "wcbsmpm/output.hpp"
#include "wcbsmpm/log.hpp"
#include "wcbsmpm/runner.hpp"
#include "wcbsmpm/version.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <csignal>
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
      "manifest.json status \"failed\"); {} interrupted by SIGINT/SIGTERM (status \"interrupted\").",
      WCBSMPM_VERSION, WCBSMPM_GIT_HASH, exit_bad_input, exit_run_failed, exit_interrupted)};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(WCBSMPM_VERSION) + " " + WCBSMPM_GIT_HASH);

  std::string case_path, out_dir;
  std::vector<std::string> overrides;
  int threads = 1;
  bool quiet = false;
  CLI::App* run = app.add_subcommand("run",
                                     "Run one case file.\n"
                                     "Writes into DIR: probes.csv (t, T_star, L_star, H_<gauge>, mass, kinetic_energy, max_speed,\n"
                                     "rho_min, rho_max, front_x, dt), snapshots/*.vtu with particles.pvd (velocity, speed,\n"
                                     "pressure, density per particle) and manifest.json (build, resolved case, grid, timing).\n"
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

  wcbsmpm::CostBenchmarkOptions bench_options;
  std::string bench_out = "bench";
  CLI::App* bench = app.add_subcommand(
      "bench",
      "Reproduce the paper's Table 1: ms per step of the dam break for each order, cell size and dimension\n"
      "(3D one cell thick with 2x2x2 particles per cell, as the paper; 2D with 2x2). Times windows of steps after\n"
      "a warm-up and reports the median; writes DIR/bench.csv and prints the table with the paper's numbers.\n"
      "The default 0.2 s of flow (20,000 steps, to T* = 1.1) covers collapse and run-out; --end 1.4 times the\n"
      "whole run to T* = 8 (the 3D 0.01 m cases then take several minutes each).");
  bench->add_option("--out", bench_out, "output folder for bench.csv")->capture_default_str();
  bench->add_option("--end", bench_options.end_time_s, "simulated time per configuration (s)")->capture_default_str();
  bench->add_option("--dims", bench_options.dims, "dimensions")->delimiter(',')->capture_default_str();
  bench->add_option("--orders", bench_options.orders, "B-spline orders")->delimiter(',')->capture_default_str();
  bench->add_option("--cells", bench_options.cells_m, "cell sizes (m)")->delimiter(',')->capture_default_str();
  bench->add_option("--threads", bench_options.threads, "OpenMP threads")->check(CLI::Range(1, 1024))->capture_default_str();
  bench->add_option("--window", bench_options.window_steps, "steps per timing window")->check(CLI::Range(1, 1000000))->capture_default_str();
  bench->add_option("--case-2d", bench_options.case_2d, "2D case")->default_str("verification/cases/dambreak_lobovsky_h300.toml");
  bench->add_option("--case-3d", bench_options.case_3d, "3D case")->default_str("verification/cases/dambreak_lobovsky_h300_3d.toml");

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
    try {
      if (bench_options.case_2d.empty()) bench_options.case_2d = "verification/cases/dambreak_lobovsky_h300.toml";
      if (bench_options.case_3d.empty()) bench_options.case_3d = "verification/cases/dambreak_lobovsky_h300_3d.toml";
      const auto rows = wcbsmpm::run_cost_benchmark(bench_options, [](const std::string& m) { wcbsmpm::log::info(m); });
      std::filesystem::create_directories(bench_out);
      wcbsmpm::write_file_atomically(std::filesystem::path(bench_out) / "bench.csv", wcbsmpm::cost_table_csv(rows, WCBSMPM_GIT_HASH));
      std::string table = fmt::format("{:>3} {:>5} {:>6} {:>9} {:>7} {:>10} {:>10} {:>8}\n", "dim", "order", "cell", "particles",
                                      "threads", "ms/step", "paper ms", "speedup");
      for (const auto& r : rows)
        table += fmt::format("{:>3} {:>5} {:>6} {:>9} {:>7} {:>10.4f} {:>10} {:>8}\n", r.dim, r.order, r.cell_m, r.n_particles,
                             r.threads, r.ms_per_step, r.paper_ms > 0 ? fmt::format("{:.3f}", r.paper_ms) : "-",
                             r.paper_ms > 0 ? fmt::format("{:.1f}x", r.paper_ms / r.ms_per_step) : "-");
      std::fputs(table.c_str(), stdout);
      return 0;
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
    const auto summary = wcbsmpm::run_case(config, {out_dir, threads, quiet, command_line, restart});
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
