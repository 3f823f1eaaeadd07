// Layer 2: one particle over many steps (free fall through the full Stepper) and across a knot (the grid-crossing
// error).
#include "single_particle.hpp"
#include "tolerances.hpp"
#include "wcbsmpm/fluid.hpp"
#include "wcbsmpm/stepper.hpp"
#include "wcbsmpm/transfer.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace wcbsmpm::verification {
namespace {

namespace tol = tolerance;

template <class C>
class SingleParticleMotion : public ::testing::Test {};
TYPED_TEST_SUITE(SingleParticleMotion, TransferConfigs, ConfigName);

// A stress-free particle (ρ = ρ0, so P = 0) under gravity, through the whole
// MUSL step (Stepper::step, steps 1–9), follows the scheme's exact discrete
// trajectory, symplectic Euler: v_n = v_0 + n Δt g, x_n = x_0 + n Δt v_0 +
// Δt² g n(n+1)/2, for 250 steps that cross 2–4 cells on every axis. Its
// stencil stays clear of the wall DOFs (cells 1 … N−2), so no wall acts.
// The empty-DOF threshold is 0 here: with the default (1e-9 of the particle
// mass) DOFs whose weight S_Ip < 1e-9 are dropped, a deliberate deviation of
// up to (q+1)^dim·1e-9 relative per step, not a property of the scheme.
TYPED_TEST(SingleParticleMotion, FreeFallFollowsTheExactDiscreteTrajectoryAcrossCells) {
  constexpr int D = TypeParam::dim, Q = TypeParam::order;
  const Vec<D> L = box_size<D>();
  Vec<D> x0, v0, g = Vec<D>::Zero();
  g[1] = -9.81;
  for (int a = 0; a < D; ++a) x0[a] = 0.25 * L[a], v0[a] = 1.5 * L[a];  // 2–4 cells on each axis in 0.25 s
  x0[1] = 0.8 * L[1];
  v0[1] = 0.0;
  const int n_steps = 250;
  const double dt = 1.0e-3, rho0 = 1000.0;

  Particles<D> particles;
  particles.add(x0, v0, 0.5, rho0, 0.0);
  const WeaklyCompressibleFluid fluid{TaitEquationOfState{rho0, 100.0, 7.0}, NewtonianViscosity{1.0e-3}, false};
  Stepper<D, Q> stepper(Grid<D>(L, box_cells<D>(), Q), particles, fluid, g, Gate{}, 0.0);

  double v_max = v0.norm(), x_max = x0.norm();
  for (int n = 1; n <= n_steps; ++n) {
    stepper.step(dt);
    ASSERT_FALSE(stepper.failure().failed) << stepper.failure().what;
    const Vec<D> v = v0 + n * dt * g;
    const Vec<D> x = x0 + n * dt * v0 + dt * dt * g * (0.5 * n * (n + 1));
    v_max = std::max(v_max, v.norm());
    x_max = std::max(x_max, x.norm());
    if (n % 50 != 0 && n != n_steps) continue;
    const double bound = tol::discrete_trajectory(Q, D, n, dt, v_max, x_max, g.norm());
    const double v_bound = n * (dt * g.norm() * tol::stencil_sum(Q, D) + tol::eps * v_max);
    for (int a = 0; a < D; ++a) {
      EXPECT_NEAR(stepper.particles().x_p[0][a], x[a], bound) << "step " << n << ", axis " << a;
      EXPECT_NEAR(stepper.particles().v_p[0][a], v[a], v_bound) << "step " << n << ", axis " << a;
    }
  }
  // The trajectory really crossed cells on every axis, inside the wall-free band.
  const Vec<D> x_end = stepper.particles().x_p[0];
  const Vec<D> h = stepper.grid().spacing();
  for (int a = 0; a < D; ++a) {
    EXPECT_GE(std::abs(std::floor(x_end[a] / h[a]) - std::floor(x0[a] / h[a])), 2.0) << "axis " << a;
    EXPECT_GE(x_end[a], h[a]) << "axis " << a;
    EXPECT_LT(x_end[a], L[a] - h[a]) << "axis " << a;
  }
  EXPECT_NEAR(stepper.particles().rho_p[0], rho0, n_steps * tol::stencil_sum(Q, D) * rho0);
}

// The grid-crossing error the paper is about: the force a stressed particle
// puts on its DOFs, f_I = −σ_p V_p ∇S_Ip (eq. 7), as the particle moves from
// ξ_k − δ to ξ_k + δ across the interior knot ξ_k = 5Δ on axis 0. For q = 1
// ∂S/∂x jumps by 2/Δ on the DOF at the knot, so the force jumps by the
// finite amount 2 P V S_rest/Δ however small δ is; for q ≥ 2 ∇S is
// continuous (C^(q−1)) and the jump is bounded by 2δ·P V·max|S''|, which
// vanishes linearly as δ → 0.
TYPED_TEST(SingleParticleMotion, DofForceJumpAcrossAKnotIsFiniteForLinearAndVanishesForHigherOrders) {
  constexpr int D = TypeParam::dim, Q = TypeParam::order;
  const double P = 2.0e3;  // Pa, a hydrostatic pressure of ~0.2 m of water
  const Mat<D> sigma = -P * Mat<D>::Identity();
  const Vec<D> h = Grid<D>(box_size<D>(), box_cells<D>(), Q).spacing();
  Vec<D> x = box_size<D>() * 0.37;  // off the knots on the other axes
  const int knot_cell = 5;
  for (const double delta_cells : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6}) {
    const double delta = delta_cells * h[0];
    SCOPED_TRACE("δ = " + std::to_string(delta_cells) + " cells");
    x[0] = knot_cell * h[0] - delta;
    OneParticle<D, Q> before(x, Vec<D>::Zero(), sigma);
    x[0] = knot_cell * h[0] + delta;
    OneParticle<D, Q> after(x, Vec<D>::Zero(), sigma);
    before.p2g();
    after.p2g();
    const double V = before.particles.V_p[0];
    double jump = 0.0, jump_at_knot_dof = 0.0, rest = 0.0;
    for (DofIndex I = 0; I < before.grid.n_dofs(); ++I) {
      jump = std::max(jump, (after.grid.f_I(I) - before.grid.f_I(I)).cwiseAbs().maxCoeff());
      if (Q == 1 && before.dof_indices(I)[0] == knot_cell) {
        // The hat of the knot's DOF: f_x = P V ∂S/∂x goes from +S_rest/Δ to −S_rest/Δ.
        double s_rest = 1.0;
        const auto i = before.dof_indices(I);
        for (int a = 1; a < D; ++a) {
          const double node = i[static_cast<std::size_t>(a)] * h[a];
          s_rest *= std::max(0.0, 1.0 - std::abs(x[a] - node) / h[a]);
        }
        if (s_rest > rest) {
          rest = s_rest;
          jump_at_knot_dof = after.grid.f_I(I)[0] - before.grid.f_I(I)[0];
        }
      }
    }
    const double force_scale = P * V * tol::derivative_bound(Q, 1, h.minCoeff());
    const double round_off =
        tol::stencil_sum(Q, D) * force_scale + P * V * tol::basis_derivative(Q, h.minCoeff(), box_scale<D>());
    if constexpr (Q == 1) {
      EXPECT_NEAR(jump_at_knot_dof, -2.0 * P * V * rest / h[0], round_off);
      EXPECT_GT(jump, P * V / h[0]);  // finite as δ → 0
    } else {
      const double limit = 2.0 * delta * P * V * tol::derivative_bound(Q, 2, h.minCoeff());
      EXPECT_LE(jump, limit + round_off);
    }
  }
}

}  // namespace
}  // namespace wcbsmpm::verification
