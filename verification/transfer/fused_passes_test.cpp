// The stepper's fused passes (steps 5–6 in one pass, 7–9 with the check in another) and its one parallel region
// per step give the same doubles, bit for bit, as the separate kernels of transfer.hpp run one after another; and
// on any split of the particles among the threads, the same doubles as on one thread.
#include "wcbsmpm/case_config.hpp"
#include "wcbsmpm/setup.hpp"
#include "wcbsmpm/stepper.hpp"
#include "wcbsmpm/transfer.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <string>
#include <vector>

namespace wcbsmpm {
namespace {

// The dam break at Δ = 0.04 m (450 particles in 2D) or as given: a rising gate, the slip walls.
template <int Dim>
CaseConfig dam_break(int order, const std::string& cell = "0.04") {
  const std::string file = Dim == 2 ? "dambreak_lobovsky_h300.toml" : "dambreak_lobovsky_h300_3d.toml";
  return load_case(std::string(WCBSMPM_CASES_DIR) + "/" + file,
                   {"basis.order=" + std::to_string(order), "domain.cell=" + cell});
}

// The number of particle fields and DOF records of two states that differ in any bit.
template <int Dim>
long differing_state(const Particles<Dim>& a, const Grid<Dim>& grid_a, const Particles<Dim>& b, const Grid<Dim>& grid_b) {
  long differing = 0;
  for (std::size_t p = 0; p < a.n_particles(); ++p) {
    differing += a.x_p[p] != b.x_p[p];
    differing += a.v_p[p] != b.v_p[p];
    differing += a.rho_p[p] != b.rho_p[p];
    differing += a.V_p[p] != b.V_p[p];
    differing += a.sigma_p[p] != b.sigma_p[p];
    differing += a.id_p[p] != b.id_p[p];
  }
  for (DofIndex I = 0; I < grid_a.n_dofs(); ++I) {
    differing += grid_a.sums_I[I] != grid_b.sums_I[I];
    differing += grid_a.a_v_I[I] != grid_b.a_v_I[I];
    differing += grid_a.mv_bar_padded_I[I] != grid_b.mv_bar_padded_I[I];
    differing += grid_a.v_bar_padded_I[I] != grid_b.v_bar_padded_I[I];
  }
  return differing;
}

// Steps the stepper on `threads` threads and, beside it, the separate kernels on one thread, n_steps times from
// the same state; returns the number of particle fields and DOF records that differ in any bit. The DOF records
// check that the stepper's grid loops, which visit only the DOFs the stencils cover (StripSchedule::grid_box),
// leave every other DOF as the separate kernels' loops over all DOFs do.
template <int Dim, int Order>
long differing_fields(int threads, int n_steps) {
  const CaseConfig config = dam_break<Dim>(Order);
  const double dt = *config.time_step_s;
  const auto fluid = make_fluid(config);
  const Vec<Dim> g = make_vector<Dim>(config.gravity_m_per_s2);
  Grid<Dim> grid = make_grid<Dim>(config);
  Particles<Dim> particles = make_particles<Dim>(config, grid, fluid.eos);
  Stepper<Dim, Order> stepper(grid, particles, fluid, g, make_gate(config), config.relative_mass_threshold);

  const TensorBasis<Dim, Order> basis(grid.knot_vectors());
  const SlipWalls<Dim> walls(grid);
  StripSchedule schedule(grid, Order);
  std::vector<ParticleWeights<Dim, Order>> weights(particles.n_particles());
  typename Particles<Dim>::SortBuffers sort_buffers;
  const double threshold = stepper.mass_threshold();

  const int threads_before = omp_get_max_threads();
  for (int k = 0; k < n_steps; ++k) {
    omp_set_num_threads(threads);
    stepper.step(dt);
    omp_set_num_threads(1);
    compute_weights(basis, particles, weights);
    schedule.build(weights);
    particles_to_grid(particles, weights, schedule, grid);
    update_grid(dt, threshold, g, walls, grid);
    grid_to_particles(grid, weights, dt, stepper.gate(), stepper.time(), walls, particles);
    remap_velocity(particles, weights, schedule, threshold, walls, grid);
    update_stress(grid, weights, dt, fluid, particles);
    if (k % Stepper<Dim, Order>::sort_interval == 0) {  // as the stepper reorders its particles
      schedule.order_columns_by_cell(weights);
      particles.sort_by(schedule.order(), sort_buffers);
      schedule.forget_order();
    }
  }
  omp_set_num_threads(threads_before);
  const long differing = differing_state(stepper.particles(), stepper.grid(), particles, grid);
  EXPECT_FALSE(stepper.failure().failed);
  return differing;
}

// 500 steps of the case's 1e-5 s in 2D (150 in 3D, four times the cost per step): the gate rising (its contact
// acting on the particles next to it) and the column starting to move. Short, because the test also runs under
// ASan + UBSan (ci/sanitize.sh), where 2000 + 500 steps took 54 s.
constexpr int n_steps_2d = 500, n_steps_3d = 150;

// Three threads on two cores: a slab with a neighbour on each side, and a thread that waits for a strip
// of one that is not running.
TEST(FusedPasses, EqualTheSeparateKernelsBitForBitIn2D) {
  for (int threads : {1, 2, 3}) {
    SCOPED_TRACE(threads);
    EXPECT_EQ((differing_fields<2, 1>(threads, n_steps_2d)), 0);
    EXPECT_EQ((differing_fields<2, 2>(threads, n_steps_2d)), 0);
    EXPECT_EQ((differing_fields<2, 3>(threads, n_steps_2d)), 0);
  }
}

TEST(FusedPasses, EqualTheSeparateKernelsBitForBitIn3D) {
  for (int threads : {1, 2}) {
    SCOPED_TRACE(threads);
    EXPECT_EQ((differing_fields<3, 2>(threads, n_steps_3d)), 0);
  }
}

// Steps the dam break n_steps times on `threads` threads with the particle loops split by the fixed `shares`
// (StripSchedule::fix_shares: slabs of strips, blocks of particles, and the same fractions of the columns of the
// clear and of the grid updates), and beside it on one thread; returns the
// number of particle fields and DOF records that differ in any bit. `first_share` is the fraction of the
// particles in thread 0's slab at the last step: the split asked for, within a strip.
template <int Dim, int Order>
long differing_from_one_thread(const std::string& cell, int threads, const std::vector<double>& shares, int n_steps,
                               double& first_share) {
  const CaseConfig config = dam_break<Dim>(Order, cell);
  const double dt = *config.time_step_s;
  const auto fluid = make_fluid(config);
  const Vec<Dim> g = make_vector<Dim>(config.gravity_m_per_s2);
  const Grid<Dim> grid = make_grid<Dim>(config);
  const Particles<Dim> particles = make_particles<Dim>(config, grid, fluid.eos);
  Stepper<Dim, Order> split(grid, particles, fluid, g, make_gate(config), config.relative_mass_threshold);
  Stepper<Dim, Order> serial(grid, particles, fluid, g, make_gate(config), config.relative_mass_threshold);
  split.fix_thread_shares(shares);
  const int threads_before = omp_get_max_threads();
  for (int k = 0; k < n_steps; ++k) {
    omp_set_num_threads(threads);
    split.step(dt);
    omp_set_num_threads(1);
    serial.step(dt);
  }
  omp_set_num_threads(threads_before);
  first_share = split.thread_shares().at(0);
  const long differing = differing_state(split.particles(), split.grid(), serial.particles(), serial.grid());
  EXPECT_FALSE(split.failure().failed);
  return differing;
}

// Strongly skewed splits, 100 steps: 2D at Δ = 0.01 m (7200 particles; the column fills 7.5 strips of 8 cells,
// each an eighth of the particles, and 60 columns, each a sixtieth), thread 0 with a fifth of them, with 85 %, with
// none (an empty slab and block); three threads, the middle one empty; three threads, the middle one with a
// twentieth (3 columns: its slab inside one strip, whose three parts go in thread order). A slab edge falls on the
// column edge nearest the share, so each share must come within 0.02 (a column and a bit: the water moves in 100
// steps) of the one asked for; on strip edges only, the nearest to 0.2 would be 0.13 or 0.27. 3D at Δ = 0.02 m
// (3600 particles, 4 strips, 30 columns), 60 steps.
TEST(SkewedSplit, EqualsOneThreadBitForBitIn2D) {
  struct Split {
    int threads;
    std::vector<double> shares;
    double low, high;  // the share of thread 0's slab it must give
  };
  const Split splits[] = {{2, {0.2, 0.8}, 0.18, 0.22}, {2, {0.85, 0.15}, 0.83, 0.87}, {2, {0.0, 1.0}, 0.0, 0.0},
                          {3, {0.5, 0.0, 0.5}, 0.48, 0.52}, {3, {0.45, 0.05, 0.5}, 0.43, 0.47}};
  const auto check = [](const Split& split, auto run) {
    SCOPED_TRACE(testing::Message() << split.threads << " threads, thread 0's share " << split.shares[0]);
    double share = -1.0;
    EXPECT_EQ(run(split, share), 0);
    EXPECT_GE(share, split.low);
    EXPECT_LE(share, split.high);
  };
  const auto q1 = [](const Split& s, double& share) { return differing_from_one_thread<2, 1>("0.01", s.threads, s.shares, 100, share); };
  const auto q2 = [](const Split& s, double& share) { return differing_from_one_thread<2, 2>("0.01", s.threads, s.shares, 100, share); };
  const auto q3 = [](const Split& s, double& share) { return differing_from_one_thread<2, 3>("0.01", s.threads, s.shares, 100, share); };
  // One order per split (each order twice over the six runs): on a loaded machine a team of 2 or 3 threads
  // on 2 cores takes up to 10 ms a step.
  check(splits[0], q1);
  check(splits[1], q3);
  check(splits[2], q2);
  check(splits[3], q3);
  check(splits[3], q1);
  check(splits[0], q2);
  check(splits[4], q2);
  check(splits[4], q3);
}

TEST(SkewedSplit, EqualsOneThreadBitForBitIn3D) {
  for (const auto& shares : {std::vector<double>{0.25, 0.75}, std::vector<double>{1.0, 0.0}}) {
    SCOPED_TRACE(shares[0]);
    double share = -1.0;
    EXPECT_EQ((differing_from_one_thread<3, 2>("0.02", 2, shares, 60, share)), 0);
    EXPECT_NEAR(share, shares[0], 0.04);  // a column of 30 and a bit
  }
}

// What the bench's thread loads read (ThreadTimes::slab_particles, block_particles): each thread's particles in
// its slab and in its block, summed over the steps. 2D q = 2 at Δ = 0.01 m, 20 steps, on 1 thread and on 2 with
// the split fixed at 30/70: every particle is in exactly one slab and one block at every step (a particle counted
// twice, or a step missed, breaks the sums), the blocks split at the particle the share asks for, the slabs within
// a column of it (a sixtieth of the particles), and the times the bench divides by them are there. The intervals a
// thread times are disjoint, so its busy, grid and waiting times add up to no more than the steps' wall time.
TEST(ThreadTimes, CountEachThreadsParticlesInItsSlabAndBlockAsTheSplitGivesThem) {
  const CaseConfig config = dam_break<2>(2, "0.01");
  const auto fluid = make_fluid(config);
  const Grid<2> grid = make_grid<2>(config);
  const Particles<2> particles = make_particles<2>(config, grid, fluid.eos);
  const double n = static_cast<double>(particles.n_particles());
  constexpr int n_steps = 20;
  const int threads_before = omp_get_max_threads();
  for (const int threads : {1, 2}) {
    SCOPED_TRACE(threads);
    Stepper<2, 2> stepper(grid, particles, fluid, make_vector<2>(config.gravity_m_per_s2), make_gate(config),
                          config.relative_mass_threshold);
    if (threads == 2) stepper.fix_thread_shares({0.3, 0.7});
    omp_set_num_threads(threads);
    for (int k = 0; k < n_steps; ++k) stepper.step(*config.time_step_s);
    omp_set_num_threads(threads_before);
    double slab_sum = 0.0, block_sum = 0.0;
    for (int t = 0; t < threads; ++t) {
      const ThreadTimes times = stepper.thread_times(t);
      slab_sum += times.slab_particles;
      block_sum += times.block_particles;
      EXPECT_GT(times.slab_busy, 0.0);
      EXPECT_GT(times.block_busy, 0.0);
      EXPECT_LE(times.slab_busy + times.block_busy + times.grid + times.waiting, stepper.step_seconds());
    }
    EXPECT_EQ(slab_sum, n * n_steps);
    EXPECT_EQ(block_sum, n * n_steps);
    if (threads == 2) {
      const ThreadTimes first = stepper.thread_times(0);
      EXPECT_NEAR(first.block_particles / n_steps, 0.3 * n, 1.0);
      EXPECT_NEAR(first.slab_particles / n_steps, 0.3 * n, n / 50);
    }
  }
}

// The clear before the build is a grid loop, split among the threads by the grid loops' balance
// (StripSchedule::clear_box): its time goes to ThreadTimes::grid, which that balance reads, and not to
// block_busy, which splits the particle loops. Counted in the block, a thread with the larger share of the clear
// got fewer particles; measured on two threads, 2D at Δ = 0.01 m, it then waited about 2.5 % of the step at the
// binning and the other as long at the step's end (docs/performance_threads.md). Here a 20 ms wait stands for
// the clear; the binning of 450 particles after it takes microseconds.
TEST(ThreadTimes, TheClearBeforeTheBuildCountsAsGridTimeNotInTheBlock) {
  const CaseConfig config = dam_break<2>(2);
  const auto fluid = make_fluid(config);
  const Grid<2> grid = make_grid<2>(config);
  const Particles<2> particles = make_particles<2>(config, grid, fluid.eos);
  const TensorBasis<2, 2> basis(grid.knot_vectors());
  std::vector<ParticleWeights<2, 2>> weights(particles.n_particles());
  compute_weights(basis, particles, weights);
  StripSchedule schedule(grid, 2);
  schedule.prepare(particles.n_particles(), 1);
  schedule.start_region();
  schedule.enter_region();
  constexpr double clear_s = 0.02;
  for (const double start = seconds_now(); seconds_now() - start < clear_s;) {
  }
  schedule.end_clear();
  schedule.build(weights);
  schedule.leave_region();
  schedule.end_region(1);
  const ThreadTimes times = schedule.total_times(0);
  EXPECT_GE(times.grid, clear_s);
  EXPECT_LT(times.block_busy, clear_s);
}

// The balance's estimate (ThreadBalance), on given times: shares ∝ 1 / time per particle, a step's time
// moves the estimate by a tenth of at most ×1.5, a thread without particles keeps its estimate, and a thread
// not yet measured counts with the others' mean speed.
TEST(ThreadBalance, SharesFollowTheSpeedPerParticleSmoothedOverSteps) {
  ThreadBalance balance;
  std::vector<double> start;
  balance.starts(start);
  EXPECT_TRUE(start.size() == 1 && start[0] == 1.0);  // no thread yet: nothing to split
  balance.record(0, 2, 1.0e-3, 1000);  // 1 µs per particle
  balance.starts(start);
  ASSERT_EQ(start.size(), 3u);
  EXPECT_DOUBLE_EQ(start[1], 0.5);  // thread 1 not measured: the mean speed
  balance.record(1, 2, 1.0e-3, 500);  // 2 µs per particle: half the speed
  balance.starts(start);
  EXPECT_DOUBLE_EQ(start[0], 0.0);
  EXPECT_DOUBLE_EQ(start[1], 2.0 / 3.0);
  EXPECT_EQ(start[2], 1.0);
  balance.record(1, 2, 1.0, 500);  // stopped for a time slice: 2 ms per particle, taken as ×1.5 of 2 µs
  balance.starts(start);
  const double tau_1 = 0.9 * 2e-6 + 0.1 * 3e-6;
  EXPECT_DOUBLE_EQ(start[1], (1.0 / 1e-6) / (1.0 / 1e-6 + 1.0 / tau_1));
  balance.record(1, 2, 5.0, 0);  // no particles: no change
  std::vector<double> again;
  balance.starts(again);
  EXPECT_EQ(again, start);
  for (int k = 0; k < 200; ++k) balance.record(1, 2, 1.0e-3, 1000);  // the core is as fast again
  balance.starts(start);
  EXPECT_NEAR(start[1], 0.5, 1e-6);
}

}  // namespace
}  // namespace wcbsmpm
