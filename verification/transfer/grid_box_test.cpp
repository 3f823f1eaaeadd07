// The stepper's grid loops visit only the DOFs that the particles' stencils cover now or covered at the last
// build (StripSchedule::grid_box, clear_box). Moved across the grid, particles leave behind DOFs that the box no
// longer holds: the grid must still be, bit for bit, what loops over all DOFs give on a fresh grid.
#include "single_particle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace wcbsmpm::verification {
namespace {

template <class C>
class GridBox : public ::testing::Test {};
TYPED_TEST_SUITE(GridBox, TransferConfigs, ConfigName);

// A block of 2^Dim particles, one at the centre of each cell from `first_cell` on along every axis, each with its
// own velocity and stress (so that every DOF field of the block's stencils is non-zero).
template <int Dim>
Particles<Dim> block(const Grid<Dim>& grid, int first_cell) {
  Particles<Dim> particles;
  for (int corner = 0; corner < (1 << Dim); ++corner) {
    Vec<Dim> x, v;
    for (int a = 0; a < Dim; ++a) {
      x[a] = (first_cell + ((corner >> a) & 1) + 0.5) * grid.spacing()[a];
      v[a] = 0.1 * (corner + 1) * (a + 1);
    }
    particles.add(x, v, 0.5 + 0.1 * corner, 1000.0, 0.0);
    Mat<Dim> sigma = -100.0 * (corner + 1) * Mat<Dim>::Identity();
    sigma(0, 1) = sigma(1, 0) = 7.0 * corner;
    particles.sigma_p.back() = sigma;
  }
  return particles;
}

template <int Dim, int Order>
struct GridLoops {
  Grid<Dim> grid{box_size<Dim>(), box_cells<Dim>(), Order};
  TensorBasis<Dim, Order> basis{grid.knot_vectors()};
  SlipWalls<Dim> walls{grid};
  StripSchedule schedule{grid, Order};
  static constexpr double dt = 1e-4, threshold = 1e-12;
  const Vec<Dim> gravity = -9.81 * Vec<Dim>::Unit(1);

  // Steps 1–4 and 6 on the particles, the grid loops on the schedule's boxes (as Stepper::run_kernels) or on all DOFs.
  void transfer(const Particles<Dim>& particles, bool boxed) {
    std::vector<ParticleWeights<Dim, Order>> weights(particles.n_particles());
    compute_weights(basis, particles, weights);
    if (boxed) {
      grid.clear(schedule.clear_box(grid));
      schedule.build(weights);
      scatter_particles_to_grid(particles, weights, schedule, grid);
      update_grid(dt, threshold, gravity, walls, grid, schedule.grid_box(grid));
    } else {
      schedule.build(weights);
      particles_to_grid(particles, weights, schedule, grid);
      update_grid(dt, threshold, gravity, walls, grid);
    }
    remap_velocity(particles, weights, schedule, threshold, walls, grid);  // on grid_box: all DOFs after a first build
  }
};

std::size_t n_dofs_in(const auto& box) {
  std::size_t n = 1;
  for (const IndexBlock& r : box.range) n *= r.end - r.begin;
  return n;
}

TYPED_TEST(GridBox, MovedParticlesLeaveTheGridAsLoopsOverAllDofsDo) {
  constexpr int Dim = TypeParam::dim, Order = TypeParam::order;
  GridLoops<Dim, Order> moved;
  const Particles<Dim> high = block(moved.grid, 3), low = block(moved.grid, 0);
  moved.transfer(high, true);
  moved.transfer(low, true);  // the DOFs of the high block's stencils beyond the low one's are left behind
  GridLoops<Dim, Order> fresh;
  fresh.transfer(low, false);
  long differing = 0;
  for (DofIndex I = 0; I < fresh.grid.n_dofs(); ++I) {
    differing += moved.grid.sums_I[I] != fresh.grid.sums_I[I];
    differing += moved.grid.a_v_I[I] != fresh.grid.a_v_I[I];
    differing += moved.grid.mv_bar_padded_I[I] != fresh.grid.mv_bar_padded_I[I];
    differing += moved.grid.v_bar_padded_I[I] != fresh.grid.v_bar_padded_I[I];
  }
  EXPECT_EQ(differing, 0);
  // The loops did skip DOFs: after a third transfer of the low block its box is the low block's stencils alone.
  moved.transfer(low, true);
  const std::size_t in_box = n_dofs_in(moved.schedule.grid_box(moved.grid));
  EXPECT_EQ(in_box, static_cast<std::size_t>(std::pow(Order + 2, Dim)));
  EXPECT_LT(in_box, moved.grid.n_dofs());
}

// The clear before a build on a team of T threads (as Stepper::run_kernels: no barrier between the threads'
// shares, StripSchedule::clear_box). Whatever the team, every DOF of the box must come out zero in the three
// fields P2G sums into, and the two fields P2G does not write (a_v_I, v_bar_padded_I) untouched. Teams of 1, 2, 3
// and 16 threads: 16 is more than the box has columns (11–15), so some shares are empty. Before a first build the
// box is the whole grid; after one, the block's stencils.
TYPED_TEST(GridBox, EveryTeamsClearZeroesEveryDofOfTheBox) {
  constexpr int Dim = TypeParam::dim, Order = TypeParam::order;
  GridLoops<Dim, Order> loops;
  Grid<Dim>& grid = loops.grid;
  const Particles<Dim> particles = block(grid, 2);
  for (const bool built : {false, true}) {
    if (built) loops.transfer(particles, true);
    const DofBox<Dim> whole = loops.schedule.clear_box(grid);  // outside a region: the whole box
    ASSERT_EQ(n_dofs_in(whole), built ? static_cast<std::size_t>(std::pow(Order + 2, Dim)) : grid.n_dofs());
    for (const int threads : {1, 2, 3, 16}) {
      SCOPED_TRACE(testing::Message() << (built ? "after a build, " : "before a build, ") << threads << " threads");
      for (DofIndex I = 0; I < grid.n_dofs(); ++I) {
        grid.sums_I[I].setConstant(1.0);
        grid.mv_bar_padded_I[I].setConstant(2.0);
        grid.faces_touched_I[I] = 0xff;
        grid.a_v_I[I].setConstant(3.0);
        grid.v_bar_padded_I[I].setConstant(4.0);
      }
#pragma omp parallel num_threads(threads)
      grid.clear(loops.schedule.clear_box(grid));
      long left = 0, touched = 0;
      grid.for_each_dof(whole, [&](DofIndex I) {
        left += !grid.sums_I[I].isZero(0.0) + !grid.mv_bar_padded_I[I].isZero(0.0) + (grid.faces_touched_I[I] != 0);
      });
      for (DofIndex I = 0; I < grid.n_dofs(); ++I)
        touched += (grid.a_v_I[I].array() != 3.0).any() + (grid.v_bar_padded_I[I].array() != 4.0).any();
      EXPECT_EQ(left, 0);
      EXPECT_EQ(touched, 0);
    }
  }
}

// Fixed shares (StripSchedule::fix_shares) split the grid loops' columns too: on a team of T threads after a build,
// each thread's clear_box and grid_box hold a run of the whole box's columns, in thread order, with no gap and no
// overlap, thread t's run n·S_t (S_t: the shares before it, cumulated; rounded down at each edge) columns long, the
// other axes whole. Shares of 0 give empty runs, which the balance never sets. The clear on each team then zeroes
// every DOF of the box (as in the test above), so no DOF is left to a thread that has none.
TYPED_TEST(GridBox, FixedSharesSplitTheClearAndTheGridUpdatesColumnsAsAsked) {
  constexpr int Dim = TypeParam::dim, Order = TypeParam::order;
  GridLoops<Dim, Order> loops;
  Grid<Dim>& grid = loops.grid;
  loops.transfer(block(grid, 2), true);
  loops.transfer(block(grid, 4), true);  // grid_box: the hull of this build's box and the last one's
  const std::vector<std::vector<double>> splits = {{0.0, 1.0}, {0.7, 0.3}, {0.2, 0.0, 0.8}, {0.5, 0.25, 0.25}};
  for (const auto& shares : splits) {
    const int threads = static_cast<int>(shares.size());
    SCOPED_TRACE(testing::Message() << threads << " threads, thread 0's share " << shares[0]);
    loops.schedule.fix_shares(shares);
    for (const bool clear : {true, false}) {
      SCOPED_TRACE(clear ? "clear_box" : "grid_box");
      const auto box_of = [&] { return clear ? loops.schedule.clear_box(grid) : loops.schedule.grid_box(grid); };
      const DofBox<Dim> whole = box_of();  // outside a region: the whole box
      std::vector<DofBox<Dim>> mine(static_cast<std::size_t>(threads));
#pragma omp parallel num_threads(threads)
      mine[static_cast<std::size_t>(thread_index())] = box_of();
      const IndexBlock x = whole.range[0];
      const double n = static_cast<double>(x.end - x.begin);
      double start = 0.0;
      std::size_t expected_begin = x.begin;
      for (int t = 0; t < threads; ++t) {
        const IndexBlock got = mine[static_cast<std::size_t>(t)].range[0];
        start += shares[static_cast<std::size_t>(t)];
        const std::size_t expected_end = t + 1 == threads ? x.end : x.begin + static_cast<std::size_t>(n * start);
        EXPECT_EQ(got.begin, expected_begin) << "thread " << t;
        EXPECT_EQ(got.end, expected_end) << "thread " << t;
        for (int a = 1; a < Dim; ++a) {
          EXPECT_EQ(mine[static_cast<std::size_t>(t)].range[static_cast<std::size_t>(a)].begin, whole.range[static_cast<std::size_t>(a)].begin);
          EXPECT_EQ(mine[static_cast<std::size_t>(t)].range[static_cast<std::size_t>(a)].end, whole.range[static_cast<std::size_t>(a)].end);
        }
        expected_begin = expected_end;
      }
      if (!clear) continue;
      for (DofIndex I = 0; I < grid.n_dofs(); ++I) grid.sums_I[I].setConstant(1.0);
#pragma omp parallel num_threads(threads)
      grid.clear(loops.schedule.clear_box(grid));
      long left = 0;
      grid.for_each_dof(whole, [&](DofIndex I) { left += !grid.sums_I[I].isZero(0.0); });
      EXPECT_EQ(left, 0);
    }
  }
  loops.schedule.fix_shares({});
}

}  // namespace
}  // namespace wcbsmpm::verification
