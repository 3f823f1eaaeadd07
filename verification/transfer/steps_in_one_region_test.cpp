// Stepper::step_while, many steps in one parallel region: the same doubles as one step at a time on one thread,
// with the Δt the caller gives between the steps; no step after a failed one; an exception of the caller's
// between-steps work carried out of the region, the stepper still able to step on.
#include "wcbsmpm/case_config.hpp"
#include "wcbsmpm/setup.hpp"
#include "wcbsmpm/stepper.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace wcbsmpm {
namespace {

// The 2D dam break at Δ = 0.04 m (450 particles), q = 2: the gate rising, the column starting to move.
CaseConfig dam_break() {
  return load_case(std::string(WCBSMPM_CASES_DIR) + "/dambreak_lobovsky_h300.toml", {"domain.cell=0.04"});
}

Stepper<2, 2> make_stepper(const CaseConfig& config, StepChecks checks = {}) {
  const auto fluid = make_fluid(config);
  Grid<2> grid = make_grid<2>(config);
  Particles<2> particles = make_particles<2>(config, grid, fluid.eos);
  return Stepper<2, 2>(std::move(grid), std::move(particles), fluid, make_vector<2>(config.gravity_m_per_s2),
                       make_gate(config), config.relative_mass_threshold, checks, make_wall_contacts(config));
}

// The particle fields of two states that differ in any bit.
long differing_particles(const Particles<2>& a, const Particles<2>& b) {
  long differing = 0;
  for (std::size_t p = 0; p < a.n_particles(); ++p)
    differing += (a.x_p[p] != b.x_p[p]) + (a.v_p[p] != b.v_p[p]) + (a.rho_p[p] != b.rho_p[p]) +
                 (a.sigma_p[p] != b.sigma_p[p]) + (a.id_p[p] != b.id_p[p]);
  return differing;
}

// Δt of step k: the case's, halved on every third step, so that a Δt the caller returns late or not at all shows
// in the clock and in the state.
double dt_of_step(long k, double dt) { return k % 3 == 2 ? 0.5 * dt : dt; }

// Runs `body` with the OpenMP thread count set to `threads`, then restores it.
template <class Body>
void on_threads(int threads, Body&& body) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  body();
  omp_set_num_threads(before);
}

// 120 steps: the sort every 50 steps (Stepper::sort_interval) falls inside the region twice.
constexpr long n_steps = 120;

// Three threads on two cores: the barriers between the steps with a thread that is not running.
TEST(StepsInOneRegion, GiveTheDoublesOfOneStepAtATimeOnOneThread) {
  const CaseConfig config = dam_break();
  const double dt = *config.time_step_s;
  Stepper<2, 2> serial = make_stepper(config);
  on_threads(1, [&] {
    for (long k = 0; k < n_steps; ++k) serial.step(dt_of_step(k, dt));
  });
  for (int threads : {1, 2, 3}) {
    SCOPED_TRACE(threads);
    Stepper<2, 2> region = make_stepper(config);
    long calls = 0;
    on_threads(threads, [&] {
      region.step_while(dt_of_step(0, dt), [&] { return ++calls < n_steps ? dt_of_step(calls, dt) : 0.0; });
    });
    EXPECT_EQ(calls, n_steps) << "next_dt() after every step";
    EXPECT_EQ(region.n_steps(), n_steps);
    EXPECT_EQ(region.time(), serial.time());
    EXPECT_EQ(differing_particles(region.particles(), serial.particles()), 0);
    EXPECT_FALSE(region.failure().failed);
  }
}

// Δt at 40× the CFL limit (as the blow-up test of the CLI): the state leaves its density range within a few
// dozen steps. next_dt() keeps asking for more (up to 1000); the steps end at the failed one, where one step at a
// time ends.
TEST(StepsInOneRegion, EndAtAFailedStepAfterNextDtHasSeenIt) {
  const CaseConfig config = dam_break();
  const StepChecks checks{config.min_density_ratio * config.rho0_kg_per_m3,
                          config.max_density_ratio * config.rho0_kg_per_m3};
  const double dt = 4.0e-3;
  Stepper<2, 2> serial = make_stepper(config, checks);
  on_threads(1, [&] {
    for (long k = 0; k < 1000 && !serial.failure().failed; ++k) serial.step(dt);
  });
  ASSERT_TRUE(serial.failure().failed) << "the forced Δt no longer blows up: the test needs a larger one";
  for (int threads : {1, 2}) {
    SCOPED_TRACE(threads);
    Stepper<2, 2> region = make_stepper(config, checks);
    long calls = 0;
    bool saw_failure = false;
    on_threads(threads, [&] {
      region.step_while(dt, [&] {
        saw_failure = region.failure().failed;
        return ++calls < 1000 ? dt : 0.0;  // a bound, so that steps past the failure end and show
      });
    });
    EXPECT_TRUE(saw_failure);
    EXPECT_EQ(calls, region.n_steps());
    EXPECT_EQ(region.n_steps(), serial.n_steps());
    EXPECT_EQ(region.failure().what, serial.failure().what);
    EXPECT_EQ(region.failure().particle, serial.failure().particle);
  }
}

// The runner ends a run from next_dt() by throwing (RunFailure). The exception leaves step_while after the step
// that raised it, on any thread count, and the region's barriers are left ready for the next call: stepping on
// gives the doubles of the same steps without the exception.
TEST(StepsInOneRegion, CarryAnExceptionOfNextDtOutAndCanStepOn) {
  const CaseConfig config = dam_break();
  const double dt = *config.time_step_s;
  constexpr long thrown_after = 7, then = 13;
  Stepper<2, 2> serial = make_stepper(config);
  on_threads(1, [&] {
    for (long k = 0; k < thrown_after + then; ++k) serial.step(dt);
  });
  for (int threads : {1, 2, 3}) {
    SCOPED_TRACE(threads);
    Stepper<2, 2> region = make_stepper(config);
    long calls = 0;
    on_threads(threads, [&] {
      EXPECT_THROW(region.step_while(dt,
                                     [&]() -> double {
                                       if (++calls == thrown_after) throw std::runtime_error("stop here");
                                       return dt;
                                     }),
                   std::runtime_error);
      EXPECT_EQ(region.n_steps(), thrown_after);
      long more = 0;
      region.step_while(dt, [&] { return ++more < then ? dt : 0.0; });
    });
    EXPECT_EQ(region.n_steps(), thrown_after + then);
    EXPECT_EQ(differing_particles(region.particles(), serial.particles()), 0);
  }
}

}  // namespace
}  // namespace wcbsmpm
