// The stepper's fused passes (steps 5–6 in one pass, 7–9 with the check in another) and its one parallel region
// per step give the same doubles, bit for bit, as the separate kernels of transfer.hpp run one after another.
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

// The dam break at Δ = 0.04 m: 450 particles (2D), a rising gate, the slip walls.
template <int Dim>
CaseConfig dam_break(int order) {
  const std::string file = Dim == 2 ? "dambreak_lobovsky_h300.toml" : "dambreak_lobovsky_h300_3d.toml";
  return load_case(std::string(WCBSMPM_CASES_DIR) + "/" + file,
                   {"basis.order=" + std::to_string(order), "domain.cell=0.04"});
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
  long differing = 0;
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
      particles.sort_by(schedule.order(), sort_buffers);
      schedule.forget_order();
    }
  }
  omp_set_num_threads(threads_before);
  const Particles<Dim>& fused = stepper.particles();
  for (std::size_t p = 0; p < particles.n_particles(); ++p) {
    differing += fused.x_p[p] != particles.x_p[p];
    differing += fused.v_p[p] != particles.v_p[p];
    differing += fused.rho_p[p] != particles.rho_p[p];
    differing += fused.V_p[p] != particles.V_p[p];
    differing += fused.sigma_p[p] != particles.sigma_p[p];
  }
  const Grid<Dim>& fused_grid = stepper.grid();
  for (DofIndex I = 0; I < grid.n_dofs(); ++I) {
    differing += fused_grid.sums_I[I] != grid.sums_I[I];
    differing += fused_grid.a_v_I[I] != grid.a_v_I[I];
    differing += fused_grid.mv_bar_padded_I[I] != grid.mv_bar_padded_I[I];
    differing += fused_grid.v_bar_padded_I[I] != grid.v_bar_padded_I[I];
  }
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

}  // namespace
}  // namespace wcbsmpm
