// Fig. 5's pointwise uncertainty band (report/gauge_uncertainty.hpp) on synthetic gauge series of known order and
// known oscillation, against hand-computed U (no fixture).
#include "report/gauge_uncertainty.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace {

namespace r = wcbsmpm::report;
using wcbsmpm::validation::Series;

// H*(T*) = f(T*) + C h^2 g(T*): second order in h with a known error. f and g are linear in T*, so the linear
// interpolation of a coarse curve between its samples is exact (to rounding) and U is the procedure's alone.
constexpr double C = 50.0;  // C h1^2 = 0.005 at h1 = 0.01 m: an error the size of a probe's resolution
double f(double t) { return 0.1 + 0.05 * t; }
double g(double t) { return 1.0 + 0.5 * t; }
// The formal order the dam-break study uses (validation::dambreak_study::formal_order); p = 2 is plausible for it.
constexpr double formal = 2.0;
// Celik et al.'s safety factor with an observed order, and the data-range rule's factor (grid_convergence.hpp).
constexpr double fs_observed = 1.25, fs_range = 3.0;

// Samples at T* = t0, t0 + dt, … ≤ end of value(t).
template <class F>
Series sampled(double t0, double dt, double end, F value) {
  Series s;
  for (double t = t0; t <= end + 1e-12; t += dt) {
    s.t_star.push_back(t);
    s.value.push_back(value(t));
  }
  return s;
}

r::GridCurve second_order_curve(double h, double dt, double end) {
  return {h, sampled(0.0, dt, end, [h](double t) { return f(t) + C * h * h * g(t); })};
}

// Celik's GCI_fine for an exact second-order series with r = 2: F_s |ε21|/(r^p − 1) = 1.25 C (h2² − h1²) g/3
// = 1.25 C h1² g. Eça & Hoekstra's U for an exact fit (σ = 0, no residual) is F_s |δ_RE| = 1.25 C h1² g too.
double expected_u(double h1, double t) { return fs_observed * C * h1 * h1 * g(t); }

// The coarse grids are sampled at other instants than the finest (as runs with output.dt fixed are not, but
// interpolation must be harmless): 0.07 against 0.05.
TEST(GaugeUncertainty, ThreeGridsOfKnownOrderGiveCeliksGciAtEverySample) {
  const auto band = r::pointwise_uncertainty(
      {second_order_curve(0.04, 0.07, 3.0), second_order_curve(0.01, 0.05, 3.0), second_order_curve(0.02, 0.07, 3.0)},
      formal);
  // Every finest sample inside every curve's range: 0 … 2.94 (the coarse curves' last sample is 42 × 0.07).
  ASSERT_EQ(band.size(), 59u);
  for (const auto& p : band) {
    SCOPED_TRACE(p.t_star);
    // The finest grid's own sample, not an interpolated value.
    EXPECT_DOUBLE_EQ(p.value, f(p.t_star) + C * 1e-4 * g(p.t_star));
    // Relative 1e-9: p comes from Celik's fixed-point iteration (to 1e-12) on differences of ~1e-2 carrying
    // rounding of ~1e-17 from the interpolation, i.e. a relative ~1e-14 in U; 1e-9 is far inside the 1.25 vs 3
    // factor the test must tell apart.
    EXPECT_NEAR(p.uncertainty, expected_u(0.01, p.t_star), 1e-9 * expected_u(0.01, p.t_star));
  }
}

TEST(GaugeUncertainty, FourGridsOfKnownOrderGiveTheLeastSquaresU) {
  const auto band = r::pointwise_uncertainty({second_order_curve(0.005, 0.05, 2.0), second_order_curve(0.01, 0.07, 2.0),
                                              second_order_curve(0.02, 0.07, 2.0), second_order_curve(0.04, 0.07, 2.0)},
                                             formal);
  ASSERT_FALSE(band.empty());
  for (const auto& p : band) {
    SCOPED_TRACE(p.t_star);
    // Relative 1e-6: the fitted p is located by a scan and a bisection on the slope of the residual to round-off
    // (grid_convergence.cpp), and σ of an exact fit is round-off too, but the fit goes through h^p with
    // h = 0.005 … 0.04; 1e-6 leaves room for that and still tells F_s = 1.25 from 3 and p = 2 from 1.
    EXPECT_NEAR(p.uncertainty, expected_u(0.005, p.t_star), 1e-6 * expected_u(0.005, p.t_star));
  }
}

TEST(GaugeUncertainty, GridsThatAlternateTakeTheDataRangeRule) {
  // φ1 = f + D g, φ2 = f − D g, φ3 = f + D g: R = ε21/ε32 = −1, oscillatory; U = 3 ΔM with ΔM = 2 D g.
  constexpr double D = 0.01;
  auto curve = [&](double h, double sign) {
    return r::GridCurve{h, sampled(0.0, 0.05, 2.0, [&](double t) { return f(t) + sign * D * g(t); })};
  };
  const auto band = r::pointwise_uncertainty({curve(0.01, 1.0), curve(0.02, -1.0), curve(0.04, 1.0)}, formal);
  ASSERT_EQ(band.size(), 41u);
  for (const auto& p : band) {
    SCOPED_TRACE(p.t_star);
    // Relative 1e-12: ΔM is a difference of two sums of a few doubles; no iteration.
    EXPECT_NEAR(p.uncertainty, fs_range * 2.0 * D * g(p.t_star), 1e-12 * fs_range * 2.0 * D * g(p.t_star));
  }
}

TEST(GaugeUncertainty, DryGaugeOnEveryGridHasNoUncertainty) {
  // H* = 0 on all grids before the surge arrives: the grids agree exactly, U = 0 (Celik: converged).
  auto dry = [](double h) { return r::GridCurve{h, sampled(0.0, 0.05, 1.0, [](double) { return 0.0; })}; };
  const auto band = r::pointwise_uncertainty({dry(0.01), dry(0.02), dry(0.04)}, formal);
  ASSERT_EQ(band.size(), 21u);
  for (const auto& p : band) EXPECT_EQ(p.uncertainty, 0.0);
}

TEST(GaugeUncertainty, OnlyInstantsEveryGridCoversAreBanded) {
  // The finest run goes to T* = 3, a coarse one ends at 1.5: no U after 1.5 (no value to compare with).
  const auto band = r::pointwise_uncertainty(
      {second_order_curve(0.01, 0.05, 3.0), second_order_curve(0.02, 0.05, 1.5), second_order_curve(0.04, 0.05, 3.0)},
      formal);
  ASSERT_FALSE(band.empty());
  EXPECT_LE(band.back().t_star, 1.5 + 1e-12);  // 1e-12: the samples are sums of 0.05, off by rounding only
  EXPECT_EQ(band.size(), 31u);
}

TEST(GaugeUncertainty, FewerThanThreeGridsAreRefused) {
  EXPECT_THROW(r::pointwise_uncertainty({second_order_curve(0.01, 0.05, 1.0), second_order_curve(0.02, 0.05, 1.0)},
                                        formal),
               std::invalid_argument);
}

}  // namespace
