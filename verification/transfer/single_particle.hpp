// One particle on a small background grid, the positions it is tested at, and the (Dim, Order) test configurations.
#pragma once

#include "wcbsmpm/boundary.hpp"
#include "wcbsmpm/grid.hpp"
#include "wcbsmpm/particles.hpp"
#include "wcbsmpm/strip_schedule.hpp"
#include "wcbsmpm/transfer.hpp"
#include "wcbsmpm/weights.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace wcbsmpm::verification {

/// A (dimension, B-spline order) pair as a gtest type.
template <int D, int Q>
struct Config {
  static constexpr int dim = D;
  static constexpr int order = Q;
};

/// Orders 1–5 in 2D (q ≤ 3 are the validated ones), 1–3 in 3D.
using TransferConfigs = ::testing::Types<Config<2, 1>, Config<2, 2>, Config<2, 3>, Config<2, 4>, Config<2, 5>,
                                         Config<3, 1>, Config<3, 2>, Config<3, 3>>;

/// Test names "d2q1" … "d3q3".
struct ConfigName {
  template <class T>
  static std::string GetName(int) {
    return {'d', static_cast<char>('0' + T::dim), 'q', static_cast<char>('0' + T::order)};
  }
};

/// Fixed seed of every random choice in the transfer tests.
inline constexpr std::uint64_t transfer_test_seed = 20230918;

/// The box of the tests: different cell sizes per axis (0.1, 0.075, 0.09 m)
/// so that an axis mix-up cannot cancel out.
template <int Dim>
Vec<Dim> box_size() {
  Vec<Dim> L;
  const double sizes[3] = {1.0, 0.6, 0.45};
  for (int a = 0; a < Dim; ++a) L[a] = sizes[a];
  return L;
}
template <int Dim>
std::array<int, Dim> box_cells() {
  std::array<int, Dim> n{};
  const int cells[3] = {10, 8, 5};
  for (int a = 0; a < Dim; ++a) n[static_cast<std::size_t>(a)] = cells[a];
  return n;
}

/// A labelled particle position.
template <int Dim>
struct Position {
  std::string where;
  Vec<Dim> x;
};

/// The positions a single particle is tested at: random interior points, a
/// point on knots of every axis, and for every axis and both walls points on
/// the wall and in the first three cells next to it (where clamped bases
/// differ from interior ones), plus both corners.
template <int Dim>
std::vector<Position<Dim>> test_positions(int n_random = 12) {
  const Vec<Dim> L = box_size<Dim>();
  const auto N = box_cells<Dim>();
  Vec<Dim> h;
  for (int a = 0; a < Dim; ++a) h[a] = L[a] / N[static_cast<std::size_t>(a)];
  std::mt19937_64 rng(transfer_test_seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto interior = [&] {
    Vec<Dim> x;
    for (int a = 0; a < Dim; ++a) x[a] = L[a] * (0.2 + 0.6 * unit(rng));
    return x;
  };
  std::vector<Position<Dim>> out;
  for (int i = 0; i < n_random; ++i) out.push_back({"interior " + std::to_string(i), interior()});
  Vec<Dim> on_knot;
  for (int a = 0; a < Dim; ++a) on_knot[a] = 2.0 * h[a];
  out.push_back({"on knots", on_knot});
  for (int a = 0; a < Dim; ++a) {
    for (const double cells_from_wall : {0.0, 0.3, 1.45, 2.6}) {
      Vec<Dim> low = interior(), high = interior();
      low[a] = cells_from_wall * h[a];
      high[a] = L[a] - cells_from_wall * h[a];
      const std::string tag = " of axis " + std::to_string(a) + ", " + std::to_string(cells_from_wall) + " cells";
      out.push_back({"low wall" + tag, low});
      out.push_back({"high wall" + tag, high});
    }
  }
  Vec<Dim> low_corner, high_corner;
  for (int a = 0; a < Dim; ++a) low_corner[a] = 0.4 * h[a], high_corner[a] = L[a] - 0.7 * h[a];
  out.push_back({"low corner", low_corner});
  out.push_back({"high corner", high_corner});
  return out;
}

/// One particle and the grid, basis, walls and schedule the solver's kernels need.
template <int Dim, int Order>
struct OneParticle {
  Grid<Dim> grid{box_size<Dim>(), box_cells<Dim>(), Order};
  TensorBasis<Dim, Order> basis{grid.knot_vectors()};
  SlipWalls<Dim> walls{grid, {WallContact::separable, WallContact::separable, BedDrag{}}};  // separable on every face
  StripSchedule schedule{grid, Order};
  Particles<Dim> particles;
  std::vector<ParticleWeights<Dim, Order>> weights;

  /// A particle of mass m (kg) and volume V (m³) at x with velocity v and stress sigma (Pa).
  OneParticle(const Vec<Dim>& x, const Vec<Dim>& v, const Mat<Dim>& sigma = Mat<Dim>::Zero(), double m = 0.5,
              double V = 5e-4) {
    // Half a particle extent of one cell: whenever the particle is in a wall DOF's support (the cell next to the
    // wall) its extent meets that wall, so that the walls' contact rule acts as soon as a wall DOF has mass.
    particles.add(x, v, m, m / V, 0.0, grid.spacing());
    particles.sigma_p[0] = sigma;
    weights.resize(1);
    compute_weights(basis, particles, weights);
    schedule.build(weights);
  }

  /// Steps 1–2 (eqs. 5–8) with body acceleration g.
  void p2g(const Vec<Dim>& g = Vec<Dim>::Zero()) { particles_to_grid(particles, weights, schedule, g, grid); }

  /// Greville point ξ*_I of DOF I (per axis ξ*_{i_a}).
  Vec<Dim> greville(DofIndex I) const {
    const std::array<int, Dim> i = grid.dof_indices(I);
    Vec<Dim> x;
    for (std::size_t a = 0; a < Dim; ++a) x[static_cast<int>(a)] = grid.knot_vectors()[a].greville(i[a]);
    return x;
  }

  /// Per-axis index of DOF I.
  std::array<int, Dim> dof_indices(DofIndex I) const { return grid.dof_indices(I); }

  /// Whether DOF I is on a wall normal to axis a (first or last DOF of that axis).
  bool on_wall(DofIndex I, int a) const {
    const int i = dof_indices(I)[static_cast<std::size_t>(a)];
    return i == 0 || i == grid.n_dofs(a) - 1;
  }

  /// The faces_touched() bit of the wall normal to axis a that DOF I is on (0 off the walls).
  std::uint8_t wall_face(DofIndex I, int a) const {
    const int i = dof_indices(I)[static_cast<std::size_t>(a)];
    if (i == 0) return static_cast<std::uint8_t>(1u << (2 * a));
    if (i == grid.n_dofs(a) - 1) return static_cast<std::uint8_t>(1u << (2 * a + 1));
    return 0;
  }

  /// Whether a component u along axis a of DOF I points into the wall DOF I
  /// is on (false off the walls).
  bool into_wall(DofIndex I, int a, double u) const {
    const int i = dof_indices(I)[static_cast<std::size_t>(a)];
    return (i == 0 && u < 0.0) || (i == grid.n_dofs(a) - 1 && u > 0.0);
  }
};

/// A fixed-seed random symmetric, non-isotropic stress (Pa) of magnitude ~scale.
template <int Dim>
Mat<Dim> random_stress(std::uint64_t seed, double scale) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Mat<Dim> s;
  for (int a = 0; a < Dim; ++a)
    for (int b = 0; b <= a; ++b) s(a, b) = s(b, a) = scale * u(rng);
  return s;
}

/// Largest |x_a| of the box, the scale of position round-off.
template <int Dim>
double box_scale() {
  return box_size<Dim>().maxCoeff();
}

}  // namespace wcbsmpm::verification
