// Layer 1: mathematical properties of the solver's B-spline basis (eqs. 1–3), orders 1–5, on five knot families.
//
// The evaluator under test is SpanPolynomials<q>, the one the solver's hot
// loop uses (TensorBasis). Agreement with the independent oracle and of the
// literal recursion cox_de_boor() is in bspline_evaluators_test.cpp.
#include "basis_test_support.hpp"
#include "bspline_oracle.hpp"
#include "knot_families.hpp"
#include "tolerances.hpp"
#include "wcbsmpm/bspline_basis.hpp"
#include "wcbsmpm/knot_vector.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace wcbsmpm::verification {
namespace {

namespace tol = tolerance;

template <class T>
class BSplineBasis : public ::testing::Test {};
TYPED_TEST_SUITE(BSplineBasis, BasisOrders, OrderName);

TYPED_TEST(BSplineBasis, PartitionOfUnity) {
  constexpr int q = TypeParam::value;
  for (const auto& family : all_families(q)) {
    SCOPED_TRACE(describe(family));
    const SpanPolynomials<q> basis(KnotVector(family.knots, q));
    for (const double x : sample_points(family)) {
      const auto d = fast_dense(basis, x);
      double sum = 0.0;
      for (const double s : d.S) sum += s;
      EXPECT_NEAR(sum, 1.0, tol::basis_value(q, family.shortest_span, family.scale)) << "x = " << x;
    }
  }
}

TYPED_TEST(BSplineBasis, NonNegative) {
  constexpr int q = TypeParam::value;
  for (const auto& family : all_families(q)) {
    SCOPED_TRACE(describe(family));
    const SpanPolynomials<q> basis(KnotVector(family.knots, q));
    for (const double x : sample_points(family))
      for (const double s : fast_dense(basis, x).S)
        EXPECT_GE(s, -tol::basis_value(q, family.shortest_span, family.scale)) << "x = " << x;
  }
}

// Inside span k (ξ_k < ξ < ξ_{k+1}) exactly the q+1 functions k−q … k are
// non-zero: the literal recursion gives exact zeros elsewhere and strictly
// positive values there, and the fast evaluator's stencil starts at k − q.
// At a knot, the stencil must contain every function that is non-zero there.
TYPED_TEST(BSplineBasis, LocalSupportIsTheQPlusOneFunctionsOfTheSpan) {
  constexpr int q = TypeParam::value;
  for (const auto& family : all_families(q)) {
    SCOPED_TRACE(describe(family));
    const KnotVector knots(family.knots, q);
    const SpanPolynomials<q> basis(knots);
    const auto oracle = BSplineOracle::from(family.knots, q);
    for (const double x : sample_points(family)) {
      const int k = knots.find_span(x);
      ASSERT_EQ(k, oracle.find_span(x)) << "x = " << x;
      const auto d = fast_dense(basis, x);
      if (is_knot(family, x)) {
        const auto exact = oracle.evaluate(x, 0);
        for (int i = 0; i < knots.n_basis(); ++i)
          if (exact.derivative[0][i] > tol::basis_value(q, family.shortest_span, family.scale)) {
            EXPECT_TRUE(i >= d.first && i <= d.first + q) << "function " << i << " missing at knot " << x;
          }
        continue;
      }
      EXPECT_EQ(d.first, k - q) << "x = " << x;
      for (int i = 0; i < knots.n_basis(); ++i) {
        const double s = cox_de_boor(knots, i, q, x).value;
        if (i >= k - q && i <= k) {
          EXPECT_GT(s, 0.0) << "function " << i << " at x = " << x;
        } else {
          EXPECT_EQ(s, 0.0) << "function " << i << " at x = " << x;
        }
      }
    }
  }
}

TYPED_TEST(BSplineBasis, DerivativesSumToZero) {
  constexpr int q = TypeParam::value;
  for (const auto& family : all_families(q)) {
    SCOPED_TRACE(describe(family));
    const SpanPolynomials<q> basis(KnotVector(family.knots, q));
    for (const double x : sample_points(family)) {
      double sum = 0.0;
      for (const double ds : fast_dense(basis, x).dS) sum += ds;
      EXPECT_NEAR(sum, 0.0, tol::basis_derivative(q, family.shortest_span, family.scale)) << "x = " << x;
    }
  }
}

// dS/dξ against (S(ξ+δ) − S(ξ−δ))/(2δ) at points whose ±δ neighbourhood
// lies inside one span (the derivative is a polynomial there).
TYPED_TEST(BSplineBasis, DerivativeMatchesCentralDifference) {
  constexpr int q = TypeParam::value;
  for (const auto& family : all_families(q)) {
    SCOPED_TRACE(describe(family));
    const SpanPolynomials<q> basis(KnotVector(family.knots, q));
    const double h = family.shortest_span;
    const double delta = tol::central_difference_step * h;
    const double bound = tol::central_difference(q, h, family.scale, delta);
    int n_checked = 0;
    for (const double x : sample_points(family)) {
      if (distance_to_knot(family, x) <= 2.0 * delta) continue;
      const auto d = fast_dense(basis, x), plus = fast_dense(basis, x + delta), minus = fast_dense(basis, x - delta);
      for (std::size_t i = 0; i < d.S.size(); ++i)
        EXPECT_NEAR(d.dS[i], (plus.S[i] - minus.S[i]) / (2.0 * delta), bound) << "function " << i << ", x = " << x;
      ++n_checked;
    }
    EXPECT_GT(n_checked, 100);  // the filter must leave the random points
  }
}

// Derivative d (d ≤ q) of the solver's span polynomials, basis function
// first + r, at the local coordinate t ∈ {0, 1} of a span of length len.
template <int q>
double span_derivative(const SpanPolynomials<q>& basis, int first, int r, int d, double t, double len) {
  const auto c = basis.coefficients(first)[static_cast<std::size_t>(r)];
  double value = 0.0;
  for (int j = q; j >= d; --j) {
    double falling = 1.0;  // j!/(j−d)!
    for (int m = 0; m < d; ++m) falling *= (j - m);
    value = value * t + falling * c[static_cast<std::size_t>(j)];
  }
  return value / std::pow(len, d);
}

// At an interior knot of multiplicity m the basis is C^(q−m): the jumps of
// derivatives 0 … q−m vanish, and the jump of derivative q−m+1 does not
// (and equals the oracle's). m = 1 (C^(q−1), the paper's smoothness across
// cells) on every family; m = 2 on the repeated-knot family.
TYPED_TEST(BSplineBasis, ContinuityIsQMinusMultiplicityAcrossInteriorKnots) {
  constexpr int q = TypeParam::value;
  for (const auto& family : all_families(q)) {
    SCOPED_TRACE(describe(family));
    const KnotVector knots(family.knots, q);
    const SpanPolynomials<q> basis(knots);
    const auto oracle = BSplineOracle::from(family.knots, q);
    const double h = family.shortest_span;
    const int n = knots.n_basis();
    for (int j = q + 1; j < n; ++j) {
      const double u = knots.knot(j);
      if (knots.knot(j - 1) == u) continue;  // visit each distinct knot once, at its first copy
      const int m = static_cast<int>(std::count(family.knots.begin(), family.knots.end(), u));
      const int kl = j - 1, kr = j + m - 1;  // the non-empty spans ending and starting at u
      const double len_l = u - knots.knot(kl), len_r = knots.knot(kr + 1) - u;
      SCOPED_TRACE("knot " + std::to_string(u) + ", multiplicity " + std::to_string(m));
      const auto oracle_l = oracle.span_derivatives(kl, u, std::min(q, q - m + 1));
      const auto oracle_r = oracle.span_derivatives(kr, u, std::min(q, q - m + 1));
      for (int d = 0; d <= q - m + 1 && d <= q; ++d) {
        std::vector<double> jump(static_cast<std::size_t>(n), 0.0), exact(static_cast<std::size_t>(n), 0.0);
        for (int r = 0; r <= q; ++r) {
          jump[static_cast<std::size_t>(kr - q + r)] += span_derivative(basis, kr - q, r, d, 0.0, len_r);
          jump[static_cast<std::size_t>(kl - q + r)] -= span_derivative(basis, kl - q, r, d, 1.0, len_l);
          exact[static_cast<std::size_t>(kr - q + r)] += static_cast<double>(oracle_r[d][r]);
          exact[static_cast<std::size_t>(kl - q + r)] -= static_cast<double>(oracle_l[d][r]);
        }
        const double round_off = tol::basis_higher_derivative(q, d, h);
        double largest = 0.0;
        for (int i = 0; i < n; ++i) {
          const auto I = static_cast<std::size_t>(i);
          largest = std::max(largest, std::abs(jump[I]));
          if (d <= q - m) {
            EXPECT_NEAR(jump[I], 0.0, round_off) << "derivative " << d << " of function " << i << " jumps";
          } else {
            EXPECT_NEAR(jump[I], exact[I], round_off) << "jump of derivative " << d << " of function " << i;
          }
        }
        if (d == q - m + 1) {
          EXPECT_GT(largest, tol::nonvanishing_factor * round_off) << "derivative " << d << " should jump";
        }
      }
    }
  }
}

// Σ ξ*_i S_i(ξ) = ξ and Σ ξ*_i dS_i/dξ = 1 with the Greville abscissae, on
// the whole range: the spans next to the ends (walls) are sampled densely,
// since that is where using grid-node positions instead of ξ*_i breaks.
TYPED_TEST(BSplineBasis, GrevilleAbscissaeReproduceLinearFunctions) {
  constexpr int q = TypeParam::value;
  for (const auto& family : all_families(q)) {
    SCOPED_TRACE(describe(family));
    const KnotVector knots(family.knots, q);
    const SpanPolynomials<q> basis(knots);
    const auto oracle = BSplineOracle::from(family.knots, q);
    const double scale = std::max(std::abs(knots.front()), std::abs(knots.back()));
    for (int i = 0; i < knots.n_basis(); ++i)
      EXPECT_NEAR(knots.greville(i), static_cast<double>(oracle.greville(i)), q * tol::eps * scale) << "ξ*_" << i;
    for (const double x : sample_points(family)) {
      const auto d = fast_dense(basis, x);
      double value = 0.0, slope = 0.0;
      for (int i = 0; i < knots.n_basis(); ++i) {
        value += knots.greville(i) * d.S[static_cast<std::size_t>(i)];
        slope += knots.greville(i) * d.dS[static_cast<std::size_t>(i)];
      }
      // The sums are exact at the point the evaluator saw, which is within
      // abscissa round-off of x; the rest is arithmetic on q+1 terms of size ≤ scale.
      EXPECT_NEAR(value, x, (q + 1) * tol::basis_arithmetic(q) * scale + tol::abscissa(scale)) << "x = " << x;
      EXPECT_NEAR(slope, 1.0, (q + 1) * tol::basis_arithmetic(q) * q / family.shortest_span * scale) << "x = " << x;
    }
  }
}

// ∫ S_i dξ = (ξ_{i+q+1} − ξ_i)/(q+1), by 3-point Gauss–Legendre on every
// span (exact for the degree ≤ 5 pieces), for the functions whose support
// lies in the range.
TYPED_TEST(BSplineBasis, IntegralIsSupportLengthOverOrderPlusOne) {
  constexpr int q = TypeParam::value;
  const double gauss_x[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, gauss_w[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  for (const auto& family : all_families(q)) {
    SCOPED_TRACE(describe(family));
    const KnotVector knots(family.knots, q);
    const SpanPolynomials<q> basis(knots);
    const int n = knots.n_basis();
    std::vector<double> integral(static_cast<std::size_t>(n), 0.0);
    for (int k = q; k < n; ++k) {
      const double a = knots.knot(k), b = knots.knot(k + 1);
      if (b == a) continue;
      for (int g = 0; g < 3; ++g) {
        const auto d = fast_dense(basis, 0.5 * (a + b) + 0.5 * (b - a) * gauss_x[g]);
        for (int i = 0; i < n; ++i)
          integral[static_cast<std::size_t>(i)] += 0.5 * (b - a) * gauss_w[g] * d.S[static_cast<std::size_t>(i)];
      }
    }
    for (int i = 0; i < n; ++i) {
      if (knots.knot(i) < knots.front() || knots.knot(i + q + 1) > knots.back()) continue;  // support leaves the range
      const double support = knots.knot(i + q + 1) - knots.knot(i);
      EXPECT_NEAR(integral[static_cast<std::size_t>(i)], support / (q + 1),
                  tol::basis_value(q, family.shortest_span, family.scale) * support)
          << "function " << i;
    }
  }
}

// On a knot vector symmetric about the middle of its range,
// S_i(ξ) = S_{n−1−i}(a + b − ξ) and dS_i(ξ) = −dS_{n−1−i}(a + b − ξ).
TYPED_TEST(BSplineBasis, SymmetricKnotsGiveMirroredBasis) {
  constexpr int q = TypeParam::value;
  for (const auto& family : {open_uniform_family(q), symmetric_nonuniform_family(q)}) {
    SCOPED_TRACE(describe(family));
    const KnotVector knots(family.knots, q);
    const SpanPolynomials<q> basis(knots);
    const double ab = knots.front() + knots.back(), h = family.shortest_span;
    // Mirroring ξ and the knots in floating point moves points by ≤ 2ε(|a|+|b|).
    const double shift = 2.0 * tol::eps * (std::abs(knots.front()) + std::abs(knots.back()));
    const double value_bound =
        2.0 * tol::basis_value(q, family.shortest_span, family.scale) + tol::derivative_bound(q, 1, h) * shift;
    const double slope_bound = 2.0 * tol::basis_derivative(q, h, family.scale) + tol::derivative_bound(q, 2, h) * shift;
    const int n = knots.n_basis();
    for (const double x : sample_points(family)) {
      const auto d = fast_dense(basis, x), mirror = fast_dense(basis, ab - x);
      const bool smooth_here = distance_to_knot(family, x) > 1e-9 * h;  // dS is one-sided at knots for q = 1
      for (int i = 0; i < n; ++i) {
        const auto I = static_cast<std::size_t>(i), J = static_cast<std::size_t>(n - 1 - i);
        EXPECT_NEAR(d.S[I], mirror.S[J], value_bound) << "function " << i << ", x = " << x;
        if (smooth_here) {
          EXPECT_NEAR(d.dS[I], -mirror.dS[J], slope_bound) << "function " << i << ", x = " << x;
        }
      }
    }
  }
}

// Clamped vectors interpolate at the ends: S_0(a) = S_{n−1}(b) = 1, every
// other function 0; the end slopes are ∓q/h of the end span.
TYPED_TEST(BSplineBasis, ClampedEndValuesAreOneAndEndSlopesAreQOverH) {
  constexpr int q = TypeParam::value;
  for (const auto& family : all_families(q)) {
    if (!family.clamped) continue;
    SCOPED_TRACE(describe(family));
    const KnotVector knots(family.knots, q);
    const SpanPolynomials<q> basis(knots);
    const int n = knots.n_basis();
    const double h_front = knots.knot(q + 1) - knots.knot(q), h_back = knots.knot(n) - knots.knot(n - 1);
    const double slope_bound = tol::basis_derivative(q, family.shortest_span, family.scale);
    const auto left = fast_dense(basis, knots.front()), right = fast_dense(basis, knots.back());
    for (int i = 0; i < n; ++i) {
      const auto I = static_cast<std::size_t>(i);
      EXPECT_NEAR(left.S[I], i == 0 ? 1.0 : 0.0, tol::basis_value(q, family.shortest_span, family.scale))
          << "S_" << i << "(a)";
      EXPECT_NEAR(right.S[I], i == n - 1 ? 1.0 : 0.0, tol::basis_value(q, family.shortest_span, family.scale))
          << "S_" << i << "(b)";
      const double left_slope = i == 0 ? -q / h_front : (i == 1 ? q / h_front : 0.0);
      const double right_slope = i == n - 1 ? q / h_back : (i == n - 2 ? -q / h_back : 0.0);
      EXPECT_NEAR(left.dS[I], left_slope, slope_bound) << "dS_" << i << "(a)";
      EXPECT_NEAR(right.dS[I], right_slope, slope_bound) << "dS_" << i << "(b)";
    }
  }
}

// At the right end b of any vector (clamped or not) the value is the limit
// from inside the range (the last span closed on the right), the oracle's
// last-span polynomial at b; likewise at the left end a.
TYPED_TEST(BSplineBasis, EndPointsTakeTheLimitFromInsideTheRange) {
  constexpr int q = TypeParam::value;
  for (const auto& family : all_families(q)) {
    SCOPED_TRACE(describe(family));
    const KnotVector knots(family.knots, q);
    const SpanPolynomials<q> basis(knots);
    const auto oracle = BSplineOracle::from(family.knots, q);
    const int n = knots.n_basis();
    for (const double x : {knots.front(), knots.back()}) {
      const int k = x == knots.back() ? oracle.find_span(oracle.back()) : oracle.find_span(oracle.front());
      const auto exact = oracle.span_derivatives(k, x, 1);
      const auto d = fast_dense(basis, x);
      for (int i = 0; i < n; ++i) {
        const int r = i - (k - q);
        const double s = (r >= 0 && r <= q) ? static_cast<double>(exact[0][r]) : 0.0;
        const double ds = (r >= 0 && r <= q) ? static_cast<double>(exact[1][r]) : 0.0;
        EXPECT_NEAR(d.S[static_cast<std::size_t>(i)], s, tol::basis_value(q, family.shortest_span, family.scale))
            << "S_" << i << "(" << x << ")";
        EXPECT_NEAR(d.dS[static_cast<std::size_t>(i)], ds, tol::basis_derivative(q, family.shortest_span, family.scale))
            << "dS_" << i << "(" << x << ")";
      }
    }
  }
}

}  // namespace
}  // namespace wcbsmpm::verification
