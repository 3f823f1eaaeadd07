// Cox–de Boor reference evaluator and the per-span polynomial tables.
#include "wcbsmpm/bspline_basis.hpp"

#include <cmath>

namespace wcbsmpm {
namespace {

// a / b with the B-spline convention 0/0 = 0 (a vanishing knot difference
// always multiplies a basis function that vanishes identically).
double ratio(double a, double b) { return b == 0.0 ? 0.0 : a / b; }

// Degree-0 function of eq. 1, the last non-empty span closed on the right.
double degree_zero(const KnotVector& knots, int i, double xi) {
  const double lo = knots.knot(i), hi = knots.knot(i + 1);
  if (lo == hi) return 0.0;
  // ξ = back(): only the last non-empty span counts (also for unclamped ends).
  if (xi == knots.back()) return i == knots.find_span(xi) ? 1.0 : 0.0;
  if (lo <= xi && xi < hi) return 1.0;
  return 0.0;
}

double value(const KnotVector& knots, int i, int q, double xi) {
  if (q == 0) return degree_zero(knots, i, xi);
  const double a = ratio(xi - knots.knot(i), knots.knot(i + q) - knots.knot(i));
  const double b = ratio(knots.knot(i + q + 1) - xi, knots.knot(i + q + 1) - knots.knot(i + 1));
  return a * value(knots, i, q - 1, xi) + b * value(knots, i + 1, q - 1, xi);  // eq. 2
}

}  // namespace

BasisValue cox_de_boor(const KnotVector& knots, int i, int q, double xi) {
  const double s = value(knots, i, q, xi);
  if (q == 0) return {s, 0.0};
  const double left = ratio(q, knots.knot(i + q) - knots.knot(i));
  const double right = ratio(q, knots.knot(i + q + 1) - knots.knot(i + 1));
  return {s, left * value(knots, i, q - 1, xi) - right * value(knots, i + 1, q - 1, xi)};  // eq. 3
}

template <int Order>
SpanPolynomials<Order>::SpanPolynomials(const KnotVector& knots) : knots_(knots) {
  if (knots.order() != Order) throw std::invalid_argument("SpanPolynomials: knot vector of another order");
  const int n = knots.n_basis();
  spans_.resize(static_cast<std::size_t>(n - Order));
  using Poly = std::array<double, Order + 1>;  // coefficients of t^0 … t^q
  for (int k = Order; k < n; ++k) {
    Span& span = spans_[static_cast<std::size_t>(k - Order)];
    const double x0 = knots.knot(k), length = knots.knot(k + 1) - x0;
    span.inverse_length = length > 0.0 ? 1.0 / length : 0.0;
    span.value = {};
    span.slope = {};
    if (length == 0.0) continue;  // empty span: never evaluated
    // The recursion of eq. 2 on polynomials in t, ξ = x0 + length·t.
    // N[r] holds N_{k−p+r, p}, r = 0..p.
    std::array<Poly, Order + 1> N{};
    N[0][0] = 1.0;
    for (int p = 1; p <= Order; ++p) {
      std::array<Poly, Order + 1> next{};
      for (int r = 0; r <= p; ++r) {
        const int i = k - p + r;
        // (ξ − ξ_i)/(ξ_{i+p} − ξ_i) · N_{i,p−1}; N_{i,p−1} is N[r−1] of the previous degree.
        if (r >= 1) {
          const double d = knots.knot(i + p) - knots.knot(i);
          if (d > 0.0)
            for (int j = p - 1; j >= 0; --j) {
              next[r][j + 1] += length / d * N[r - 1][j];
              next[r][j] += (x0 - knots.knot(i)) / d * N[r - 1][j];
            }
        }
        // (ξ_{i+p+1} − ξ)/(ξ_{i+p+1} − ξ_{i+1}) · N_{i+1,p−1}, the previous degree's N[r].
        if (r <= p - 1) {
          const double d = knots.knot(i + p + 1) - knots.knot(i + 1);
          if (d > 0.0)
            for (int j = p - 1; j >= 0; --j) {
              next[r][j + 1] -= length / d * N[r][j];
              next[r][j] += (knots.knot(i + p + 1) - x0) / d * N[r][j];
            }
        }
      }
      N = next;
    }
    for (std::size_t r = 0; r <= Order; ++r)
      for (std::size_t j = 0; j <= Order; ++j) {
        span.value[j][r] = N[r][j];
        if (j < Order) span.slope[j][r] = static_cast<double>(j + 1) * N[r][j + 1];
      }
  }
  // Uniform lookup when every span of the range has the same length (the
  // open uniform vectors of the solver).
  const double h = knots.knot(Order + 1) - knots.knot(Order);
  uniform_ = h > 0.0;
  for (int k = Order; k < n && uniform_; ++k)
    uniform_ = std::abs((knots.knot(k + 1) - knots.knot(k)) - h) <= 1e-12 * h;
  origin_ = knots.front();
  inverse_spacing_ = uniform_ ? 1.0 / h : 0.0;
  last_ = n - Order - 1;
}

template class SpanPolynomials<1>;
template class SpanPolynomials<2>;
template class SpanPolynomials<3>;
template class SpanPolynomials<4>;
template class SpanPolynomials<5>;

}  // namespace wcbsmpm
