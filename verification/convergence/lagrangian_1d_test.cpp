// Tests of the Lagrangian1D reference (verification/support): it must be right before it judges the grid-crossing runs.
#include "lagrangian_1d.hpp"
#include "convergence_study.hpp"
#include "standing_wave.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace {

using wcbsmpm::verification::ConvergenceStudy;
using wcbsmpm::verification::Lagrangian1D;
using wcbsmpm::verification::LinearStandingWave;

// The fluid and box of verification/cases/acoustic_standing_wave.toml.
constexpr double length = 1.0, rho0 = 1000.0, c = 100.0, gamma_tait = 7.0;
// The linear regime of issue 5 (A/c = 1e-7) and the grid-crossing amplitude
// of grid_crossing_test.cpp (displacement amplitude A/ω = L/64).
constexpr double small_amplitude = 1.0e-5;
constexpr double large_amplitude = M_PI * c / length / 64.0;

Lagrangian1D make(double amplitude, int cells) {
  return Lagrangian1D(length, rho0, c, gamma_tait, cells,
                      [amplitude](double X) { return amplitude * std::sin(M_PI * X / length); });
}

// L2 norm over [0, L] of f, by the midpoint rule on 4096 points (the
// functions compared are smooth on that scale, and piecewise linear
// interpolants of at most 4096 cells).
double l2(const std::function<double(double)>& f) {
  constexpr int n = 4096;
  double s = 0.0;
  for (int i = 0; i < n; ++i) {
    const double v = f((i + 0.5) * length / n);
    s += v * v;
  }
  return std::sqrt(s / n);
}

// Staggered central differences with velocity Verlet at a fixed CFL number
// have e = C h² + O(h⁴); over the four levels used here the h⁴ term can
// lower the fitted order by a few hundredths: 1.9 bounds it with margin and
// would catch a first-order defect (a wrong wall node or half-step).
constexpr double second_order_minus_margin = 1.9;

TEST(Lagrangian1D, SmallAmplitudeConvergesToTheLinearSolutionAtSecondOrder) {
  const LinearStandingWave wave{length, small_amplitude, rho0, c};
  const double t = 0.25 * wave.period();
  ConvergenceStudy u("velocity"), xi("displacement"), p("pressure");
  for (const int M : {32, 64, 128, 256}) {
    Lagrangian1D ref = make(small_amplitude, M);
    ref.advance_to(t);
    const double h = length / M;
    u.add(h, l2([&](double X) { return ref.velocity(X) - wave.velocity(X, t); }) / small_amplitude);
    xi.add(h, l2([&](double X) { return ref.displacement(X) - wave.displacement(X, t); }) /
                  (small_amplitude / wave.angular_frequency()));
    // Pressure is compared at the cell centres (where the scheme defines it).
    p.add(h, [&] {
      double s = 0.0;
      for (int i = 0; i < M; ++i) {
        const double X = (i + 0.5) * h, d = ref.pressure(X) - wave.pressure(X, t);
        s += d * d;
      }
      return std::sqrt(s / M) / (rho0 * c * small_amplitude);
    }());
  }
  for (const ConvergenceStudy* s : {&u, &xi, &p}) {
    SCOPED_TRACE(s->name() + "\n" + s->markdown());
    EXPECT_GE(s->order(), second_order_minus_margin);
  }
}

TEST(Lagrangian1D, LargeAmplitudeSelfConvergesAtSecondOrder) {
  // The nonlinear wave has no closed form before it breaks (at t ≈ 1/(2πA)
  // = 0.032 s here); differences between successive resolutions must fall
  // as h², which makes d(M)/3 an estimate of the error at M (Richardson).
  const double t = 0.02;  // one period T = 2L/c, the latest time the grid-crossing test uses
  std::vector<Lagrangian1D> runs;
  for (const int M : {256, 512, 1024, 2048}) {
    runs.push_back(make(large_amplitude, M));
    runs.back().advance_to(t);
  }
  ConvergenceStudy u("velocity differences"), xi("displacement differences");
  for (std::size_t i = 0; i + 1 < runs.size(); ++i) {
    const double h = length / runs[i].n_cells();
    u.add(h, l2([&](double X) { return runs[i].velocity(X) - runs[i + 1].velocity(X); }));
    xi.add(h, l2([&](double X) { return runs[i].displacement(X) - runs[i + 1].displacement(X); }));
  }
  for (const ConvergenceStudy* s : {&u, &xi}) {
    SCOPED_TRACE(s->name() + "\n" + s->markdown());
    EXPECT_GE(s->order(), second_order_minus_margin);
  }
}

TEST(Lagrangian1D, EnergyErrorIsSecondOrderInTheStep) {
  // The semi-discrete scheme conserves kinetic + internal energy exactly;
  // velocity Verlet keeps it to O(Δt²) without drift. Halving the CFL number
  // must divide the energy error at t = T by 4; 3.5 allows the O(Δt⁴) term.
  constexpr double min_ratio = 3.5;
  const double t = 0.02;
  double error[2];
  for (int k = 0; k < 2; ++k) {
    Lagrangian1D ref = make(large_amplitude, 256);
    const double e0 = ref.energy();
    for (int s = 1; s <= 20; ++s) ref.advance_to(s * t / 20, 0.4 / (1 << k));
    error[k] = std::abs(ref.energy() - e0) / e0;
  }
  EXPECT_GE(error[0] / error[1], min_ratio) << "energy errors " << error[0] << ", " << error[1];
}

TEST(Lagrangian1D, WallsStayFixed) {
  // The wall nodes are never updated: the length is L to the last bit.
  Lagrangian1D ref = make(large_amplitude, 64);
  ref.advance_to(0.02);
  EXPECT_EQ(ref.current_length(), length);
  EXPECT_EQ(ref.velocity(0.0), 0.0);
  EXPECT_EQ(ref.velocity(length), 0.0);
}

}  // namespace
