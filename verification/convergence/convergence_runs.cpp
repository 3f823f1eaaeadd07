// convergence_runs: the refinement studies of issue 5 (CTest fixtures); writes ConvergenceStudy tables for the checks.
#include "convergence_study.hpp"
#include "hydrostatic_pressure.hpp"
#include "lagrangian_1d.hpp"
#include "standing_wave.hpp"

#include "wcbsmpm/case_config.hpp"

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>

namespace {

namespace fs = std::filesystem;
using namespace wcbsmpm::verification;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The measurement times as fractions of the period T and their file tags.
struct Moment {
  double fraction;
  const char* tag;
};

struct Options {
  std::string case_file;
  fs::path out;
  int order = 2;
  int ppc = 2;
  int cells_across = 4;
  std::string placement = "uniform";
  std::vector<int> levels;
  std::vector<double> fractions;  // of T
  std::vector<std::string> tags;
  int threads = 1;
  double amplitude = 1.0e-5;
  double cfl = 0.1;
  int check_level = 0;      // rerun this level at cfl/2 (0: none)
  int fit_levels = 3;       // levels in the least-squares order written to the tables
  int coarsest = 0;         // run only this many of the coarsest levels (0: all; the main job's reduced study)
  int reference_cells = 0;  // 0: the linear exact solution; else the Lagrangian1D reference with this many cells
  bool verbose = false;
};

// Particle errors of every level at every moment, written as one
// ConvergenceStudy per (quantity, moment) and a raw levels.csv.
int standing_wave(const Options& o) {
  const auto base = wcbsmpm::load_case(o.case_file);
  const double L = base.domain_size_m[0];
  const LinearStandingWave wave{L, o.amplitude, base.rho0_kg_per_m3, base.sound_speed_m_per_s};
  const WaveScales scales{o.amplitude, o.amplitude / wave.angular_frequency(),
                          base.rho0_kg_per_m3 * base.sound_speed_m_per_s * o.amplitude};
  std::vector<double> times;
  for (const double f : o.fractions) times.push_back(f * wave.period());

  // Reference profiles of one sample: the linear solution, or the nonlinear
  // Lagrangian1D solution advanced to t − Δt/2 (velocity) and t.
  auto reference = [&](const ParticleSample& s) -> WaveProfiles {
    if (o.reference_cells == 0) return linear_profiles(wave, s);
    auto u0 = [&](double X) { return o.amplitude * std::sin(M_PI * X / L); };
    auto early = std::make_shared<Lagrangian1D>(L, base.rho0_kg_per_m3, base.sound_speed_m_per_s, base.gamma,
                                                o.reference_cells, u0);
    early->advance_to(s.t - 0.5 * s.dt);
    auto late = std::make_shared<Lagrangian1D>(*early);
    late->advance_to(s.t);
    return {[early](double X) { return early->velocity(X); }, [late](double X) { return late->displacement(X); },
            [late](double X) { return late->pressure(X); }};
  };

  std::vector<std::array<ConvergenceStudy, 3>> studies;
  const char* quantity[3] = {"velocity", "displacement", "pressure"};
  for (const auto& tag : o.tags)
    studies.push_back({ConvergenceStudy(std::string("velocity_") + tag),
                       ConvergenceStudy(std::string("displacement_") + tag),
                       ConvergenceStudy(std::string("pressure_") + tag)});
  fs::create_directories(o.out);
  std::ofstream levels(o.out / "levels.csv");
  levels << fmt::format(
      "# standing wave {}: q = {}, ppc = {}, placement {}, {} cells across, A = {} m/s, CFL = {}, reference {}\n",
      o.case_file, o.order, o.ppc, o.placement, o.cells_across, o.amplitude, o.cfl,
      o.reference_cells ? fmt::format("Lagrangian1D M = {}", o.reference_cells) : "linear exact");
  levels << "# errors: mass-weighted L2 over particles; velocity/A at t - dt/2, displacement/(A/omega), pressure/(rho0 "
            "c A)\n";
  levels << "N,h,dt,cfl,n_particles,wall_s";
  for (const auto& tag : o.tags) levels << fmt::format(",velocity_{0},displacement_{0},pressure_{0}", tag);
  levels << "\n";

  auto run_level = [&](int N, double cfl, bool record) {
    StandingWaveLevel level;
    level.order = o.order;
    level.n_cells = N;
    level.particles_per_cell = o.ppc;
    level.cells_across = o.cells_across;
    level.placement = o.placement;
    level.amplitude_m_per_s = o.amplitude;
    level.cfl = cfl;
    const auto t0 = std::chrono::steady_clock::now();
    const auto samples = run_standing_wave(o.case_file, level, times, o.threads);
    const double wall = seconds_since(t0);
    levels << fmt::format("{},{:.17g},{:.17g},{},{},{:.3f}", N, L / N, samples.front().dt, cfl,
                          samples.front().X.size(), wall);
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const WaveErrors e = wave_errors(samples[k], reference(samples[k]), scales);
      levels << fmt::format(",{:.9e},{:.9e},{:.9e}", e.velocity, e.displacement, e.pressure);
      if (record) {
        studies[k][0].add(L / N, e.velocity);
        studies[k][1].add(L / N, e.displacement);
        studies[k][2].add(L / N, e.pressure);
      }
      if (o.verbose)
        std::cerr << fmt::format("q={} ppc={} N={} cfl={} {}: v {:.3e} d {:.3e} p {:.3e} ({:.1f} s)\n", o.order, o.ppc,
                                 N, cfl, o.tags[k], e.velocity, e.displacement, e.pressure, wall);
    }
    levels << "\n";
  };
  for (const int N : o.levels) run_level(N, o.cfl, true);
  if (o.check_level > 0) run_level(o.check_level, 0.5 * o.cfl, false);

  for (std::size_t k = 0; k < studies.size(); ++k)
    for (int q = 0; q < 3; ++q)
      studies[k][static_cast<std::size_t>(q)].write_csv(
          o.out / (studies[k][static_cast<std::size_t>(q)].name() + ".csv"),
          {fmt::format("standing wave, {} at t = {} T; q = {}, ppc = {}, A = {} m/s, CFL = {}", quantity[q],
                       o.fractions[k], o.order, o.ppc, o.amplitude, o.cfl),
           "h = L/N (m); error: mass-weighted L2 over particles, normalised"},
          std::min<std::size_t>(static_cast<std::size_t>(o.fit_levels), o.levels.size()));
  return 0;
}

int hydrostatic(const Options& o, const std::vector<double>& cells, double end_time, const std::string& start) {
  fs::create_directories(o.out);
  ConvergenceStudy at_end("pressure_end"), over_time("pressure_max"), speed("max_speed");
  std::ofstream levels(o.out / "levels.csv");
  levels << fmt::format("# hydrostatic column {}: q = {}, ppc = {}, placement {}, {} start, end {} s\n", o.case_file,
                        o.order, o.ppc, o.placement, start, end_time);
  levels << "# error: mass-weighted L2 over particles of P_p - P_exact(y_p), / (rho0 g h); max_speed m/s at the end\n";
  levels << "cell,n_particles,wall_s,pressure_end,pressure_max,max_speed\n";
  for (const double cell : cells) {
    HydrostaticLevel level;
    level.order = o.order;
    level.particles_per_cell = o.ppc;
    level.placement = o.placement;
    level.cell_m = cell;
    level.end_time_s = end_time;
    level.start = start == "tait" ? HydrostaticStart::tait : HydrostaticStart::case_file;
    const auto t0 = std::chrono::steady_clock::now();
    const HydrostaticResult r = run_hydrostatic(o.case_file, level, o.threads);
    const double wall = seconds_since(t0);
    at_end.add(cell, r.error);
    over_time.add(cell, r.error_time_max);
    speed.add(cell, r.max_speed);
    levels << fmt::format("{:.17g},{},{:.3f},{:.9e},{:.9e},{:.9e}\n", cell, r.n_particles, wall, r.error,
                          r.error_time_max, r.max_speed);
    if (o.verbose)
      std::cerr << fmt::format(
          "hydrostatic q={} cell={}: error {:.3e} (max over time {:.3e}), max speed {:.3e} ({:.1f} s)\n", o.order, cell,
          r.error, r.error_time_max, r.max_speed, wall);
  }
  const std::string what =
      fmt::format("hydrostatic column, q = {}, ppc = {}, placement {}, {} start, dt of the case, to {} s", o.order,
                  o.ppc, o.placement, start, end_time);
  const std::size_t fit = std::min<std::size_t>(static_cast<std::size_t>(o.fit_levels), cells.size());
  const char* norm =
      "error: mass-weighted L2 over particles of P_p - P_exact(y_p), / (rho0 g h), exact = Tait column of the mass";
  at_end.write_csv(o.out / "pressure_end.csv", {what, "h = cell (m); pressure error at the end time", norm}, fit);
  over_time.write_csv(o.out / "pressure_max.csv",
                      {what, "h = cell (m); largest pressure error over ~100 samples of the run", norm}, fit);
  speed.write_csv(o.out / "max_speed.csv", {what, "h = cell (m); error = largest particle speed at the end (m/s)"},
                  fit);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Refinement studies of issue 5 for the convergence checks (ConvergenceStudy tables in --out)."};
  app.require_subcommand(1);
  Options o;
  std::vector<double> cells = {0.04, 0.02, 0.01, 0.005};
  double end_time = 0.05;
  for (CLI::App* sub : {app.add_subcommand("wave", "acoustic standing wave: errors at fractions of the period T"),
                        app.add_subcommand("hydrostatic", "hydrostatic column: pressure error at the end time")}) {
    sub->add_option("--case", o.case_file, "case file")->required();
    sub->add_option("--out", o.out, "output directory")->required();
    sub->add_option("--order", o.order, "B-spline order q");
    sub->add_option("--ppc", o.ppc, "particles per cell per axis");
    sub->add_option("--threads", o.threads, "OpenMP threads");
    sub->add_option("--fit-levels", o.fit_levels, "levels in the least-squares order of the tables");
    sub->add_option("--coarsest", o.coarsest,
                    "run only this many of the coarsest levels (0: all), e.g. 3 drops the finest of four")
        ->check(CLI::NonNegativeNumber);
    sub->add_option("--placement", o.placement, "block[0].placement: uniform (the paper) or gauss (the q = 3 fix)");
    sub->add_flag("--verbose", o.verbose, "print each level's errors on stderr");
  }
  CLI::App* wave = app.get_subcommand("wave");
  wave->add_option("--levels", o.levels, "N = L/Δ of each level")->required()->delimiter(',');
  wave->add_option("--times", o.fractions, "measurement times as fractions of T")->required()->delimiter(',');
  wave->add_option("--tags", o.tags, "file tag of each time")->required()->delimiter(',');
  wave->add_option("--amplitude", o.amplitude, "A (m/s)");
  double displacement_amplitude = 0.0;
  wave->add_option("--displacement-amplitude", displacement_amplitude, "A/ω (m), sets A instead of --amplitude");
  wave->add_option("--cfl", o.cfl, "CFL number of the fixed step");
  wave->add_option("--cells-across", o.cells_across, "cells across the wave (W = cells·Δ)");
  wave->add_option("--check-level", o.check_level, "also run this N at CFL/2 (levels.csv only)");
  wave->add_option("--reference-cells", o.reference_cells,
                   "0: linear exact solution; M: Lagrangian1D reference with M cells");
  CLI::App* hydro = app.get_subcommand("hydrostatic");
  hydro->add_option("--cells", cells, "cell sizes (m)")->delimiter(',');
  hydro->add_option("--end", end_time, "end time (s)");
  std::string start = "tait";
  hydro->add_option("--start", start, "tait: exact Tait column; case: the case file's linear hydrostatic start")
      ->check(CLI::IsMember({"tait", "case"}));
  CLI11_PARSE(app, argc, argv);
  // The coarsest levels: the smallest N of the wave, the largest Δ of the column (the lists keep their order).
  if (o.coarsest > 0) {
    auto keep = [&](auto& list, auto coarser) {
      auto sorted = list;
      std::sort(sorted.begin(), sorted.end(), coarser);
      if (sorted.size() <= static_cast<std::size_t>(o.coarsest)) return;
      const auto finest_kept = sorted[static_cast<std::size_t>(o.coarsest) - 1];
      std::erase_if(list, [&](const auto& v) { return coarser(finest_kept, v); });
    };
    keep(o.levels, std::less<int>());
    keep(cells, std::greater<double>());
  }
  try {
    if (wave->parsed()) {
      if (o.tags.size() != o.fractions.size()) throw std::invalid_argument("--tags and --times differ in length");
      if (displacement_amplitude > 0.0) {
        const auto base = wcbsmpm::load_case(o.case_file);
        o.amplitude = displacement_amplitude * base.sound_speed_m_per_s * M_PI / base.domain_size_m[0];  // A = ω ξ
      }
      return standing_wave(o);
    }
    return hydrostatic(o, cells, end_time, start);
  } catch (const std::exception& e) {
    std::cerr << "convergence_runs: " << e.what() << "\n";
    return 1;
  }
}
