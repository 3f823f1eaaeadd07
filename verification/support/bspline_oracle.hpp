// An independent B-spline oracle: de Boor's triangular algorithm in long double, for checking the solver's evaluators.
//
// Written from Piegl & Tiller, "The NURBS Book", 2nd ed., Algorithms A2.1
// (span), A2.2 (non-zero basis functions) and A2.3 (their derivatives). It
// shares no code and no algorithm with solver/src/bspline_basis.cpp (which
// uses the literal global recursion and per-span polynomial coefficients),
// and works in 80-bit extended precision, so its values are ~2000× more
// accurate than the double results they are compared with.
#pragma once

#include <cassert>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace wcbsmpm::verification {

/// All basis functions of one knot vector and their derivatives at one point,
/// densely: derivative[d][i] is d^d S_i / dξ^d (units 1/length^d).
struct DenseBasis {
  int span = 0;                                      ///< knot span k used, ξ_k ≤ ξ < ξ_{k+1}
  std::vector<std::vector<long double>> derivative;  ///< [order of derivative][basis index]
};

/// B-splines of order (degree) q on a non-decreasing knot vector ξ_0 … ξ_{m},
/// n = m − q basis functions, basis i supported on [ξ_i, ξ_{i+q+1}). The
/// parametric range is [ξ_q, ξ_n]; its last non-empty span is closed on the
/// right.
class BSplineOracle {
 public:
  BSplineOracle(std::vector<long double> knots, int order) : U_(std::move(knots)), p_(order) {
    if (p_ < 0 || static_cast<int>(U_.size()) < 2 * p_ + 2) throw std::invalid_argument("BSplineOracle: bad knots");
    for (std::size_t j = 1; j < U_.size(); ++j)
      if (U_[j] < U_[j - 1]) throw std::invalid_argument("BSplineOracle: knots decrease");
  }

  /// Build from double knots (copied exactly).
  static BSplineOracle from(const std::vector<double>& knots, int order) {
    return BSplineOracle(std::vector<long double>(knots.begin(), knots.end()), order);
  }

  int order() const { return p_; }
  int n_basis() const { return static_cast<int>(U_.size()) - p_ - 1; }
  long double knot(int j) const { return U_[static_cast<std::size_t>(j)]; }
  long double front() const { return knot(p_); }
  long double back() const { return knot(n_basis()); }

  /// The non-empty span k (ξ_k < ξ_{k+1}, q ≤ k < n) with ξ_k ≤ x < ξ_{k+1};
  /// x at or beyond the right end gives the last non-empty span, x at or
  /// before the left end the first. A plain linear scan (A2.1 uses bisection;
  /// the scan is simpler to read and exact).
  int find_span(long double x) const {
    const int n = n_basis();
    int k = -1;
    for (int j = p_; j < n; ++j)
      if (knot(j) < knot(j + 1) && knot(j) <= x) k = j;
    if (k < 0)  // x before the range: first non-empty span
      for (int j = p_; j < n && k < 0; ++j)
        if (knot(j) < knot(j + 1)) k = j;
    return k;
  }

  /// Greville abscissa ξ*_i = (ξ_{i+1} + … + ξ_{i+q})/q.
  long double greville(int i) const {
    long double s = 0.0L;
    for (int j = 1; j <= p_; ++j) s += knot(i + j);
    return s / p_;
  }

  /// Derivatives 0…n_derivatives (n_derivatives ≤ q) of the q+1 functions
  /// k−q … k that are non-zero on span k, evaluated with span k's
  /// polynomials at x (A2.3). x need not lie in the span: evaluating span k
  /// at ξ_{k+1} gives the left limits there, which the continuity tests use.
  /// Result [d][r] belongs to basis function k − q + r.
  std::vector<std::vector<long double>> span_derivatives(int k, long double x, int n_derivatives) const {
    const int p = p_;
    assert(n_derivatives >= 0 && n_derivatives <= p);
    assert(knot(k) < knot(k + 1));
    const auto P = static_cast<std::size_t>(p + 1);
    // ndu: upper triangle = basis functions of degree 0…p, lower = knot differences.
    std::vector<std::vector<long double>> ndu(P, std::vector<long double>(P, 0.0L));
    std::vector<long double> left(P, 0.0L), right(P, 0.0L);
    ndu[0][0] = 1.0L;
    for (int j = 1; j <= p; ++j) {
      left[j] = x - knot(k + 1 - j);
      right[j] = knot(k + j) - x;
      long double saved = 0.0L;
      for (int r = 0; r < j; ++r) {
        ndu[j][r] = right[r + 1] + left[j - r];  // = ξ_{k+r+1} − ξ_{k+1−j+r}, contains span k: > 0
        const long double temp = ndu[r][j - 1] / ndu[j][r];
        ndu[r][j] = saved + right[r + 1] * temp;
        saved = left[j - r] * temp;
      }
      ndu[j][j] = saved;
    }
    const auto D = static_cast<std::size_t>(n_derivatives + 1);
    std::vector<std::vector<long double>> ders(D, std::vector<long double>(P, 0.0L));
    for (int r = 0; r <= p; ++r) ders[0][r] = ndu[r][p];
    // Derivatives: the coefficients a_{k,j} of A2.3, two rows alternating.
    std::vector<std::vector<long double>> a(2, std::vector<long double>(P, 0.0L));
    for (int r = 0; r <= p; ++r) {
      int s1 = 0, s2 = 1;
      a[0][0] = 1.0L;
      for (int d = 1; d <= n_derivatives; ++d) {
        long double sum = 0.0L;
        const int rk = r - d, pk = p - d;
        if (r >= d) {
          a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
          sum = a[s2][0] * ndu[rk][pk];
        }
        const int j1 = rk >= -1 ? 1 : -rk;
        const int j2 = (r - 1 <= pk) ? d - 1 : p - r;
        for (int j = j1; j <= j2; ++j) {
          a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
          sum += a[s2][j] * ndu[rk + j][pk];
        }
        if (r <= pk) {
          a[s2][d] = -a[s1][d - 1] / ndu[pk + 1][r];
          sum += a[s2][d] * ndu[r][pk];
        }
        ders[d][r] = sum;
        std::swap(s1, s2);
      }
    }
    long double factor = p;  // p!/(p−d)!
    for (int d = 1; d <= n_derivatives; ++d) {
      for (int r = 0; r <= p; ++r) ders[d][r] *= factor;
      factor *= (p - d);
    }
    return ders;
  }

  /// Every basis function and its derivatives 0…n_derivatives at x, on the
  /// span find_span(x) (right-continuous; closed at the right end).
  DenseBasis evaluate(long double x, int n_derivatives = 1) const {
    DenseBasis out;
    out.span = find_span(x);
    const auto local = span_derivatives(out.span, x, n_derivatives);
    out.derivative.assign(static_cast<std::size_t>(n_derivatives + 1),
                          std::vector<long double>(static_cast<std::size_t>(n_basis()), 0.0L));
    for (int d = 0; d <= n_derivatives; ++d)
      for (int r = 0; r <= p_; ++r) out.derivative[d][out.span - p_ + r] = local[d][r];
    return out;
  }

 private:
  std::vector<long double> U_;
  int p_;
};

}  // namespace wcbsmpm::verification
