// Runs of particles that share a stencil: the order the stepper sorts its particles into puts them next to one
// another (StripSchedule::order_columns_by_cell), and P2G, which adds a run's shares to DOF records it holds once
// for the run (for_each_stencil_run), gives the doubles of adding one particle at a time.
#include "wcbsmpm/case_config.hpp"
#include "wcbsmpm/parallel_region.hpp"
#include "wcbsmpm/setup.hpp"
#include "wcbsmpm/stepper.hpp"
#include "wcbsmpm/transfer.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <numeric>
#include <string>
#include <vector>

namespace wcbsmpm {
namespace {

// The dam break at Δ = 0.02 m after n_steps of the stepper: 2D 1800 particles (about 4 a cell), 3D one cell
// thick 3600 (about 8 a cell). The stepper sorted them into cell order at steps 0, 50, 100, ….
template <int Dim, int Order>
struct SteppedState {
  explicit SteppedState(int n_steps)
      : config(load_case(std::string(WCBSMPM_CASES_DIR) + "/" +
                             (Dim == 2 ? "dambreak_lobovsky_h300.toml" : "dambreak_lobovsky_h300_3d.toml"),
                         {"basis.order=" + std::to_string(Order), "domain.cell=0.02"})),
        fluid(make_fluid(config)),
        grid(make_grid<Dim>(config)),
        stepper(grid, make_particles<Dim>(config, grid, fluid.eos), fluid, make_vector<Dim>(config.gravity_m_per_s2),
                make_gate(config), config.relative_mass_threshold) {
    for (int k = 0; k < n_steps; ++k) stepper.step(*config.time_step_s);
    EXPECT_FALSE(stepper.failure().failed);
  }
  CaseConfig config;
  WeaklyCompressibleFluid fluid;
  Grid<Dim> grid;
  Stepper<Dim, Order> stepper;
};

// The cell key the order must ascend in within a column: rows within layers.
template <int Dim, int Order>
std::array<int, 2> cell_key(const ParticleWeights<Dim, Order>& w) {
  return {Dim == 3 ? w.first[2] : 0, w.first[1]};
}

// order_columns_by_cell is the stable sort of the build's order by (column, layer, row): a permutation, columns
// ascending (the strip order), cells ascending within a column, and particles of one cell in ascending index (the
// build's order within a column). On one thread, and on a team of two whose threads each order their slab's
// columns: the same order.
template <int Dim, int Order>
void expect_stable_cell_order() {
  const SteppedState<Dim, Order> state(120);
  const Grid<Dim>& grid = state.grid;
  // The particles in reverse: the build, stable by index within a column, then meets the cells of a column in
  // descending order, which the ordering must undo.
  Particles<Dim> particles = state.stepper.particles();
  std::vector<std::size_t> reversed(particles.n_particles());
  std::iota(reversed.rbegin(), reversed.rend(), std::size_t{0});
  typename Particles<Dim>::SortBuffers buffers;
  particles.sort_by(reversed, buffers);
  const TensorBasis<Dim, Order> basis(grid.knot_vectors());
  std::vector<ParticleWeights<Dim, Order>> weights(particles.n_particles());
  compute_weights(basis, particles, weights);

  StripSchedule schedule(grid, Order);
  schedule.prepare(particles.n_particles(), 1);
  schedule.build(weights);
  const std::vector<std::size_t> by_column = schedule.order();
  // Not in cell order already: somewhere in a column a particle of a later cell comes first.
  bool unordered = false;
  for (std::size_t k = 1; k < by_column.size(); ++k) {
    const auto &a = weights[by_column[k - 1]], &b = weights[by_column[k]];
    unordered |= a.first[0] == b.first[0] && cell_key(a) > cell_key(b);
  }
  ASSERT_TRUE(unordered);

  schedule.order_columns_by_cell(weights);
  const std::vector<std::size_t> order = schedule.order();
  std::vector<std::size_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::size_t> all(order.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  ASSERT_EQ(sorted, all);  // a permutation
  for (std::size_t k = 1; k < order.size(); ++k) {
    const auto &a = weights[order[k - 1]], &b = weights[order[k]];
    ASSERT_LE(a.first[0], b.first[0]) << "at " << k;
    if (a.first[0] != b.first[0]) continue;
    ASSERT_LE(cell_key(a), cell_key(b)) << "at " << k;
    if (cell_key(a) == cell_key(b)) {
      ASSERT_LT(order[k - 1], order[k]) << "at " << k;
    }
  }

  const int threads_before = omp_get_max_threads();
  omp_set_num_threads(2);
  StripSchedule team_schedule(grid, Order);
  team_schedule.prepare(particles.n_particles(), 2);
  in_parallel_region([&] {
    team_schedule.build(weights);
    team_schedule.order_columns_by_cell(weights);
  });
  omp_set_num_threads(threads_before);
  EXPECT_EQ(team_schedule.order(), order);
}

TEST(StencilRuns, TheSortOrdersEachColumnByCellStablyIn2D) { expect_stable_cell_order<2, 2>(); }
TEST(StencilRuns, TheSortOrdersEachColumnByCellStablyIn3D) { expect_stable_cell_order<3, 2>(); }

// The number of DOF records (sums and touched faces) that differ in any bit between P2G adding the particles of a
// stencil run at once and one at a time, on the stepper's state after 120 steps. `mean_run`: the particles per run of the first, so that the test fails if there were no runs to
// hold (a cell holds about 4 particles in 2D and 8 in 3D; runs break at a cap of 8 and where a particle has left
// its cell since the sort).
template <int Dim, int Order>
long differing_sums(double& mean_run) {
  const SteppedState<Dim, Order> state(120);
  const Grid<Dim>& grid0 = state.grid;
  const Particles<Dim>& particles = state.stepper.particles();
  const TensorBasis<Dim, Order> basis(grid0.knot_vectors());
  std::vector<ParticleWeights<Dim, Order>> weights(particles.n_particles());
  compute_weights(basis, particles, weights);
  StripSchedule schedule(grid0, Order);
  schedule.build(weights);

  std::size_t runs = 0;
  for_each_stencil_run(weights, schedule.order().data(), schedule.order().size(),
                       [&](const std::size_t*, std::size_t) { ++runs; });
  mean_run = static_cast<double>(particles.n_particles()) / static_cast<double>(runs);

  Grid<Dim> held = grid0, one_by_one = grid0;
  held.clear();
  one_by_one.clear();
  scatter_particles_to_grid(particles, weights, schedule, held);
  scatter_particles_to_grid<Dim, Order, 1>(particles, weights, schedule, one_by_one);
  long differing = 0;
  for (DofIndex I = 0; I < held.n_dofs(); ++I) {
    differing += held.sums_I[I] != one_by_one.sums_I[I];
    differing += held.faces_touched_I[I] != one_by_one.faces_touched_I[I];
  }
  return differing;
}

TEST(StencilRuns, P2GOnRunsEqualsOneParticleAtATimeBitForBit) {
  const auto check = [](auto differing, double min_mean_run) {
    double mean_run = 0.0;
    EXPECT_EQ(differing(mean_run), 0);
    EXPECT_GE(mean_run, min_mean_run);
  };
  // Mean runs at least 2.5 in 2D and 5 in 3D, where this state has 4.0 and 8.0 (a cell's particles): runs of one
  // particle would make the comparison empty, and without the sort's cell order the 3D state has 4.0.
  check([](double& m) { return differing_sums<2, 1>(m); }, 2.5);
  check([](double& m) { return differing_sums<2, 2>(m); }, 2.5);
  check([](double& m) { return differing_sums<2, 3>(m); }, 2.5);
  check([](double& m) { return differing_sums<3, 2>(m); }, 5.0);
}

}  // namespace
}  // namespace wcbsmpm
