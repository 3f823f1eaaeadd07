// B-spline basis values and first derivatives (paper eqs. 1–3).
//
// Two evaluators of the same functions:
//  * cox_de_boor(): the reference, the literal recursion of eqs. 1–3 for one
//    basis function at one point, any order, 0/0 = 0;
//  * SpanPolynomials<Order>: the hot-loop evaluator. On each knot span the
//    q+1 non-zero basis functions are polynomials of degree q; their
//    coefficients are built once from the same recursion (applied to
//    polynomials instead of numbers) and evaluated by Horner's rule, with no
//    division and no branch. It is tested equal to an independent oracle.
#pragma once

#include "wcbsmpm/knot_vector.hpp"
#include "wcbsmpm/lanes.hpp"

#include <array>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace wcbsmpm {

/// Value and first derivative of one basis function.
struct BasisValue {
  double value;
  double derivative;
};

/// S_{i,q}(ξ) and dS_{i,q}/dξ by the Cox–de Boor recursion (eqs. 1–3), with
/// 0/0 = 0 and the last non-empty span closed on the right. The reference
/// evaluator: exponential cost in q, not for the hot loop.
BasisValue cox_de_boor(const KnotVector& knots, int i, int q, double xi);

/// Coefficients, per span, of the q+1 non-zero basis functions as
/// polynomials in the local coordinate t = (ξ − ξ_k) / (ξ_{k+1} − ξ_k) ∈ [0,1].
template <int Order>
class SpanPolynomials {
 public:
  static constexpr int support = Order + 1;  ///< non-zero functions per span
  /// support rounded up to a vector's lanes (2, 4 or 8): the functions of a
  /// span are evaluated side by side, one lane each, the lanes past support 0.
  static constexpr int lanes = support <= 2 ? 2 : support <= 4 ? 4 : 8;
  /// Values or derivatives of a span's functions, padded to lanes.
  using Values = std::array<double, lanes>;
  /// coefficients[r][j]: coefficient of t^j of basis function (first + r).
  using Coefficients = std::array<std::array<double, Order + 1>, Order + 1>;

  explicit SpanPolynomials(const KnotVector& knots);

  const KnotVector& knots() const { return knots_; }

  /// Values S[r] and derivatives dS[r] (per unit ξ) of the basis functions
  /// first, …, first+Order at ξ, 0 in the lanes past them; returns first.
  /// Cost: one span lookup and 2q − 1 multiply-adds and one multiply, each on
  /// all the functions at once (lane r: function r, Horner's rule as it is
  /// written for one function, so the same doubles).
  int evaluate(double xi, Values& S, Values& dS) const {
    int k;
    double t;
    locate(xi, k, t);
    const Span& span = spans_[static_cast<std::size_t>(k)];
    Lanes<lanes> value, slope, c;
    load_lanes(value, span.value[Order].data());
    for (int j = Order - 1; j >= 0; --j) {
      load_lanes(c, span.value[static_cast<std::size_t>(j)].data());
      value = value * t + c;
    }
    load_lanes(slope, span.slope[Order - 1].data());
    for (int j = Order - 2; j >= 0; --j) {
      load_lanes(c, span.slope[static_cast<std::size_t>(j)].data());
      slope = slope * t + c;
    }
    slope *= span.inverse_length;
    store_lanes(S.data(), value);
    store_lanes(dS.data(), slope);
    return k;  // the first non-zero DOF
  }

  /// Polynomial coefficients on the span whose first non-zero function is
  /// `first` (for tests), read from the evaluator's table.
  Coefficients coefficients(int first) const {
    const Span& span = spans_[static_cast<std::size_t>(first)];
    Coefficients c;
    for (std::size_t r = 0; r <= Order; ++r)
      for (std::size_t j = 0; j <= Order; ++j) c[r][j] = span.value[j][r];
    return c;
  }

 private:
  struct Span {
    // Lane r function r: value[j] holds the coefficients of t^j, slope[j]
    // those of t^j in the derivative, (j+1)·value[j+1] (the products Horner's
    // rule for the slope forms, exact or rounded as it rounds them).
    std::array<Values, Order + 1> value;
    std::array<Values, Order> slope;
    double inverse_length;
  };

  // Span lookup: first non-zero DOF and local coordinate. O(1) on the
  // uniform interior (the solver's case), binary search otherwise.
  void locate(double xi, int& first, double& t) const {
    if (uniform_) {
      const double u = (xi - origin_) * inverse_spacing_;
      const double cell = std::floor(u);
      first = static_cast<int>(cell);
      if (first < 0) first = 0;
      if (first > last_) first = last_;
      // floor() of the scaled coordinate can land one cell off exactly on a
      // grid line; the knots decide (span k holds ξ_k ≤ ξ < ξ_{k+1}).
      if (first < last_ && xi >= knots_.knot(first + Order + 1)) ++first;
      else if (first > 0 && xi < knots_.knot(first + Order)) --first;
      t = (xi - knots_.knot(first + Order)) * inverse_spacing_;
    } else {
      const int k = knots_.find_span(xi);
      first = k - Order;
      t = (xi - knots_.knot(k)) * spans_[static_cast<std::size_t>(first)].inverse_length;
    }
  }

  KnotVector knots_;
  std::vector<Span> spans_;  // indexed by the first non-zero DOF of the span
  bool uniform_ = false;     // all non-empty spans of equal length
  double origin_ = 0.0;
  double inverse_spacing_ = 0.0;
  int last_ = 0;
};

}  // namespace wcbsmpm
