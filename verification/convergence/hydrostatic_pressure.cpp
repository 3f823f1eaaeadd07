// Hydrostatic-column runs on the Stepper and their particle pressure error against the exact Tait profile.
#include "hydrostatic_pressure.hpp"

#include "wcbsmpm/case_config.hpp"
#include "wcbsmpm/probes.hpp"
#include "wcbsmpm/setup.hpp"
#include "wcbsmpm/stepper.hpp"

#include <fmt/format.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include <algorithm>
#include <stdexcept>

namespace wcbsmpm::verification {
namespace {

double pressure_error(const Particles<2>& particles, const TaitHydrostatics& exact) {
  double mass = 0.0, e = 0.0;
  for (std::size_t p = 0; p < particles.n_particles(); ++p) {
    const double d = particles.pressure_p[p] - exact.pressure(particles.x_p[p][1]);
    mass += particles.m_p[p];
    e += particles.m_p[p] * d * d;
  }
  return std::sqrt(e / mass) / (exact.rho0 * exact.g * exact.height());
}

// Replace the case's linear start by the exact Tait column of the block's
// height: the start is then at the continuum equilibrium and only the
// discretisation is out of balance.
void tait_start(const CaseConfig& config, const TaitEquationOfState& eos, Particles<2>& particles) {
  const double top = config.blocks.front().max_m[1];
  const auto exact = TaitHydrostatics::of_height(eos.rho0, eos.c, eos.gamma, -config.gravity_m_per_s2[1], top);
  for (std::size_t p = 0; p < particles.n_particles(); ++p) {
    const double P = exact.pressure(particles.x_p[p][1]), rho = eos.density(P);
    particles.m_p[p] = rho * particles.V_p[p];
    particles.rho_p[p] = rho;
    particles.pressure_p[p] = P;
    particles.sigma_p[p] = -P * Mat<2>::Identity();
  }
}

template <int Order>
HydrostaticResult run(const CaseConfig& config, double end_time, HydrostaticStart start) {
  const WeaklyCompressibleFluid fluid = make_fluid(config);
  Grid<2> grid = make_grid<2>(config);
  Particles<2> particles = make_particles<2>(config, grid, fluid.eos);
  if (start == HydrostaticStart::tait) tait_start(config, fluid.eos, particles);
  const double width = grid.size()[0];
  const StepChecks checks{config.min_density_ratio * config.rho0_kg_per_m3,
                          config.max_density_ratio * config.rho0_kg_per_m3};
  Stepper<2, Order> stepper(std::move(grid), std::move(particles), fluid, make_vector<2>(config.gravity_m_per_s2),
                            make_gate(config), config.relative_mass_threshold, checks, make_wall_contacts(config));
  std::vector<double> scratch;
  const TaitHydrostatics exact{config.rho0_kg_per_m3, config.sound_speed_m_per_s, config.gamma,
                               -config.gravity_m_per_s2[1], totals(stepper.particles(), scratch).mass / width};
  const double dt = *config.time_step_s;
  const auto steps = static_cast<long long>(std::llround(end_time / dt));
  // About 100 samples of the error over the run.
  const long long every = std::max<long long>(1, steps / 100);
  HydrostaticResult r;
  r.n_particles = stepper.particles().n_particles();
  for (long long s = 1; s <= steps; ++s) {
    stepper.step(dt);
    if (stepper.failure().failed)
      throw std::runtime_error(fmt::format("{}: {} at step {}", config.source, stepper.failure().what, s));
    if (s % every == 0 || s == steps)
      r.error_time_max = std::max(r.error_time_max, pressure_error(stepper.particles(), exact));
  }
  r.error = pressure_error(stepper.particles(), exact);
  r.max_speed = max_speed(stepper.particles());
  return r;
}

}  // namespace

HydrostaticResult run_hydrostatic(const std::string& case_file, const HydrostaticLevel& level, int threads) {
#ifdef _OPENMP
  omp_set_num_threads(threads);
#else
  (void)threads;
#endif
  const CaseConfig config = load_case(
      case_file,
      {fmt::format("basis.order={}", level.order), fmt::format("domain.cell={:.17e}", level.cell_m),
       fmt::format("block[0].ppc={}", level.particles_per_cell),
       fmt::format("block[0].placement=\"{}\"", level.placement), fmt::format("time.end={:.17e}", level.end_time_s)});
  if (config.blocks.size() != 1)
    throw std::invalid_argument(config.source + ": the hydrostatic study expects one block");
  switch (config.order) {
    case 1:
      return run<1>(config, level.end_time_s, level.start);
    case 2:
      return run<2>(config, level.end_time_s, level.start);
    case 3:
      return run<3>(config, level.end_time_s, level.start);
    default:
      throw std::invalid_argument(fmt::format("hydrostatic: order {} is not instantiated", config.order));
  }
}

}  // namespace wcbsmpm::verification
