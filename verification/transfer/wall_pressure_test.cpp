// Layer 2: the wall pressure sensors (WallPressureProbe, issue 18) — the face weights against the B-spline
// integrals they stand for, the reactions against the momentum the fluid takes from the wall, and the reading of a
// column at rest against the exact Tait pressure.
#include "fluid_block.hpp"
#include "single_particle.hpp"
#include "tait_hydrostatics.hpp"
#include "wcbsmpm/fluid.hpp"
#include "wcbsmpm/stepper.hpp"
#include "wcbsmpm/wall_pressure.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace wcbsmpm::verification {
namespace {

template <class C>
class WallPressureTest : public ::testing::Test {};
TYPED_TEST_SUITE(WallPressureTest, TransferConfigs, ConfigName);

// Per basis function j of one axis: A_j = ∫ N_j = (ξ_{j+q+1} − ξ_j)/(q+1), its centroid c_j = ∫ ξ N_j / A_j, the
// mean of its q + 2 knots, and its Greville abscissa g_j, the mean of the q inner ones (Σ g_j N_j(ξ) = ξ).
struct BasisMoments {
  double area, centroid, greville;
};
BasisMoments moments(const KnotVector& knots, int j) {
  const int q = knots.order();
  double all = 0.0;
  for (int i = j; i <= j + q + 1; ++i) all += knots.knot(i);
  return {(knots.knot(j + q + 1) - knots.knot(j)) / (q + 1), all / (q + 2), knots.greville(j)};
}

// The index along axis a of the flat DOF index I.
template <int Dim>
int index_along(const Grid<Dim>& grid, DofIndex I, int a) {
  return grid.dof_indices(I)[static_cast<std::size_t>(a)];
}

/// Faces on every wall of the test box: at a corner of the wall, across an interior knot, and in the middle;
/// widths from a fifth of a cell to two cells.
template <int Dim>
std::vector<SensorFace<Dim>> faces_on_every_wall(const Grid<Dim>& grid) {
  std::vector<SensorFace<Dim>> faces;
  const Vec<Dim> L = grid.size(), h = grid.spacing();
  for (int axis = 0; axis < Dim; ++axis)
    for (const int side : {-1, 1})
      for (const double size_cells : {0.2, 0.7, 2.0})
        for (const double where : {0.0, 0.5, 1.0}) {  // corner, across a knot, middle
          SensorFace<Dim> f;
          f.axis = axis;
          f.side = side;
          f.size = size_cells * h.minCoeff();
          for (int b = 0; b < Dim; ++b)
            f.centre[b] = b == axis ? (side > 0 ? L[b] : 0.0)
                          : where == 0.0 ? 0.5 * f.size
                          : where == 0.5 ? 3.0 * h[b]
                                         : 0.5 * L[b] + 0.1 * h[b];
          faces.push_back(f);
        }
  return faces;
}

/// A uniform traction t0 has the reactions F_J = t0 A_J; every face reads t0: Σ_J w_J A_J = 1, since the face
/// integrals of the basis functions add up to the face (partition of unity). Round-off bound: sums of a few
/// dozen O(1) terms, 1e-13.
TYPED_TEST(WallPressureTest, FaceWeightsReadAUniformTractionExactly) {
  constexpr int D = TypeParam::dim, Q = TypeParam::order;
  const Grid<D> grid(box_size<D>(), box_cells<D>(), Q);
  for (const auto& face : faces_on_every_wall(grid)) {
    const WallPressureProbe<D> probe(grid, face);
    double reading = 0.0;
    for (const auto& [I, w] : probe.weights()) {
      double area = 1.0;
      for (int b = 0; b < D; ++b)
        if (b != face.axis) area *= moments(grid.knot_vectors()[static_cast<std::size_t>(b)], index_along(grid, I, b)).area;
      reading += w * area;
    }
    EXPECT_NEAR(reading, 1.0, 1e-13) << "axis " << face.axis << " side " << face.side << " size " << face.size;
  }
}

/// A traction linear along the wall, t = 1 + β·(s − s_c), has F_J = A_J t(c_J) (c_J the centroid of N_J) and mean
/// 1 over a face centred at s_c. The sensor interpolates the values F_J / A_J linearly between centroids, so it
/// reads 1 wherever the face lies between the first and the last centroid of each axis along the wall; beyond them
/// the interpolant is flat, off by at most β times the face's overhang (a face at the corner of the wall). Round-off:
/// 1e-12.
TYPED_TEST(WallPressureTest, LinearTractionIsReadExactlyBetweenTheCentroids) {
  constexpr int D = TypeParam::dim, Q = TypeParam::order;
  const Grid<D> grid(box_size<D>(), box_cells<D>(), Q);
  const double beta = 3.0;  // 1/m
  for (const auto& face : faces_on_every_wall(grid)) {
    const WallPressureProbe<D> probe(grid, face);
    double reading = 0.0, overhang = 0.0;
    for (int b = 0; b < D; ++b) {
      if (b == face.axis) continue;
      const KnotVector& knots = grid.knot_vectors()[static_cast<std::size_t>(b)];
      const double first = moments(knots, 0).centroid, last = moments(knots, knots.n_basis() - 1).centroid;
      overhang += std::max({0.0, first - (face.centre[b] - 0.5 * face.size), face.centre[b] + 0.5 * face.size - last});
    }
    for (const auto& [I, w] : probe.weights()) {
      double area = 1.0, t = 1.0;
      for (int b = 0; b < D; ++b) {
        if (b == face.axis) continue;
        const BasisMoments m = moments(grid.knot_vectors()[static_cast<std::size_t>(b)], index_along(grid, I, b));
        area *= m.area;
        t += beta * (m.centroid - face.centre[b]);
      }
      reading += w * area * t;
    }
    SCOPED_TRACE(::testing::Message() << "axis " << face.axis << " side " << face.side << " size " << face.size);
    EXPECT_LE(std::abs(reading - 1.0), beta * overhang + 1e-12);
    if (overhang == 0.0) {
      EXPECT_NEAR(reading, 1.0, 1e-12);
    }
  }
}

constexpr double rho0 = 1000.0;

const WeaklyCompressibleFluid& fluid() {
  static const WeaklyCompressibleFluid f{TaitEquationOfState{rho0, 20.0, 7.0}, NewtonianViscosity{1.0e-3}, false};
  return f;
}

/// A block of 2 cells per axis thrown at 1 m/s at the wall x = L (0.3 m away), no gravity: over 0.6 s it hits
/// the wall and is stopped or thrown back. The impulse of the wall's reactions on the x = L wall DOFs,
/// Σ_steps Δt Σ_J R_J, is the x-momentum the particles gained, since FLIP passes Δt Σ_I S_Ip a_I to them and
/// the internal forces sum to zero (Σ_I ∇S_I = 0): equal to round-off (1e-9 of the initial momentum after 6000
/// steps of sums), for the separable and the holding walls. The test also needs the wall to have acted: the
/// momentum changed by more than half.
TYPED_TEST(WallPressureTest, ImpulseOfTheReactionsIsTheMomentumTheFluidTakesFromTheWall) {
  constexpr int D = TypeParam::dim, Q = TypeParam::order;
  constexpr double dt = 1.0e-4;
  const Vec<D> L = box_size<D>();
  Vec<D> lo = Vec<D>::Constant(2.0), hi = Vec<D>::Constant(4.0), v = Vec<D>::Zero();
  lo[0] = 5.0;
  hi[0] = 7.0;
  v[0] = 1.0;
  for (const WallContact contact : {WallContact::separable, WallContact::holding}) {
    SCOPED_TRACE(contact == WallContact::separable ? "separable" : "holding");
    Stepper<D, Q> stepper(Grid<D>(L, box_cells<D>(), Q), block_of_cells<D>(lo, hi, v, rho0), fluid(), Vec<D>::Zero(),
                          Gate{}, 0.0, StepChecks{}, WallContacts{contact, contact, BedDrag{}});
    std::vector<DofIndex> wall;
    const Grid<D>& grid = stepper.grid();
    for (DofIndex I = 0; I < grid.n_dofs(); ++I)
      if (index_along(grid, I, 0) == grid.n_dofs(0) - 1) wall.push_back(I);
    const auto momentum = [&] {
      double p = 0.0;
      for (std::size_t i = 0; i < stepper.particles().n_particles(); ++i)
        p += stepper.particles().m_p[i] * stepper.particles().v_p[i][0];
      return p;
    };
    const double p0 = momentum();
    double impulse = 0.0;
    for (int n = 0; n < 6000; ++n) {
      stepper.step(dt);
      ASSERT_FALSE(stepper.failure().failed) << stepper.failure().what << " at step " << n;
      for (const DofIndex I : wall) impulse += dt * wall_reaction<D>(grid, I, 0, Vec<D>::Zero(), 0.0);
    }
    const double gained = momentum() - p0;
    EXPECT_LT(gained, -0.5 * p0) << "the wall did not stop the block";
    EXPECT_NEAR(impulse, gained, 1e-9 * p0);
  }
}


/// A column at rest filling the box's width to 0.3 m, started at the exact Tait profile (c = 20 m/s): sensors on
/// the wall x = L, in the lower three cells, read the column's pressure at their face centre (at the first
/// centroid for a face below it), time-averaged over 0.1 s (the column's acoustic period 4h/c is 0.06 s).
TYPED_TEST(WallPressureTest, ColumnAtRestReadsItsHydrostaticPressure) {
  constexpr int D = TypeParam::dim, Q = TypeParam::order;
  constexpr double dt = 1.0e-4, g = 9.81;
  const Vec<D> L = box_size<D>();
  const auto N = box_cells<D>();
  const double h_y = L[1] / N[1], height = 4.0 * h_y;
  const auto column = TaitHydrostatics::of_height(rho0, fluid().eos.c, fluid().eos.gamma, g, height);
  Vec<D> lo = Vec<D>::Zero(), hi;
  for (int a = 0; a < D; ++a) hi[a] = N[static_cast<std::size_t>(a)];
  hi[1] = 4.0;
  Particles<D> particles = block_of_cells<D>(lo, hi, Vec<D>::Zero(), rho0);
  for (std::size_t p = 0; p < particles.n_particles(); ++p) {
    const double P = column.pressure(particles.x_p[p][1]);
    const double rho = rho0 * std::pow(1.0 + P / column.bulk(), 1.0 / fluid().eos.gamma);
    particles.m_p[p] *= rho / rho0;
    particles.rho_p[p] = rho;
    particles.pressure_p[p] = P;
    particles.sigma_p[p] = -P * Mat<D>::Identity();
  }
  Vec<D> gravity = Vec<D>::Zero();
  gravity[1] = -g;
  Stepper<D, Q> stepper(Grid<D>(L, N, Q), particles, fluid(), gravity, Gate{}, 0.0);
  const Grid<D>& grid = stepper.grid();
  std::vector<SensorFace<D>> faces;
  for (const double y_cells : {0.1, 0.5, 1.0, 1.5, 2.5}) {
    SensorFace<D> face;
    face.axis = 0;
    face.side = 1;
    face.centre = 0.5 * L;
    face.centre[0] = L[0];
    face.centre[1] = y_cells * h_y;
    face.size = 0.2 * h_y;
    faces.push_back(face);
  }
  std::vector<WallPressureProbe<D>> probes;
  for (const auto& f : faces) probes.emplace_back(grid, f);
  std::vector<double> mean(faces.size(), 0.0);
  const int n_steps = 1000;
  for (int n = 0; n < n_steps; ++n) {
    stepper.step(dt);
    ASSERT_FALSE(stepper.failure().failed) << stepper.failure().what << " at step " << n;
    for (std::size_t k = 0; k < faces.size(); ++k) mean[k] += probes[k].read(grid, gravity, 0.0) / n_steps;
  }
  // Below the first centroid c_0 (Δ/(q+2) above the bed) the sensor reads the value there (flat extension).
  const double c_0 = moments(grid.knot_vectors()[1], 0).centroid;
  for (std::size_t k = 0; k < faces.size(); ++k) {
    const double y = faces[k].centre[1], expected = column.pressure(std::max(y, c_0));
    // Relative bounds. Above the first cell, q ≤ 2: 2 %, twice the largest error measured (1.1 %: the residual
    // ringing of the 0.1 s mean and the bed's quadrature); q ≥ 3: the wall quadrature pitfall of SPEC §7, a
    // spurious wall-normal force of the order of 10 % of the wall pressure force at q = 3 that grows with q: 5 % at
    // q = 3 (measured 3.1 %), 25 % at the unvalidated q = 4, 5 (measured 8.4 % and 12.1 %). In the first cell the
    // reactions of the DOFs at the corner of bed and wall carry that pitfall at every order (measured: 1.0, 5.6,
    // 4.8, 10.2 and 20 % at q = 1 … 5, the corner DOF low and the next one high); 10 % for q ≤ 3 after SPEC §7,
    // 25 % for q = 4, 5.
    const bool first_cell = y <= h_y;  // the face on the first grid line too: it reads the corner rows
    const double bound = Q >= 4 ? 0.25 : first_cell ? 0.10 : Q <= 2 ? 0.02 : 0.05;
    EXPECT_NEAR(mean[k] / expected, 1.0, bound) << "face at y = " << y << " m: read " << mean[k] << " Pa, expected "
                                                << expected << " Pa (exact at y: " << column.pressure(y) << ")";
  }
}

}  // namespace
}  // namespace wcbsmpm::verification
