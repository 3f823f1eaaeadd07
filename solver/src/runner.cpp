// run_case(): the time loop around the Stepper — probes, snapshots, manifest, progress, failures.
#include "wcbsmpm/runner.hpp"

#include "wcbsmpm/checkpoint.hpp"
#include "wcbsmpm/log.hpp"
#include "wcbsmpm/output.hpp"
#include "wcbsmpm/run_description.hpp"
#include "wcbsmpm/pressure_recorder.hpp"
#include "wcbsmpm/probes.hpp"
#include "wcbsmpm/setup.hpp"
#include "wcbsmpm/stepper.hpp"
#include "wcbsmpm/version.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#ifdef _OPENMP
#include <omp.h>
#endif

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <ctime>

namespace wcbsmpm {
namespace {

std::atomic<bool> stop_requested{false};

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return text;
}

// Everything run_case() writes into the manifest, filled in as the run goes.
nlohmann::json manifest_base(const CaseConfig& config, const RunOptions& options) {
  nlohmann::json m;
  m["solver"] = {{"name", "wcbsmpm"}, {"version", WCBSMPM_VERSION}, {"git_hash", WCBSMPM_GIT_HASH}};
  m["build"] = {{"compiler", WCBSMPM_COMPILER}, {"build_type", WCBSMPM_BUILD_TYPE}, {"flags", WCBSMPM_CXX_FLAGS},
                {"openmp", WCBSMPM_OPENMP != 0}};
  m["command_line"] = options.command_line;
  m["case_file"] = config.source;
  m["case"] = nlohmann::json::parse(config.resolved_json);
  m["threads"] = options.threads;
  m["started_utc"] = utc_now();
  return m;
}

// The output folder, before the first file of the run: the results of an earlier run in it are removed (a
// restart keeps its snapshots and checkpoint). Nothing is created before the case is valid.
void prepare_output_folder(const std::filesystem::path& out, bool restarting) {
  namespace fs = std::filesystem;
  fs::create_directories(out / "snapshots");
  for (const char* stale : {"probes.csv", "probes.partial.csv", "pressure.csv", "pressure.partial.csv", "particles.pvd",
                            "manifest.json", "run.json"})
    fs::remove(out / stale);
  if (restarting) return;
  // A new run: the snapshots of an earlier run in this folder would mix with this one's.
  fs::remove(out / "checkpoint.bin");
  for (const auto& entry : fs::directory_iterator(out / "snapshots")) {
    const std::string name = entry.path().filename().string();
    const std::string ext = entry.path().extension().string();
    if ((name.rfind("particles_", 0) == 0 || name == "failure.vtu") && (ext == ".vtu" || ext == ".csv")) fs::remove(entry.path());
  }
}

// The columns of probes.csv and the '#' lines of probes.csv and pressure.csv.
struct ProbeLayout {
  std::vector<std::string> columns;
  std::vector<std::string> sensor_names;  // the pressure probes, in case order
  std::vector<std::string> probe_comments;
  std::vector<std::string> pressure_comments;
};

template <int Dim>
ProbeLayout probe_layout(const CaseConfig& config, double cell_x_m) {
  const double g = std::abs(config.gravity_m_per_s2[1]);
  const double h0 = config.reference_height_m;
  ProbeLayout layout;
  std::vector<std::string>& columns = layout.columns;
  columns = {"t", "T_star", "L_star"};
  for (const auto& gauge : config.gauges) columns.push_back("H_" + gauge.name);
  for (const auto& gauge : config.gauges) columns.push_back("Htop_" + gauge.name);
  for (const auto& gauge : config.gauges) columns.push_back("Hvol_" + gauge.name);
  columns.emplace_back("L_star_depth");
  for (const char* c : {"mass", "kinetic_energy", "max_speed", "rho_min", "rho_max", "front_x", "dt"}) columns.emplace_back(c);
  if constexpr (Dim == 3) columns.insert(columns.end(), {"max_abs_vz", "max_abs_dz"});
  for (const auto& probe : config.pressure_probes) layout.sensor_names.push_back(probe.name);
  for (const auto& name : layout.sensor_names) columns.push_back("P_" + name);
  layout.probe_comments = {"wcbsmpm probes: case " + config.source + ", git " + WCBSMPM_GIT_HASH,
                    fmt::format("units: t s; T_star = t*sqrt(g/h0), L_star = front_x/h0, H_<gauge> = h/h0 (Htop_<gauge> without spray exclusion) with h0 = {} m, g = {} m/s^2", h0, g),
                    std::string("units: mass kg (per metre of depth in 2D), kinetic_energy J, max_speed m/s, rho kg/m^3, front_x m, dt s") +
                        (Dim == 3 ? "; max_abs_vz m/s and max_abs_dz m: largest |v_z| and |z - z0| of the particles (a one-cell slab of a 2D flow keeps them at round-off)" : ""),
                    fmt::format("front: largest x of the fluid, spray beyond an x-gap > {} cells excluded; gauges: largest y within +-{:.6g} m of the gauge x, "
                                "a particle more than {} cells above the next one below is spray",
                                config.front_gap_cells, 0.5 * cell_x_m, config.gauge_gap_cells),
                    fmt::format("robust rules beside the paper's: the volume depth h_V(x) = particle volume per unit bed area, hat-weighted "
                                "over +-1 cell; Hvol_<gauge> = h_V(gauge x)/h0; L_star_depth = the largest x where h_V reaches {:g} m, /h0",
                                config.front_depth_m)};
  layout.pressure_comments = {layout.probe_comments[0]};
  if (!config.pressure_probes.empty()) {
    const std::string what = "P_<sensor>: mean over the sensing face of the normal traction recovered from the wall's reaction on its "
                             "DOFs during the step (Pa; 0 before the first step; solver/include/wcbsmpm/wall_pressure.hpp)";
    layout.probe_comments.push_back(what);
    layout.pressure_comments.push_back(fmt::format("units: t s; T_star = t*sqrt(g/h0) with h0 = {} m, g = {} m/s^2; {}", h0, g, what));
    layout.pressure_comments.push_back(fmt::format("Pmean_<sensor>: the mean of P_<sensor> over the steps since the previous row; "
                                                   "one row every {} s", config.pressure_interval_s));
  }
  return layout;
}

// When the next probe row and snapshots are due, and the largest CFL number seen: what a checkpoint keeps
// besides the state, so that a restart continues exactly.
struct OutputSchedule {
  long long next_sample = 1;              // the next multiple of output.dt to sample
  long long last_sampled_step = -1;
  std::size_t next_listed_snapshot = 0;   // the next of output.snapshot_times
  long long next_periodic_snapshot = 0;   // the next multiple of output.vtu_dt
  double max_cfl_seen = 0.0;

  static OutputSchedule resumed(const RunProgress& progress) {
    return {progress.next_sample, progress.last_sampled_step, static_cast<std::size_t>(progress.next_listed_snapshot),
            progress.next_periodic_snapshot, progress.max_cfl_seen};
  }

  // Whether t reaches a listed time or the next multiple of vtu_dt (within half a step, so that t = k Δt hits its
  // time exactly once); moves past the times reached.
  bool snapshot_due(const CaseConfig& config, double t, double half_step) {
    bool due = false;
    while (next_listed_snapshot < config.snapshot_times_s.size() &&
           t >= config.snapshot_times_s[next_listed_snapshot] - half_step) {
      due = true;
      ++next_listed_snapshot;
    }
    if (config.snapshot_interval_s > 0.0 && t >= next_periodic_snapshot * config.snapshot_interval_s - half_step) {
      due = true;
      while (t >= next_periodic_snapshot * config.snapshot_interval_s - half_step) ++next_periodic_snapshot;
    }
    return due;
  }
};

// The manifest of a run that starts (status "running"), written at once: a run that dies leaves it.
nlohmann::json start_manifest(const CaseConfig& config, const RunOptions& options, const RunProgress* restarted,
                              const std::vector<double>& spacing, std::size_t n_dofs, std::size_t n_particles) {
  nlohmann::json manifest = manifest_base(config, options);
  manifest["status"] = "running";
  if (restarted) manifest["restarted_from"] = {{"checkpoint", options.restart_from.string()}, {"step", restarted->n_steps}};
  manifest["grid"] = {{"cells", config.n_cells()}, {"spacing_m", spacing},
                      {"nominal_cell_m", config.cell_size_m}, {"dofs", n_dofs}};
  manifest["n_particles"] = n_particles;
  write_file_atomically(options.out_dir / "manifest.json", manifest.dump(2) + "\n");
  return manifest;
}

// The manifest's last write: the snapshot index, the status and why the run stopped (empty when it completed).
void finish_manifest(nlohmann::json& manifest, const std::filesystem::path& out, const SnapshotIndex& index,
                     const std::string& status, const std::string& reason) {
  if (index.size()) index.write(out / "particles.pvd");
  manifest["status"] = status;
  if (!reason.empty()) manifest["failure"] = reason;
  manifest["finished_utc"] = utc_now();
  write_file_atomically(out / "manifest.json", manifest.dump(2) + "\n");
}

// The last write of a completed run's manifest, with its summary.
void complete_manifest(nlohmann::json& manifest, const std::filesystem::path& out, const SnapshotIndex& index,
                       const RunSummary& summary) {
  manifest["n_steps"] = summary.n_steps;
  manifest["end_time_s"] = summary.end_time_s;
  manifest["wall_time_s"] = summary.wall_time_s;
  manifest["ms_per_step"] = summary.ms_per_step;
  manifest["snapshots"] = index.size();
  finish_manifest(manifest, out, index, "completed", "");
  // run.json last: a folder with one is a finished run of the format (docs/run_format.md).
  const nlohmann::json description = run_description(manifest);
  if (!description.is_null()) write_file_atomically(out / "run.json", description.dump(2) + "\n");
}

// An interrupted run: the state after a whole step goes to out/checkpoint.bin (a restart from it continues
// exactly); returns the reason for the manifest.
template <int Dim, int Order>
std::string write_interrupt_checkpoint(const std::filesystem::path& out, const CaseConfig& config,
                                       const Stepper<Dim, Order>& stepper, const OutputSchedule& schedule,
                                       const ProbeFile& probes, const PressureRecorder<Dim>& pressure,
                                       const SnapshotIndex& index) {
  RunProgress now;
  now.case_source = config.source;
  now.case_toml = config.resolved_toml;
  now.dim = Dim;
  now.time = stepper.time();
  now.clock_error = stepper.clock_error();
  now.n_steps = stepper.n_steps();
  now.next_sample = schedule.next_sample;
  now.last_sampled_step = schedule.last_sampled_step;
  now.next_listed_snapshot = static_cast<std::int64_t>(schedule.next_listed_snapshot);
  now.next_periodic_snapshot = schedule.next_periodic_snapshot;
  now.max_cfl_seen = schedule.max_cfl_seen;
  now.probe_rows = probes.content();
  pressure.save(now);
  for (const auto& [t, file] : index.entries()) {
    now.snapshot_times.push_back(t);
    now.snapshot_files.push_back(file);
  }
  const std::string checkpoint = (out / "checkpoint.bin").string();
  write_checkpoint(checkpoint, now, stepper.particles());
  return fmt::format("interrupted at step {}, t = {:.9g} s; checkpoint {} (continue with 'wcbsmpm run --restart {}')",
                     stepper.n_steps(), stepper.time(), checkpoint, checkpoint);
}

// One row of probes.csv (SPEC §6; the columns of probe_layout): t, T*, the front L* and the gauges' H* by each rule,
// the totals, Δt, in 3D the z motion, and the wall sensors' latest means.
template <int Dim>
std::vector<double> probe_row(const Particles<Dim>& state, const CaseConfig& config, const Grid<Dim>& grid, double t,
                              double dt, double time_scale, const std::vector<double>& pressures,
                              std::vector<double>& scratch) {
  const double dx = grid.spacing()[0], h0 = config.reference_height_m;
  const double slab_depth = Dim == 3 ? grid.size()[Dim - 1] : 1.0;  // V_p is an area in 2D
  const double front = surge_front(state, config.front_gap_cells * dx, scratch);
  std::vector<double> row = {t, t * time_scale, front / h0};
  for (const auto& gauge : config.gauges)
    row.push_back(water_level(state, gauge.x_m, 0.5 * dx, config.gauge_gap_cells * dx, scratch) / h0);
  for (const auto& gauge : config.gauges) row.push_back(top_of_band(state, gauge.x_m, 0.5 * dx) / h0);
  for (const auto& gauge : config.gauges) row.push_back(volume_depth(state, gauge.x_m, dx, slab_depth) / h0);
  row.push_back(depth_front(state, grid.size()[0], dx, slab_depth, config.front_depth_m, scratch) / h0);
  const Totals tot = totals(state, scratch);
  for (const double v : {tot.mass, tot.kinetic_energy, tot.max_speed, tot.min_density, tot.max_density, front, dt})
    row.push_back(v);
  if constexpr (Dim == 3) row.insert(row.end(), {tot.max_abs_vz, tot.max_abs_dz});
  row.insert(row.end(), pressures.begin(), pressures.end());
  return row;
}

// The progress line on stderr: step, t, T*, share of the run, mean ms per step so far and the ETA from the simulated
// time this process has advanced (t_resumed: where a restart began) in elapsed_s.
std::string progress_line(long long n_steps, double t, double end_s, double time_scale, double ms_per_step,
                          double elapsed_s, double t_resumed) {
  const double eta = elapsed_s * (end_s - t) / (t - t_resumed);
  return fmt::format("step {} t = {:.4f} s T* = {:.3f} ({:.0f}%) {:.4f} ms/step ETA {:.0f} s", n_steps, t,
                     t * time_scale, 100.0 * t / end_s, ms_per_step, eta);
}

// A failed step: the particle that failed it and the state, in out/snapshots/failure.vtu; returns the reason.
template <int Dim, int Order>
std::string record_failure(const std::filesystem::path& out, const Stepper<Dim, Order>& stepper) {
  const auto& state = stepper.particles();
  const std::size_t p = stepper.failure().particle;
  const auto& x = state.x_p[p];
  const auto& v = state.v_p[p];
  const std::string reason =
      fmt::format("{} at step {}, t = {:.9g} s: particle {} at x = ({}), v = ({}), rho = {:.9g}, p = {:.9g}",
                  stepper.failure().what, stepper.n_steps(), stepper.time(), state.id_p[p],
                  fmt::join(x.data(), x.data() + Dim, ", "), fmt::join(v.data(), v.data() + Dim, ", "),
                  state.rho_p[p], state.pressure_p[p]);
  write_snapshot_vtu(out / "snapshots/failure.vtu", state, stepper.time());
  return reason;
}

template <int Dim, int Order>
RunSummary run(const CaseConfig& config, const RunOptions& options) {
  const WeaklyCompressibleFluid fluid = make_fluid(config);
  Grid<Dim> grid = make_grid<Dim>(config);
  const bool restarting = !options.restart_from.empty();
  RunProgress progress;
  if (restarting) progress = read_checkpoint_progress(options.restart_from);
  Particles<Dim> particles =
      restarting ? read_checkpoint_particles<Dim>(options.restart_from) : make_particles<Dim>(config, grid, fluid.eos);
  if (particles.n_particles() == 0) throw CaseError(config.source + ": the blocks hold no particle");
  const Vec<Dim> spacing = grid.spacing();
  const double h_min = spacing.minCoeff();
  const StepChecks checks{config.min_density_ratio * config.rho0_kg_per_m3, config.max_density_ratio * config.rho0_kg_per_m3};
  Stepper<Dim, Order> stepper(std::move(grid), std::move(particles), fluid, make_vector<Dim>(config.gravity_m_per_s2),
                              make_gate(config), config.relative_mass_threshold, checks, make_wall_contacts(config));
  const auto& state = stepper.particles();
  if (restarting) stepper.restore_clock(progress.time, progress.clock_error, progress.n_steps);
  if (options.stop_at_step > 0 && options.stop_at_step <= stepper.n_steps())
    throw CaseError(fmt::format("--stop-at-step {}: the checkpoint is already at step {}; give a later step",
                                options.stop_at_step, stepper.n_steps()));

  const std::filesystem::path out = options.out_dir;
  prepare_output_folder(out, restarting);
  const double h0 = config.reference_height_m;
  const double time_scale = std::sqrt(std::abs(config.gravity_m_per_s2[1]) / h0);  // T* = t √(g/h0), eq. 18
  nlohmann::json manifest = start_manifest(config, options, restarting ? &progress : nullptr,
                                           std::vector<double>(spacing.data(), spacing.data() + Dim),
                                           stepper.grid().n_dofs(), state.n_particles());

  const ProbeLayout layout = probe_layout<Dim>(config, spacing[0]);
  ProbeFile probes = restarting ? ProbeFile(out, progress.probe_rows, layout.columns.size())
                                : ProbeFile(out, layout.probe_comments, layout.columns);
  PressureRecorder<Dim> pressure(make_pressure_probes<Dim>(config, stepper.grid()), layout.sensor_names,
                                 config.pressure_interval_s, time_scale, out, layout.pressure_comments,
                                 restarting ? &progress : nullptr);
  const Vec<Dim> gravity = make_vector<Dim>(config.gravity_m_per_s2);
  OutputSchedule schedule = restarting ? OutputSchedule::resumed(progress) : OutputSchedule{};
  std::vector<double> scratch;
  double dt = config.time_step_s.value_or(0.0);
  auto sample = [&] {
    probes.row(probe_row(state, config, stepper.grid(), stepper.time(), dt, time_scale, pressure.latest(), scratch));
    schedule.last_sampled_step = stepper.n_steps();
  };

  SnapshotIndex index;
  for (std::size_t i = 0; i < progress.snapshot_files.size(); ++i) index.add(progress.snapshot_times[i], progress.snapshot_files[i]);
  auto snapshot = [&] {
    const std::string name = fmt::format("snapshots/particles_{:09d}.vtu", stepper.n_steps());
    write_snapshot_vtu(out / name, state, stepper.time());
    if (config.snapshot_csv)
      write_snapshot_csv(out / fmt::format("snapshots/particles_{:09d}.csv", stepper.n_steps()), state, stepper.time());
    index.add(stepper.time(), name);
  };

  stop_requested = false;
  using clock = std::chrono::steady_clock;
  const auto wall_start = clock::now();
  auto last_progress = wall_start;
  const double c0 = config.sound_speed_m_per_s;
  if (config.cfl) dt = *config.cfl * h_min / (c0 + max_speed(state));
  if (!restarting) {
    sample();
    if (schedule.snapshot_due(config, stepper.time(), 0.5 * dt)) snapshot();
  }
  const long long first_step = stepper.n_steps();

  // The next step's Δt (the CFL limit at the fastest particle, or the fixed one), or 0 once the end time is reached.
  auto next_dt = [&]() -> double {
    if (stepper.time() >= config.end_time_s - 0.5 * dt) return 0.0;
    const double fastest = (config.cfl || stepper.n_steps() % 100 == 0) ? max_speed(state) : -1.0;
    if (config.cfl) dt = std::min(*config.cfl * h_min / (c0 + fastest), config.end_time_s - stepper.time());
    if (fastest >= 0.0) schedule.max_cfl_seen = std::max(schedule.max_cfl_seen, dt * (c0 + fastest) / h_min);
    return dt;
  };
  // After each step, on one thread while the others wait (Stepper::step_while): the wall pressure; a failure (which
  // ends the run with RunFailure); the samples and snapshots due; an interrupt (RunFailure too); the progress line;
  // then the next Δt. An interrupt is taken after the outputs due at its step, so that the checkpoint holds them: a
  // restart takes its first outputs after its first step, and one due at the checkpoint's step would come late.
  auto after_step = [&]() -> double {
    if (!stepper.failure().failed)
      pressure.after_step(stepper.grid(), gravity, dt, stepper.mass_threshold(), stepper.time());
    auto stop = [&](bool interrupted, const std::string& reason) {
      probes.abandon();
      pressure.abandon();
      manifest["n_steps"] = stepper.n_steps();
      finish_manifest(manifest, out, index, interrupted ? "interrupted" : "failed", reason);
      throw RunFailure(reason, interrupted);
    };
    if (stepper.failure().failed) {
      const std::string reason = record_failure(out, stepper);
      sample();  // the failed state, for inspection
      stop(false, reason);
    }

    if (stepper.time() >= schedule.next_sample * config.output_interval_s - 0.5 * dt) {
      sample();
      while (stepper.time() >= schedule.next_sample * config.output_interval_s - 0.5 * dt) ++schedule.next_sample;
    }
    if (schedule.snapshot_due(config, stepper.time(), 0.5 * dt)) snapshot();

    const bool stop_step_reached = options.stop_at_step > 0 && stepper.n_steps() >= options.stop_at_step;
    if (stop_requested || stop_step_reached) {
      std::string reason = write_interrupt_checkpoint(out, config, stepper, schedule, probes, pressure, index);
      if (!stop_requested) reason = fmt::format("stopped after step {} (--stop-at-step): {}", options.stop_at_step, reason);
      manifest["checkpoint"] = (out / "checkpoint.bin").string();
      stop(true, reason);
    }

    if (!options.quiet && (stepper.n_steps() & 255) == 0) {
      const auto now = clock::now();
      if (now - last_progress > std::chrono::seconds(2)) {
        last_progress = now;
        const double ms = 1e3 * stepper.step_seconds() / static_cast<double>(stepper.n_steps() - first_step);
        log::progress(progress_line(stepper.n_steps(), stepper.time(), config.end_time_s, time_scale, ms,
                                    std::chrono::duration<double>(now - wall_start).count(), progress.time));
      }
    }
    return next_dt();
  };
  if (const double first_dt = next_dt(); first_dt > 0.0) stepper.step_while(first_dt, after_step);
  const double step_seconds = stepper.step_seconds();  // the steps' kernels and sorts, not the outputs between them
  if (schedule.last_sampled_step != stepper.n_steps()) sample();  // the final state
  probes.complete();
  pressure.complete();
  log::end_progress();

  RunSummary summary;
  summary.n_steps = stepper.n_steps();
  summary.end_time_s = stepper.time();
  summary.ms_per_step = 1e3 * step_seconds / static_cast<double>(std::max<long long>(1, stepper.n_steps() - first_step));
  summary.wall_time_s = std::chrono::duration<double>(clock::now() - wall_start).count();
  summary.n_particles = state.n_particles();
  manifest["time_step_s"] = config.time_step_s ? nlohmann::json(*config.time_step_s) : nlohmann::json("cfl");
  manifest["max_cfl_observed"] = schedule.max_cfl_seen;
  manifest["step_time_s"] = step_seconds;
  complete_manifest(manifest, out, index, summary);
  return summary;
}

template <int Dim>
RunSummary run_order(const CaseConfig& config, const RunOptions& options) {
  switch (config.order) {
    case 1: return run<Dim, 1>(config, options);
    case 2: return run<Dim, 2>(config, options);
    case 3: return run<Dim, 3>(config, options);
    case 4: return run<Dim, 4>(config, options);
    case 5: return run<Dim, 5>(config, options);
    default: throw CaseError(fmt::format("{}: key 'basis.order': value {}: expected 1 to 5", config.source, config.order));
  }
}

}  // namespace

void request_stop() { stop_requested = true; }

RunSummary run_case(const CaseConfig& config, const RunOptions& options) {
#ifdef _OPENMP
  omp_set_num_threads(options.threads);
#endif
  log::set_quiet(options.quiet);
  return config.dim == 2 ? run_order<2>(config, options) : run_order<3>(config, options);
}

}  // namespace wcbsmpm
