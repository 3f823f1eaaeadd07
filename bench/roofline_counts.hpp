// Floating-point operations and bytes of each kernel of the step, counted from the code (docs/roofline.md derives
// every line). The one table that the kernel benchmarks (kernels_benchmark.cpp: their flops and bytes counters) and
// the report's roofline section (through the benchmark's JSON) use.
//
// Conventions (docs/roofline.md, "Counting rules"):
//  * flops: the additions, multiplications and divisions the code executes on its data types, a fused
//    multiply-add counted as 2; padded SIMD lanes of the grid records count (they take the same FMA slots);
//    comparisons, floor(), min/max and index arithmetic do not.
//  * bytes: each loop of the kernel reads and writes each element of the arrays it walks once (particle fields,
//    weights, DOF records): the traffic if nothing stayed in cache from the previous loop; a stencil's re-reads of
//    a DOF record hit the cache and are not counted. Writes count once (no write-allocate read), as in STREAM.
//  * A kernel has a particle part and a DOF part: per particle, and per DOF of the loop over the grid; the
//    grid update's and the remapped velocity's flops only on DOFs heavier than the mass threshold ("filled").
//    Per particle over a whole kernel: particle part + (DOFs of the loop / particles) × DOF part.
#pragma once

#include <array>
#include <string_view>

namespace wcbsmpm::roofline {

/// The kernels of a step, as the benchmarks time them.
enum class Kernel { weights, p2g, grid_update, g2p_remap, stress };

inline constexpr std::array<Kernel, 5> kernels = {Kernel::weights, Kernel::p2g, Kernel::grid_update, Kernel::g2p_remap,
                                                  Kernel::stress};

inline constexpr std::string_view name(Kernel k) {
  switch (k) {
    case Kernel::weights: return "weights";
    case Kernel::p2g: return "p2g";
    case Kernel::grid_update: return "grid_update";
    case Kernel::g2p_remap: return "g2p_remap";
    case Kernel::stress: return "stress";
  }
  return "";
}

/// A kernel's counts: per particle, per DOF of its grid loop (bytes) and per filled DOF (flops).
struct Counts {
  double flops_per_particle = 0.0;
  double bytes_per_particle = 0.0;
  double flops_per_filled_dof = 0.0;
  double bytes_per_dof = 0.0;

  /// Totals of one pass over n_particles particles and n_dofs DOFs, n_filled of them filled.
  constexpr double flops(double n_particles, double n_filled) const {
    return n_particles * flops_per_particle + n_filled * flops_per_filled_dof;
  }
  constexpr double bytes(double n_particles, double n_dofs) const {
    return n_particles * bytes_per_particle + n_dofs * bytes_per_dof;
  }
};

/// Sizes of the records the kernels walk (bytes), as the types in grid.hpp, weights.hpp, particles.hpp declare them.
template <int Dim, int Order>
struct Sizes {
  static constexpr int D = Dim;
  static constexpr int s = Order + 1;                // support per axis
  static constexpr int P = Dim == 2 ? 2 : 4;         // Grid::padded
  static constexpr double vec = 8.0 * D;             // Vec<Dim>
  static constexpr double mat = 8.0 * D * D;         // Mat<Dim>
  static constexpr double sums = 64.0;               // Grid::Sums, 8 doubles
  static constexpr double motion = 16.0 * P;         // Grid::Motion
  static constexpr double padded = 8.0 * P;          // Grid::Padded
  static constexpr int lanes = s <= 2 ? 2 : 4;       // SpanPolynomials::lanes (orders 1-3)
  // ParticleWeights: S and dS (Dim × lanes doubles each) and first (Dim ints), rounded up to 8 bytes.
  static constexpr double weights = 16.0 * D * lanes + 8.0 * ((4 * D + 7) / 8);
  static constexpr int rows = D == 2 ? s : s * s;     // stencil rows along x, s^(Dim-1)
  static constexpr int dofs = rows * s;               // stencil DOFs, s^Dim
};

template <int Dim, int Order>
constexpr Counts counts(Kernel k) {
  using Z = Sizes<Dim, Order>;
  constexpr int D = Z::D, s = Z::s, P = Z::P, q = Order;
  // Row factors of for_each_stencil_row in 3D: S_t (1 mul) and dS_t (2 mul); 2D none.
  constexpr double row_factors = D == 3 ? 3.0 : 0.0;
  switch (k) {
    case Kernel::weights: {
      // SpanPolynomials::evaluate per axis: locate 4 (two subtract-multiply pairs), then per function Horner's
      // value (q FMA) and slope (q - 1 FMA on the table's j c_j), 1 mul by the inverse span length: 4q - 1 (the
      // padding lanes' work not counted).
      return {D * (4.0 + s * (4.0 * q - 1.0)), Z::vec + Z::weights, 0.0, 0.0};
    }
    case Kernel::p2g: {
      // faces_touched 4 per axis; m v (D mul), sigma V (D² mul). On the record's two 4-lane halves, every order:
      // per row [m, mv]_row and along_x (4 mul each), across (4 mul; 3D also 4 FMA); per DOF the [m, mv] FMA and
      // the force's mul, FMA and subtraction (4 lanes each).
      const double setup = 4.0 * D + D + D * D;
      const double per_row = row_factors + 4.0 + 4.0 + (D == 3 ? 12.0 : 4.0);
      const double per_dof = 8.0 + 16.0;
      // Particle part: x, half size, v, m, sigma, V, weights read. DOF part: the clear (Sums, mv_bar, the faces
      // byte written) and the scatter (Sums read and written).
      return {setup + Z::rows * per_row + Z::dofs * per_dof,
              2.0 * Z::vec + Z::vec + 8.0 + Z::mat + 8.0 + Z::weights, 0.0, Z::sums + Z::padded + 1.0 + 2.0 * Z::sums};
    }
    case Kernel::grid_update: {
      // Filled DOF: a = f/m + g (D div, D add), v = mv/m + dt a (D div, D FMA): 5D. Sums read, Motion written.
      return {0.0, 0.0, 5.0 * D, Z::sums + Z::motion};
    }
    case Kernel::g2p_remap: {
      // interpolate_grid_motion: per DOF an FMA on the Motion record (2P lanes), per row one (+ S_t in 3D),
      // v += dt a and x += dt v (2 D FMA). scatter_remapped_momentum: m v (D mul), per row S_t mv (P mul, + S_t in
      // 3D), per DOF an FMA on P lanes. Gate (absent in the benchmark) and walls: comparisons only.
      const double g2p = (D == 3 ? 1.0 : 0.0) * Z::rows + Z::dofs * 2.0 * (2 * P) + Z::rows * 2.0 * (2 * P) + 4.0 * D;
      const double remap = D + Z::rows * (P + (D == 3 ? 1.0 : 0.0)) + Z::dofs * 2.0 * P;
      // Particle part: x and v read and written, half size (its x) and m read, weights read. DOF part: mv_bar
      // cleared (the benchmark's clear), Motion read, then remapped_velocity_on_grid: m read, mv_bar read, v_bar
      // written; P divisions per filled DOF.
      return {g2p + remap, 4.0 * Z::vec + 8.0 + 8.0 + Z::weights, static_cast<double>(P),
              Z::padded + Z::motion + 8.0 + 2.0 * Z::padded};
    }
    case Kernel::stress: {
      // velocity_gradient: per DOF two FMAs on P lanes, per row S_t and dS_t (3D) and D column FMAs on P lanes;
      // strain rate 2D²; density (D - 1 + 3), volume 1 div; Tait pressure 7 (eq. 16, gamma = 7 by squaring;
      // rho0 c²/gamma computed once); stress (eq. 15, lambda computed once) 5D² + D + 1.
      const double gradient = Z::dofs * 4.0 * P + Z::rows * (row_factors + 2.0 * P * D);
      const double rest = 2.0 * D * D + (D + 2.0) + 1.0 + 7.0 + 5.0 * D * D + D + 1.0;
      // Particle part: weights, rho (read and written), m read, V, pressure and sigma written. DOF part: v_bar read.
      return {gradient + rest, Z::weights + 16.0 + 8.0 + 8.0 + 8.0 + Z::mat, 0.0, Z::padded};
    }
  }
  return {};
}

/// A kernel's counts for a run-time dimension and order (the report and tests), q = 1..3.
inline Counts counts(int dim, int order, Kernel k) {
  if (dim == 2) {
    if (order == 1) return counts<2, 1>(k);
    if (order == 2) return counts<2, 2>(k);
    if (order == 3) return counts<2, 3>(k);
  } else if (dim == 3) {
    if (order == 1) return counts<3, 1>(k);
    if (order == 2) return counts<3, 2>(k);
    if (order == 3) return counts<3, 3>(k);
  }
  return {};
}

}  // namespace wcbsmpm::roofline
