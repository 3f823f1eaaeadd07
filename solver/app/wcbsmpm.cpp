// The wcbsmpm command line: run a case, list the case keys. No physics here.
#include "wcbsmpm/case_config.hpp"
#include "wcbsmpm/checkpoint.hpp"
#include "wcbsmpm/log.hpp"
#include "wcbsmpm/runner.hpp"
#include "wcbsmpm/version.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <csignal>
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
