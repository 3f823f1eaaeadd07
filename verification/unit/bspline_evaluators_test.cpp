// Layer 1: the solver's two basis evaluators against the independent oracle, q = 1 as classic MPM, and the knot
// vectors.
#include "basis_test_support.hpp"
#include "bspline_oracle.hpp"
#include "knot_families.hpp"
#include "tolerances.hpp"
#include "wcbsmpm/bspline_basis.hpp"
#include "wcbsmpm/knot_vector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace wcbsmpm::verification {
namespace {

namespace tol = tolerance;

template <class T>
class BSplineEvaluators : public ::testing::Test {};
TYPED_TEST_SUITE(BSplineEvaluators, BasisOrders, OrderName);

// Values and derivatives of every function, fast evaluator vs oracle, at x.
template <int q>
void expect_fast_matches_oracle(const SpanPolynomials<q>& basis, const BSplineOracle& oracle, double x,
                                const KnotFamily& family) {
  const auto d = fast_dense(basis, x);
  const auto exact = oracle.evaluate(x, 1);
  for (int i = 0; i < oracle.n_basis(); ++i) {
    const auto I = static_cast<std::size_t>(i);
    EXPECT_NEAR(d.S[I], static_cast<double>(exact.derivative[0][I]),
                tol::basis_value(q, family.shortest_span, family.scale))
        << "S_" << i << "(" << x << ")";
    EXPECT_NEAR(d.dS[I], static_cast<double>(exact.derivative[1][I]),
                tol::basis_derivative(q, family.shortest_span, family.scale))
        << "dS_" << i << "(" << x << ")";
  }
}

TYPED_TEST(BSplineEvaluators, FastEvaluatorMatchesOracleAtRandomPoints) {
  constexpr int q = TypeParam::value;
  for (const auto& family : all_families(q)) {
    SCOPED_TRACE(describe(family));
    const SpanPolynomials<q> basis(KnotVector(family.knots, q));
    const auto oracle = BSplineOracle::from(family.knots, q);
    for (const double x : sample_points(family))
      if (!is_knot(family, x)) expect_fast_matches_oracle(basis, oracle, x, family);
  }
}

// At a knot the convention is right-continuous (S_{i,0} = 1 on [ξ_i, ξ_{i+1}),
// SPEC §2.1), closed at the right end; for q = 1 the derivative jumps there,
// so this checks that the fast evaluator picks the same span as the reference.
TYPED_TEST(BSplineEvaluators, FastEvaluatorMatchesOracleAtEveryKnot) {
  constexpr int q = TypeParam::value;
  for (const auto& family : all_families(q)) {
    SCOPED_TRACE(describe(family));
    const KnotVector knots(family.knots, q);
    const SpanPolynomials<q> basis(knots);
    const auto oracle = BSplineOracle::from(family.knots, q);
    for (int j = q; j <= knots.n_basis(); ++j) expect_fast_matches_oracle(basis, oracle, knots.knot(j), family);
  }
}

// The same at every grid line of clamped uniform grids of many sizes, as the
// solver builds them (L ∈ {0.4, 0.6, 1.61} m, N = 1 … 200 cells; the knots
// are formed here as L·(i/N), independently of KnotVector::open_uniform).
// A failure lists the first grids and lines where the evaluators disagree.
TYPED_TEST(BSplineEvaluators, FastEvaluatorMatchesOracleOnEveryGridLineOfUniformGrids) {
  constexpr int q = TypeParam::value;
  int n_lines = 0, n_bad = 0;
  std::ostringstream first_bad;
  for (const double L : {0.4, 0.6, 1.61}) {
    for (int N = 1; N <= 200; ++N) {
      std::vector<double> knots(static_cast<std::size_t>(q), 0.0);
      for (int i = 0; i <= N; ++i) knots.push_back(L * (static_cast<double>(i) / N));
      for (int i = 0; i < q; ++i) knots.push_back(L);
      const KnotVector kv(knots, q);
      const SpanPolynomials<q> basis(kv);
      const auto oracle = BSplineOracle::from(knots, q);
      const double h = L / N;
      for (int j = q; j <= kv.n_basis(); ++j) {
        const double x = kv.knot(j);
        const auto d = fast_dense(basis, x);
        const auto exact = oracle.evaluate(x, 1);
        bool bad = false;
        for (std::size_t i = 0; i < d.S.size(); ++i)
          bad = bad || std::abs(d.S[i] - static_cast<double>(exact.derivative[0][i])) > tol::basis_value(q, h, L) ||
                std::abs(d.dS[i] - static_cast<double>(exact.derivative[1][i])) > tol::basis_derivative(q, h, L);
        ++n_lines;
        if (bad && ++n_bad <= 5)
          first_bad << " (L = " << L << ", N = " << N << ", line " << j - q << ": stencil starts at " << d.first
                    << ", oracle span starts at " << exact.span - q << ")";
      }
    }
  }
  EXPECT_EQ(n_bad, 0) << n_bad << " of " << n_lines << " grid lines disagree, e.g." << first_bad.str();
}

// The evaluator works on all SpanPolynomials::lanes of S and dS at once and writes them whole (ParticleWeights
// keeps them so): the lanes past the q + 1 functions of the span hold exactly 0 (no function, no slope), at
// every sample point, knots and ends included, whatever the arrays held before (NaN here).
TYPED_TEST(BSplineEvaluators, LanesPastTheSpansFunctionsAreWrittenZero) {
  constexpr int q = TypeParam::value;
  using Basis = SpanPolynomials<q>;
  static_assert(Basis::lanes >= Basis::support);
  for (const auto& family : all_families(q)) {
    SCOPED_TRACE(describe(family));
    const Basis basis(KnotVector(family.knots, q));
    std::vector<double> points = sample_points(family);
    points.insert(points.end(), family.knots.begin(), family.knots.end());
    for (const double x : points) {
      typename Basis::Values S, dS;
      S.fill(std::nan(""));
      dS.fill(std::nan(""));
      basis.evaluate(x, S, dS);
      for (int r = Basis::support; r < Basis::lanes; ++r) {
        EXPECT_EQ(S[static_cast<std::size_t>(r)], 0.0) << "lane " << r << " of S at x = " << x;
        EXPECT_EQ(dS[static_cast<std::size_t>(r)], 0.0) << "lane " << r << " of dS at x = " << x;
      }
    }
  }
}

// The literal recursion of eqs. 1–3, cox_de_boor(), is the solver's own
// reference evaluator; it must agree with the oracle everywhere, ends included.
TYPED_TEST(BSplineEvaluators, ReferenceEvaluatorMatchesOracle) {
  constexpr int q = TypeParam::value;
  for (const auto& family : all_families(q)) {
    SCOPED_TRACE(describe(family));
    const KnotVector knots(family.knots, q);
    const auto oracle = BSplineOracle::from(family.knots, q);
    for (const double x : sample_points(family)) {
      const auto exact = oracle.evaluate(x, 1);
      for (int i = 0; i < knots.n_basis(); ++i) {
        const auto c = cox_de_boor(knots, i, q, x);
        // The literal recursion has no span lookup: arithmetic round-off only.
        EXPECT_NEAR(c.value, static_cast<double>(exact.derivative[0][static_cast<std::size_t>(i)]),
                    tol::basis_arithmetic(q))
            << "S_" << i << "(" << x << ")";
        EXPECT_NEAR(c.derivative, static_cast<double>(exact.derivative[1][static_cast<std::size_t>(i)]),
                    tol::basis_arithmetic(q) * q / family.shortest_span)
            << "dS_" << i << "(" << x << ")";
      }
    }
  }
}

TYPED_TEST(BSplineEvaluators, FindSpanMatchesOracle) {
  constexpr int q = TypeParam::value;
  for (const auto& family : all_families(q)) {
    SCOPED_TRACE(describe(family));
    const KnotVector knots(family.knots, q);
    const auto oracle = BSplineOracle::from(family.knots, q);
    for (const double x : sample_points(family)) EXPECT_EQ(knots.find_span(x), oracle.find_span(x)) << "x = " << x;
  }
}

// The oracle itself against the closed forms of the uniform B-splines on the
// unit-spaced knots 0, 1, 2, …, at local coordinate t of a span (hand-derived
// from eq. 2; e.g. q = 3: ((1−t)³, 3t³−6t²+4, −3t³+3t²+3t+1, t³)/6).
TEST(BSplineOracle, ReproducesClosedFormUniformBSplines) {
  const auto closed_form = [](int q, long double t, std::vector<long double>& S, std::vector<long double>& dS) {
    const long double u = 1.0L - t;
    if (q == 1) {
      S = {u, t};
      dS = {-1.0L, 1.0L};
    } else if (q == 2) {
      S = {u * u / 2, (-2 * t * t + 2 * t + 1) / 2, t * t / 2};
      dS = {-u, 1 - 2 * t, t};
    } else {
      S = {u * u * u / 6, (3 * t * t * t - 6 * t * t + 4) / 6, (-3 * t * t * t + 3 * t * t + 3 * t + 1) / 6,
           t * t * t / 6};
      dS = {-u * u / 2, (3 * t * t - 4 * t) / 2, (-3 * t * t + 2 * t + 1) / 2, t * t / 2};
    }
  };
  for (int q = 1; q <= 3; ++q) {
    std::vector<long double> knots;
    for (int j = 0; j <= 2 * q + 3; ++j) knots.push_back(j);
    const BSplineOracle oracle(knots, q);
    for (const long double t : {0.0L, 0.125L, 0.3L, 0.5L, 0.875L, 0.999L}) {
      const int k = q + 1;  // a span away from the ends of the knot vector
      const auto d = oracle.span_derivatives(k, k + t, 1);
      std::vector<long double> S, dS;
      closed_form(q, t, S, dS);
      for (int r = 0; r <= q; ++r) {
        EXPECT_NEAR(static_cast<double>(d[0][r] - S[r]), 0.0, tol::oracle_value) << "S, q " << q << ", r " << r;
        EXPECT_NEAR(static_cast<double>(d[1][r] - dS[r]), 0.0, tol::oracle_value) << "dS, q " << q << ", r " << r;
      }
    }
  }
}

// q = 1 is classic MPM (the paper: BSMPM of order 1 is MPM): on a grid with
// nodes x_I = I·h the functions are the hats max(0, 1 − |x − x_I|/h) with
// slope −sign(x − x_I)/h, for both evaluators.
TEST(LinearBSpline, EqualsClassicMpmHatFunctions) {
  for (const int N : {1, 2, 7, 80}) {
    const double L = 1.61, h = L / N;
    SCOPED_TRACE("N = " + std::to_string(N));
    std::vector<double> knots{0.0};
    for (int i = 0; i <= N; ++i) knots.push_back(L * (static_cast<double>(i) / N));
    knots.push_back(L);
    const KnotVector kv(knots, 1);
    const SpanPolynomials<1> basis(kv);
    const KnotFamily family{"", knots, 1, true, h, h, L};
    const double value_bound = tol::basis_value(1, h, L), slope_bound = tol::basis_derivative(1, h, L);
    for (const double x : sample_points(family)) {
      const auto d = fast_dense(basis, x);
      for (int I = 0; I <= N; ++I) {
        const double r = x - kv.knot(I + 1);  // node x_I = I·h, the knot (and Greville point) of hat I
        const double hat = std::max(0.0, 1.0 - std::abs(r) / h);
        EXPECT_NEAR(d.S[static_cast<std::size_t>(I)], hat, value_bound) << "node " << I << ", x = " << x;
        EXPECT_NEAR(cox_de_boor(kv, I, 1, x).value, hat, value_bound) << "node " << I << ", x = " << x;
        if (std::abs(r) < h && !is_knot(family, x)) {
          const double slope = r > 0.0 ? -1.0 / h : 1.0 / h;
          EXPECT_NEAR(d.dS[static_cast<std::size_t>(I)], slope, slope_bound) << "node " << I << ", x = " << x;
          EXPECT_NEAR(cox_de_boor(kv, I, 1, x).derivative, slope, slope_bound) << "node " << I << ", x = " << x;
        }
      }
    }
  }
}

// open_uniform(L, N, q) must be clamped at exactly 0 and L (q+1 copies each)
// with N equal interior spans, for every box and cell count a case can ask
// for; e.g. the paper's Δ = 0.01 m dam break is L = 1.61 m, N = 161.
TEST(KnotVector, OpenUniformIsClampedAtExactlyZeroAndTheBoxLength) {
  int n_grids = 0, n_bad = 0;
  std::ostringstream first_bad;
  for (const double L : {0.02, 0.3, 0.4, 0.45, 0.6, 0.7, 1.0, 1.61}) {
    for (int N = 1; N <= 400; ++N) {
      for (int q = 1; q <= 5; ++q) {
        ++n_grids;
        std::string problem;
        try {
          const KnotVector kv = KnotVector::open_uniform(L, N, q);
          const auto& k = kv.knots();
          bool ok = kv.n_basis() == N + q && kv.front() == 0.0 && kv.back() == L;
          for (int j = 0; j <= q; ++j)
            ok = ok && k[static_cast<std::size_t>(j)] == 0.0 && k[k.size() - 1 - static_cast<std::size_t>(j)] == L;
          for (int j = q; j < q + N && ok; ++j)
            ok = std::abs(kv.knot(j + 1) - kv.knot(j) - L / N) <= 2.0 * tol::eps * L;
          if (!ok) {
            std::ostringstream s;
            s.precision(17);
            s << "back() = " << kv.back();
            problem = s.str();
          }
        } catch (const std::exception& e) {
          problem = e.what();
        }
        if (!problem.empty() && ++n_bad <= 5)
          first_bad << " (L = " << L << ", N = " << N << ", q = " << q << ": " << problem << ")";
      }
    }
  }
  EXPECT_EQ(n_bad, 0) << n_bad << " of " << n_grids << " grids are wrong, e.g." << first_bad.str();
}

}  // namespace
}  // namespace wcbsmpm::verification
