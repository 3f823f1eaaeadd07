// Standing-wave runs built directly on the Stepper (so that particles can be sampled at any step) and their errors.
#include "standing_wave.hpp"

#include "wcbsmpm/case_config.hpp"
#include "wcbsmpm/setup.hpp"
#include "wcbsmpm/stepper.hpp"

#include <fmt/format.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include <stdexcept>

namespace wcbsmpm::verification {
namespace {

template <int Order>
std::vector<ParticleSample> run(const CaseConfig& config, const std::vector<double>& times) {
  const WeaklyCompressibleFluid fluid = make_fluid(config);
  Grid<2> grid = make_grid<2>(config);
  Particles<2> particles = make_particles<2>(config, grid, fluid.eos);
  const StepChecks checks{config.min_density_ratio * config.rho0_kg_per_m3,
                          config.max_density_ratio * config.rho0_kg_per_m3};
  Stepper<2, Order> stepper(std::move(grid), std::move(particles), fluid, make_vector<2>(config.gravity_m_per_s2),
                            make_gate(config), config.relative_mass_threshold, checks, make_wall_contacts(config));
  const double dt = *config.time_step_s;
  std::vector<ParticleSample> samples;
  for (const double t : times) {
    const auto target = static_cast<long long>(std::llround(t / dt));
    if (std::abs(static_cast<double>(target) * dt - t) > 1e-9 * t)
      throw std::invalid_argument(
          fmt::format("{}: t = {} s is not a whole number of steps of {} s", config.source, t, dt));
    while (stepper.n_steps() < target) {
      stepper.step(dt);
      if (stepper.failure().failed)
        throw std::runtime_error(
            fmt::format("{}: {} at step {}", config.source, stepper.failure().what, stepper.n_steps()));
    }
    const auto& p = stepper.particles();
    samples.push_back({stepper.time(), dt, p.X_p, p.x_p, p.v_p, p.m_p, p.pressure_p});
  }
  return samples;
}

}  // namespace

std::vector<ParticleSample> run_standing_wave(const std::string& case_file, const StandingWaveLevel& level,
                                              const std::vector<double>& times, int threads) {
#ifdef _OPENMP
  omp_set_num_threads(threads);
#else
  (void)threads;
#endif
  // The case's own length and sound speed set the refinement and the step.
  const CaseConfig base = load_case(case_file);
  const double L = base.domain_size_m[0];
  const double cell = L / level.n_cells;
  const double W = level.cells_across * cell;
  const double dt = level.cfl * cell / base.sound_speed_m_per_s;
  const std::vector<std::string> overrides = {
      fmt::format("basis.order={}", level.order),
      fmt::format("domain.cell={:.17e}", cell),
      fmt::format("domain.size=[{:.17e}, {:.17e}]", L, W),
      fmt::format("block[0].min=[0.0, 0.0]"),
      fmt::format("block[0].max=[{:.17e}, {:.17e}]", L, W),
      fmt::format("block[0].ppc={}", level.particles_per_cell),
      fmt::format("block[0].placement=\"{}\"", level.placement),
      fmt::format("initial_velocity.sine_amplitude={:.17e}", level.amplitude_m_per_s),
      "initial_velocity.sine_axis=0",
      fmt::format("time.dt={:.17e}", dt),
      fmt::format("time.end={:.17e}", times.empty() ? dt : times.back()),
  };
  const CaseConfig config = load_case(case_file, overrides);
  switch (config.order) {
    case 1:
      return run<1>(config, times);
    case 2:
      return run<2>(config, times);
    case 3:
      return run<3>(config, times);
    default:
      throw std::invalid_argument(fmt::format("standing wave: order {} is not instantiated", config.order));
  }
}

WaveErrors wave_errors(const ParticleSample& s, const WaveProfiles& reference, const WaveScales& scales) {
  double mass = 0.0, ev = 0.0, ed = 0.0, ep = 0.0;
  for (std::size_t i = 0; i < s.X.size(); ++i) {
    const double X = s.X[i][0];
    const Vec<2> v_ref(reference.velocity(X), 0.0);
    const Vec<2> d_ref(reference.displacement(X), 0.0);
    mass += s.m[i];
    ev += s.m[i] * (s.v[i] - v_ref).squaredNorm();
    ed += s.m[i] * (s.x[i] - s.X[i] - d_ref).squaredNorm();
    const double dp = s.p[i] - reference.pressure(X);
    ep += s.m[i] * dp * dp;
  }
  return {std::sqrt(ev / mass) / scales.velocity, std::sqrt(ed / mass) / scales.displacement,
          std::sqrt(ep / mass) / scales.pressure};
}

WaveProfiles linear_profiles(const LinearStandingWave& wave, const ParticleSample& sample) {
  const double t = sample.t, t_v = sample.t - 0.5 * sample.dt;
  return {[wave, t_v](double X) { return wave.velocity(X, t_v); },
          [wave, t](double X) { return wave.displacement(X, t); }, [wave, t](double X) { return wave.pressure(X, t); }};
}

}  // namespace wcbsmpm::verification
