// The mechanism of the q = 3 pitfall (SPEC §7): the particle quadrature of ∂S_I/∂x next to a clamped wall.
//
// For the DOFs of a clamped knot vector the exact integral of ∂S_I/∂x across
// the box is S_I(L) − S_I(0): −1 for the wall DOF, 0 for every other one. The
// particle sum Σ_p ∂S_I/∂x(x_p) V_p of the paper's layout (n particles per
// cell per axis at the centres of sub-cells of width s = Δ/n) is the midpoint
// rule. Its error on a span where ∂S/∂x is a polynomial of degree q−1 is
// s³/24 · S''' per sub-cell, exactly, when q ≤ 3; summed over the box it
// telescopes to the independent, hand-derived error model
//   Σ_p ∂S_I/∂x V_p / ∫S_j dy = −δ_I0 + (s²/24) (S_I''(0) − S_I''(L))   (q = 3)
// and 0 error for q ≤ 2 (S''' = 0: the midpoint rule is exact for the linear
// ∂S/∂x). On the first span of the clamped cubic [0,0,0,0,Δ,2Δ,…],
// S_0 = (1−t)³, S_1 = 3t − 9t²/2 + 7t³/4, S_2 = 3t²/2 − 11t³/12, so
// Δ² S_I''(0) = 6, −9, 3, 0 for I = 0, 1, 2, 3: at n = 2 the second and third
// DOF from the wall get −9/96 = −0.094 and +3/96 = +0.031 — a wall-normal force
// of 10 % of the wall DOF's on the DOF next to it, under a pressure that
// depends on height: a force with a curl, hence a circulation.
#include "wcbsmpm/case_config.hpp"
#include "wcbsmpm/setup.hpp"
#include "wcbsmpm/strip_schedule.hpp"
#include "wcbsmpm/transfer.hpp"
#include "wcbsmpm/weights.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

namespace wcbsmpm {
namespace {

// Round-off of a particle sum of ≤ 2e3 terms of size ≤ 3/n² (normalised by Δ):
// ≤ 2e3 · 3 · 2ε ≈ 3e-12 in the worst ordering; the model is exact otherwise.
constexpr double sum_round_off = 5.0e-12;

constexpr double cell_m = 0.02;  // 20 cells on the 0.4 m box; water fills 15 of them
constexpr int interior_row = 7;  // a DOF row whose support lies inside the water on every order

// Δ² S_I''(0) of the first DOFs of the clamped uniform cubic (derivation above).
constexpr std::array<double, 5> cubic_wall_curvature = {6.0, -9.0, 3.0, 0.0, 0.0};

CaseConfig column(int order, int ppc, const char* placement) {
  return load_case(std::string(WCBSMPM_CASES_DIR) + "/hydrostatic_column.toml",
                   {fmt::format("basis.order={}", order), fmt::format("domain.cell={}", cell_m),
                    fmt::format("block[0].ppc={}", ppc), fmt::format("block[0].placement=\"{}\"", placement)});
}

// The particle layout of a case, its DOF space and the weights of every particle.
template <int Order>
struct Layout {
  explicit Layout(const CaseConfig& config)
      : grid(make_grid<2>(config)), particles(make_particles<2>(config, grid, make_fluid(config).eos)), basis(grid.knot_vectors()) {
    weights.resize(particles.n_particles());
    compute_weights(basis, particles, weights);
  }
  DofIndex dof(int i, int j) const {
    return grid.stride(0) * static_cast<DofIndex>(i) + grid.stride(1) * static_cast<DofIndex>(j);
  }
  int n_dofs_x() const { return grid.n_dofs(0); }

  /// Σ_p ∂S_(i,j)/∂x V_p / Δ for i = 0 … n_dofs_x − 1 along the interior row.
  std::vector<double> wall_normal_sums() const {
    std::vector<double> sum(grid.n_dofs(), 0.0);
    for (std::size_t p = 0; p < particles.n_particles(); ++p)
      for_each_stencil_dof(grid, weights[p], [&](DofIndex I, double, const Vec<2>& grad) { sum[I] += grad[0] * particles.V_p[p]; });
    std::vector<double> row(static_cast<std::size_t>(n_dofs_x()));
    for (int i = 0; i < n_dofs_x(); ++i) row[static_cast<std::size_t>(i)] = sum[dof(i, interior_row)] / grid.spacing()[1];
    return row;
  }

  Grid<2> grid;
  Particles<2> particles;
  TensorBasis<2, Order> basis;
  std::vector<ParticleWeights<2, Order>> weights;
};

// The error model: −δ_i0 + (s²/24) Δ²S_i''(0)/Δ² at the left wall; the right
// wall is its mirror image (S_{n−1−i}(x) = S_i(L − x): the sum changes sign).
double expected_left_sum(int order, int i, int ppc) {
  const double exact = i == 0 ? -1.0 : 0.0;
  if (order < 3 || i >= static_cast<int>(cubic_wall_curvature.size())) return exact;
  return exact + cubic_wall_curvature[static_cast<std::size_t>(i)] / (24.0 * ppc * ppc);
}

template <class T>
class WallQuadrature : public testing::Test {};
using Orders = testing::Types<std::integral_constant<int, 1>, std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
class OrderName {
 public:
  template <class T>
  static std::string GetName(int) { return fmt::format("q{}", T::value); }
};
TYPED_TEST_SUITE(WallQuadrature, Orders, OrderName);

TYPED_TEST(WallQuadrature, PaperLayoutSumOfWallNormalDerivativeMatchesMidpointErrorModel) {
  constexpr int q = TypeParam::value;
  for (const int ppc : {2, 3, 4}) {
    const Layout<q> layout(column(q, ppc, "uniform"));
    const auto sums = layout.wall_normal_sums();
    const int n = layout.n_dofs_x();
    for (int i = 0; i < 5; ++i) {
      SCOPED_TRACE(fmt::format("ppc {}, DOF {} from the wall", ppc, i));
      EXPECT_NEAR(sums[static_cast<std::size_t>(i)], expected_left_sum(q, i, ppc), sum_round_off) << "left wall";
      EXPECT_NEAR(sums[static_cast<std::size_t>(n - 1 - i)], -expected_left_sum(q, i, ppc), sum_round_off) << "right wall";
    }
    for (int i = 5; i < n - 5; ++i) EXPECT_NEAR(sums[static_cast<std::size_t>(i)], 0.0, sum_round_off) << "interior DOF " << i;
  }
}

// SPEC §7's statement, at the paper's 2 particles per cell: the 2nd and 3rd
// DOF from the wall are far from their exact 0 for q = 3 (−0.094, +0.031, the
// model's values), and at round-off for q = 1, 2.
TYPED_TEST(WallQuadrature, SecondAndThirdDofFromWallAreFarFromZeroOnlyForCubic) {
  constexpr int q = TypeParam::value;
  const auto sums = Layout<q>(column(q, 2, "uniform")).wall_normal_sums();
  for (const int i : {1, 2}) {
    SCOPED_TRACE(fmt::format("DOF {} from the wall", i));
    if (q == 3) {
      EXPECT_GE(std::abs(sums[static_cast<std::size_t>(i)]), 0.03);
    } else {
      EXPECT_LE(std::abs(sums[static_cast<std::size_t>(i)]), sum_round_off);
    }
  }
}

// What the column sees: P2G of the hydrostatic initial stresses (gravity
// off) puts on the DOF next to the wall a wall-normal force of exactly the
// ratio above, 0.09375/0.9375 = 10 % of the wall DOF's, for q = 3; none for q ≤ 2.
TYPED_TEST(WallQuadrature, HydrostaticStressPushesTheDofNextToTheWallOnlyForCubic) {
  constexpr int q = TypeParam::value;
  Layout<q> layout(column(q, 2, "uniform"));
  StripSchedule schedule(layout.grid, q);
  schedule.build(layout.weights);
  const Vec<2> no_gravity = Vec<2>::Zero();
  particles_to_grid(layout.particles, layout.weights, schedule, no_gravity, layout.grid);
  const double wall = layout.grid.f_I(layout.dof(0, interior_row))[0];
  const double next = layout.grid.f_I(layout.dof(1, interior_row))[0];
  ASSERT_LT(wall, 0.0);  // the pressure pushes the wall DOF into the wall
  const double expected_ratio = q == 3 ? expected_left_sum(3, 1, 2) / expected_left_sum(3, 0, 2) : 0.0;
  EXPECT_NEAR(next / wall, expected_ratio, sum_round_off);
}

// The fix: Gauss–Legendre placement (block[].placement = "gauss") makes every
// sum its exact integral, for every order q ≤ 2·ppc − 1 and both walls.
TYPED_TEST(WallQuadrature, GaussLegendrePlacementMakesWallSumsExact) {
  constexpr int q = TypeParam::value;
  for (const int ppc : {2, 3}) {
    const auto sums = Layout<q>(column(q, ppc, "gauss")).wall_normal_sums();
    const int n = static_cast<int>(sums.size());
    for (int i = 0; i < n; ++i) {
      const double exact = i == 0 ? -1.0 : (i == n - 1 ? 1.0 : 0.0);
      EXPECT_NEAR(sums[static_cast<std::size_t>(i)], exact, sum_round_off) << "ppc " << ppc << ", DOF " << i;
    }
  }
}

// The same pitfall across a one-cell-thick 3D slab (issue 17). Its z basis is the single clamped span: the
// Bernstein polynomials of degree q, of which the two at the faces are the held wall DOFs and the q − 1 others
// are interior. Summed over the x–y DOFs (a partition of unity), the particle sum Σ_p ∂S_k/∂z V_p, divided by the
// slab's x–y area Σ_p V_p / Δz, is what a z-uniform pressure puts on the z layer k of DOFs: exactly −1, 0, …, 0,
// +1. The paper's two layers at Δ/4, 3Δ/4 are the midpoint rule with s = Δ/2: the error model above adds
// (1/96) Δ²(S_k''(0) − S_k''(Δ)); for q = 3, Δ²S'' = 6(1−t), −12 + 18t, 6 − 18t, 6t for k = 0 … 3, so the sums
// are −1 + 6/96, −18/96, +18/96, 1 − 6/96: the two interior layers are pushed apart (∓18.75 % of the wall's
// force), a breathing of the slab in z; the error is 0 for q ≤ 2 (S'' constant). Two layers at the Gauss points
// integrate ∂S_k/∂z (degree q − 1) exactly for q ≤ 4.
template <int Order>
std::vector<double> slab_z_layer_sums(const char* placement_z) {
  const CaseConfig config = load_case(std::string(WCBSMPM_CASES_DIR) + "/dambreak_lobovsky_h300_3d.toml",
                                      {fmt::format("basis.order={}", Order), "domain.cell=0.04",
                                       "domain.size=[1.61, 0.6, 0.04]", "block[0].max=[0.6, 0.3, 0.04]",
                                       fmt::format("block[0].placement_z=\"{}\"", placement_z)});
  const Grid<3> grid = make_grid<3>(config);
  const Particles<3> particles = make_particles<3>(config, grid, make_fluid(config).eos);
  const TensorBasis<3, Order> basis(grid.knot_vectors());
  std::vector<ParticleWeights<3, Order>> weights(particles.n_particles());
  compute_weights(basis, particles, weights);
  std::vector<double> layer(static_cast<std::size_t>(grid.n_dofs(2)), 0.0);
  double volume = 0.0;
  for (std::size_t p = 0; p < particles.n_particles(); ++p) {
    volume += particles.V_p[p];
    for_each_stencil_dof(grid, weights[p], [&](DofIndex I, double, const Vec<3>& grad) {
      layer[static_cast<std::size_t>(grid.dof_indices(I)[2])] += grad[2] * particles.V_p[p];
    });
  }
  for (double& sum : layer) sum /= volume / grid.spacing()[2];
  return layer;
}

TYPED_TEST(WallQuadrature, OneCellSlabPaperLayersPushTheInteriorZDofsApartOnlyForCubic) {
  constexpr int q = TypeParam::value;
  const auto sums = slab_z_layer_sums<q>("uniform");
  ASSERT_EQ(sums.size(), static_cast<std::size_t>(q + 1));
  constexpr std::array<double, 4> cubic_curvature_jump = {6.0, -18.0, 18.0, -6.0};  // Δ²(S_k''(0) − S_k''(Δ))
  for (int k = 0; k <= q; ++k) {
    const double exact = k == 0 ? -1.0 : (k == q ? 1.0 : 0.0);
    const double error = q == 3 ? cubic_curvature_jump[static_cast<std::size_t>(k)] / 96.0 : 0.0;
    EXPECT_NEAR(sums[static_cast<std::size_t>(k)], exact + error, sum_round_off) << "z layer " << k;
  }
}

// The fix of the shipped 3D case (block[].placement_z = "gauss"): exact sums, no force on interior z DOFs.
TYPED_TEST(WallQuadrature, OneCellSlabGaussZLayersMakeTheZSumsExact) {
  constexpr int q = TypeParam::value;
  const auto sums = slab_z_layer_sums<q>("gauss");
  for (std::size_t k = 0; k < sums.size(); ++k) {
    const double exact = k == 0 ? -1.0 : (k + 1 == sums.size() ? 1.0 : 0.0);
    EXPECT_NEAR(sums[k], exact, sum_round_off) << "z layer " << k;
  }
}

}  // namespace
}  // namespace wcbsmpm
