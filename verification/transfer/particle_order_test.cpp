// The stepper's reordering of the particles for locality (Stepper::sort_particles, sort_particles_in_team): every
// field moves with its particle, ids name particles across reorderings, and the order after a sort is the strip order.
#include "wcbsmpm/case_config.hpp"
#include "wcbsmpm/setup.hpp"
#include "wcbsmpm/stepper.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <vector>

namespace wcbsmpm {
namespace {

// n particles whose every field differs from particle to particle and from the other fields.
Particles<2> distinct_particles(int n) {
  Particles<2> particles;
  for (int i = 0; i < n; ++i)
    particles.add(Vec<2>(i, 10 + i), Vec<2>(20 + i, 30 + i), 1.0 + i, 1000.0 + i, 100.0 * i);
  for (std::size_t i = 0; i < particles.n_particles(); ++i) {  // fields add() derives, made distinct too
    particles.x_p[i][0] += 0.5;                                 // x_p differs from X_p
    particles.V_p[i] = 7.0 + static_cast<double>(i);
    particles.sigma_p[i](0, 1) = 40.0 + static_cast<double>(i);
    particles.half_size_p[i] = Vec<2>(50.0 + static_cast<double>(i), 60.0);
  }
  return particles;
}

// The particle at k is the one that was at order[k], every field of it.
void expect_sorted(const Particles<2>& particles, const Particles<2>& before, const std::vector<std::size_t>& order) {
  ASSERT_EQ(particles.n_particles(), order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t old = order[k];
    EXPECT_EQ(particles.id_p[k], old);
    EXPECT_EQ(particles.x_p[k], before.x_p[old]);
    EXPECT_EQ(particles.X_p[k], before.X_p[old]);
    EXPECT_EQ(particles.v_p[k], before.v_p[old]);
    EXPECT_EQ(particles.m_p[k], before.m_p[old]);
    EXPECT_EQ(particles.rho_p[k], before.rho_p[old]);
    EXPECT_EQ(particles.V_p[k], before.V_p[old]);
    EXPECT_EQ(particles.pressure_p[k], before.pressure_p[old]);
    EXPECT_EQ(particles.sigma_p[k], before.sigma_p[old]);
    EXPECT_EQ(particles.half_size_p[k], before.half_size_p[old]);
  }
}

TEST(ParticleOrder, SortByMovesEveryFieldWithItsParticle) {
  const Particles<2> before = distinct_particles(4);
  Particles<2> particles = before;
  const std::vector<std::size_t> order = {2, 0, 3, 1};
  Particles<2>::SortBuffers buffers;
  particles.sort_by(order, buffers);
  expect_sorted(particles, before, order);
}

// The stepper's sort on a team (Stepper::sort_particles_in_team): in each round the threads gather their ranges of
// the new indices, in whatever order they get there, and one thread then takes the round's fields. Every split of
// the six new indices in two, an empty range included, the later range gathered first: the result of sort_by.
TEST(ParticleOrder, SortInRoundsOverAnySplitOfTheNewIndicesEqualsSortBy) {
  const Particles<2> before = distinct_particles(6);
  const std::vector<std::size_t> order = {4, 2, 5, 0, 3, 1};
  for (std::size_t split = 0; split <= order.size(); ++split) {
    SCOPED_TRACE(split);
    Particles<2> particles = before;
    Particles<2>::SortBuffers buffers;
    buffers.resize(order.size());
    for (int round = 0; round < Particles<2>::sort_rounds; ++round) {
      particles.gather_round(round, order, buffers, split, order.size());
      particles.gather_round(round, order, buffers, 0, split);
      particles.take_round(round, buffers);
    }
    expect_sorted(particles, before, order);
  }
}

// Strip of x: the stepper's strips are 8 cells wide for q ≤ 7 (StripSchedule), a particle's strip the x-cell of
// its stencil's first DOF, which for open uniform knots is the cell that holds it.
int strip_of(double x, double cell) { return static_cast<int>(std::floor(x / cell)) / 8; }

bool in_strip_order(const std::vector<Vec<2>>& x, double cell) {
  for (std::size_t k = 1; k < x.size(); ++k)
    if (strip_of(x[k][0], cell) < strip_of(x[k - 1][0], cell)) return false;
  return true;
}

// On one thread the stepper sorts alone; on two and three, each thread gathers its block
// (Stepper::sort_particles_in_team).
TEST(ParticleOrder, TheStepperSortsIntoStripOrderAndIdsNameTheParticles) {
  const CaseConfig config = load_case(std::string(WCBSMPM_CASES_DIR) + "/dambreak_lobovsky_h300.toml",
                                      {"basis.order=2", "domain.cell=0.04"});
  const auto fluid = make_fluid(config);
  Grid<2> grid = make_grid<2>(config);
  const double cell = grid.spacing()[0];
  Particles<2> initial = make_particles<2>(config, grid, fluid.eos);
  // The block is laid out row by row, which is not the strip order: a sort is needed, and its effect visible.
  ASSERT_FALSE(in_strip_order(initial.X_p, cell));
  // The lattice gives every particle the same extent; made distinct (by parts in 1e9) so that a sort that left
  // it behind would show.
  for (std::size_t i = 0; i < initial.n_particles(); ++i)
    initial.half_size_p[i] *= 1.0 + 1e-9 * static_cast<double>(i);
  const int threads_before = omp_get_max_threads();
  for (int threads : {1, 2, 3}) {
    SCOPED_TRACE(threads);
    omp_set_num_threads(threads);
    Stepper<2, 2> stepper(grid, initial, fluid, make_vector<2>(config.gravity_m_per_s2), make_gate(config),
                          config.relative_mass_threshold);
    stepper.step(*config.time_step_s);  // step 0: n_steps % sort_interval == 0, so the particles are sorted after it
    const Particles<2>& sorted = stepper.particles();
    // The sort used the weights of x^0 = X_p.
    EXPECT_TRUE(in_strip_order(sorted.X_p, cell));
    std::vector<bool> seen(initial.n_particles(), false);
    for (std::size_t k = 0; k < sorted.n_particles(); ++k) {
      const std::size_t id = sorted.id_p[k];
      ASSERT_LT(id, initial.n_particles());
      EXPECT_FALSE(seen[id]) << "id " << id << " twice";
      seen[id] = true;
      EXPECT_EQ(sorted.X_p[k], initial.X_p[id]);  // X_p never changes: the id names the particle created id-th
      EXPECT_EQ(sorted.m_p[k], initial.m_p[id]);
      EXPECT_EQ(sorted.half_size_p[k], initial.half_size_p[id]);
      EXPECT_EQ(sorted.pressure_p[k], fluid.pressure(sorted.rho_p[k]));  // the step's P_p, moved with its ρ_p
    }
  }
  omp_set_num_threads(threads_before);
}

}  // namespace
}  // namespace wcbsmpm
