// Helpers of the basis tests: orders as gtest types, and the solver's evaluators expanded to dense vectors.
#pragma once

#include "knot_families.hpp"
#include "wcbsmpm/bspline_basis.hpp"
#include "wcbsmpm/knot_vector.hpp"

#include <gtest/gtest.h>

#include <array>
#include <string>
#include <type_traits>
#include <vector>

namespace wcbsmpm::verification {

/// The B-spline orders every basis property is checked for (SPEC: q ≥ 1, 1–5 compiled in).
using BasisOrders =
    ::testing::Types<std::integral_constant<int, 1>, std::integral_constant<int, 2>, std::integral_constant<int, 3>,
                     std::integral_constant<int, 4>, std::integral_constant<int, 5>>;

/// Test names "q1" … "q5".
struct OrderName {
  template <class T>
  static std::string GetName(int) {
    static_assert(T::value >= 1 && T::value <= 9);
    return {'q', static_cast<char>('0' + T::value)};  // (not "q" + to_string: GCC 12 -Wrestrict false positive)
  }
};

/// Values and derivatives of every basis function at one point.
struct DenseValues {
  int first = 0;           ///< first DOF of the stencil the evaluator chose
  std::vector<double> S;   ///< S_i(ξ), i = 0 … n−1
  std::vector<double> dS;  ///< dS_i/dξ (1/length)
};

/// The fast evaluator (SpanPolynomials::evaluate) at x, zero outside its stencil.
template <int Order>
DenseValues fast_dense(const SpanPolynomials<Order>& basis, double x) {
  typename SpanPolynomials<Order>::Values S{}, dS{};
  DenseValues out;
  out.first = basis.evaluate(x, S, dS);
  out.S.assign(static_cast<std::size_t>(basis.knots().n_basis()), 0.0);
  out.dS = out.S;
  for (int r = 0; r <= Order; ++r) {
    out.S[static_cast<std::size_t>(out.first + r)] = S[static_cast<std::size_t>(r)];
    out.dS[static_cast<std::size_t>(out.first + r)] = dS[static_cast<std::size_t>(r)];
  }
  return out;
}

/// Trace line naming the knot family, order and seed (gtest prints it only on failure).
inline std::string describe(const KnotFamily& family) {
  return family.name + ", q = " + std::to_string(family.order) + ", seed " + std::to_string(unit_test_seed);
}

/// Whether x is a knot of the family (to exclude knots where a property is one-sided).
inline bool is_knot(const KnotFamily& family, double x) {
  for (const double k : family.knots)
    if (k == x) return true;
  return false;
}

/// Distance from x to the nearest knot.
inline double distance_to_knot(const KnotFamily& family, double x) {
  double d = 1e300;
  for (const double k : family.knots) d = std::min(d, std::abs(k - x));
  return d;
}

}  // namespace wcbsmpm::verification
