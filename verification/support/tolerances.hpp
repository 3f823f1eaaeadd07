// Named tolerances of the basis (unit) and single-particle transfer tests, each with its justification.
//
// Convention (deal.II numdiff, MOOSE CSVDiff): |actual − expected| ≤ abs + rel·|expected|.
// Exact identities get round-off bounds derived from the operation count of
// the code under test; discretisation checks get an error model. The
// measured worst cases (verification/unit/README.md, verification/transfer/
// README.md) sit 3–500× below these bounds, which are all ≲ 1e-11 of the
// quantity's scale, so a real defect cannot hide under them.
#pragma once

#include <cmath>
#include <limits>

namespace wcbsmpm::verification::tolerance {

/// Unit round-off of double, 2.2e-16.
inline constexpr double eps = std::numeric_limits<double>::epsilon();

/// Round-off of the long double oracle (bspline_oracle.hpp) for q ≤ 3: a few
/// dozen roundings of O(1) terms in the triangular table, ε_ld = 1.1e-19.
inline constexpr double oracle_value = 64.0 * static_cast<double>(std::numeric_limits<long double>::epsilon());

/// |a − e| ≤ abs + rel·|e|.
struct Tolerance {
  double abs = 0.0;
  double rel = 0.0;
  /// The allowed deviation from the expected value e.
  double bound(double e) const { return abs + rel * std::abs(e); }
};

/// Arithmetic round-off of one double B-spline value S ∈ [0, 1] of order q
/// (and of a partition-of-unity sum): the fast evaluator builds degree-q
/// coefficients by q levels of the recursion and sums them by Horner's rule,
/// ≤ 2(q+1)² roundings of terms of size O(1) (knot ratios ≤ 3 in the test
/// vectors); 4(q+1)²ε is that count with a factor 2 of margin.
constexpr double basis_arithmetic(int q) { return 4.0 * (q + 1) * (q + 1) * eps; }

/// Bound on |d^d S/dξ^d| of any B-spline of order q (d ≤ q): each derivative
/// of the Cox–de Boor recursion (eq. 3) multiplies by at most 2(q−j)/h_min,
/// so |S^(d)| ≤ (2q/h_min)^d. Used to scale round-off and truncation bounds.
inline double derivative_bound(int q, int d, double h_min) { return std::pow(2.0 * q / h_min, d); }

/// Abscissa round-off: the fast evaluator's O(1) span lookup forms
/// t = (ξ − a)/h − cell, and the knots L·(i/N) are themselves rounded, so the
/// point it evaluates may differ from ξ (relative to the knots) by
/// ≤ 4ε·scale, scale = max(|a|, |b|) of the range.
inline double abscissa(double scale) { return 4.0 * eps * scale; }

/// Round-off of one value S: arithmetic plus the abscissa error times |S'|.
inline double basis_value(int q, double h_min, double scale) {
  return basis_arithmetic(q) + derivative_bound(q, 1, h_min) * abscissa(scale);
}

/// Round-off of a first derivative dS/dξ (1/length): the arithmetic bound
/// scaled by the derivative's natural size q/h_min, plus the abscissa error
/// times |S''|.
inline double basis_derivative(int q, double h_min, double scale) {
  return basis_arithmetic(q) * q / h_min + derivative_bound(q, 2, h_min) * abscissa(scale);
}

/// Round-off of the d-th derivative obtained from the per-span polynomial
/// coefficients (continuity test, no span lookup): arithmetic bound times the
/// size of that derivative.
inline double basis_higher_derivative(int q, int d, double h_min) {
  return basis_arithmetic(q) * derivative_bound(q, d, h_min);
}

/// A derivative jump "does not vanish" when it exceeds its round-off bound by
/// this factor: far from noise, yet far below the smallest true jump of the
/// test vectors (≳ 1e-2 of the derivative scale).
inline constexpr double nonvanishing_factor = 1.0e4;

/// Central-difference step as a fraction of h_min: small enough that the
/// truncation bound below is ~1e-7 of the derivative scale, large enough that
/// cancellation (basis_value/δ) stays ≲ 1e-9.
inline constexpr double central_difference_step = 1.0e-4;

/// Error model of (S(ξ+δ) − S(ξ−δ))/(2δ) − S'(ξ) on one polynomial span:
/// truncation δ²/6·max|S'''| plus the round-off of the two values divided
/// by 2δ (and both evaluators' derivative round-off).
inline double central_difference(int q, double h_min, double scale, double delta) {
  return delta * delta / 6.0 * derivative_bound(q, 3, h_min) + basis_value(q, h_min, scale) / delta +
         2.0 * basis_derivative(q, h_min, scale);
}

/// Round-off of a sum over the (q+1)^dim DOFs of a particle's stencil of
/// tensor-product weights (relative to the particle quantity transferred):
/// the product of dim per-axis values (dim·basis_value) plus the
/// accumulation of (q+1)^dim terms, ×2 margin.
inline double stencil_sum(int q, int dim) { return 2.0 * (dim * basis_arithmetic(q) + std::pow(q + 1, dim) * eps); }

/// Round-off of a stencil sum of gradient terms ∇S_Ip·c (|∇S| ≤ 2q/h_min),
/// relative to |c|: Σ_I ∇S_Ip = 0, Σ_I f_I = 0 (units 1/length).
inline double stencil_gradient_sum(int q, int dim, double h_min) {
  return stencil_sum(q, dim) * derivative_bound(q, 1, h_min);
}

/// Linear reproduction Σ_I S_Ip ξ*_I = x_p (m), relative to the coefficients
/// of the linear field: the sum is exact at the point the evaluator saw
/// (abscissa round-off) up to stencil round-off of terms of size ≤ scale.
inline double linear_reproduction(int q, int dim, double scale) {
  return stencil_sum(q, dim) * scale + abscissa(scale);
}

/// Σ_I ξ*_I ⊗ ∇S_Ip = identity (the discrete virtual-work / gradient
/// identity): terms of size ≤ scale·2q/h_min, exact at any point.
inline double gradient_moment(int q, int dim, double h_min, double scale) {
  return stencil_gradient_sum(q, dim, h_min) * scale;
}

/// Deviation of n explicit steps of a single particle from its exact
/// discrete trajectory (free fall): each step adds the round-off of
/// x += Δt·v (relative stencil round-off of Δt·v_max, and ε·x_max) and of
/// v += Δt·g; the velocity error then integrates into x over the remaining
/// steps (n²/2 of them).
inline double discrete_trajectory(int q, int dim, int n, double dt, double v_max, double x_max, double g) {
  const double s = stencil_sum(q, dim);
  const double dv = n * (dt * g * s + eps * v_max);
  return n * (dt * v_max * s + eps * x_max) + 0.5 * n * dt * dv;
}

}  // namespace wcbsmpm::verification::tolerance
