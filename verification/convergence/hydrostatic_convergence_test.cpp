// Hydrostatic pressure convergence (issue 5, case 3): Δ = 0.04 … 0.005 m, per q, against the exact Tait column.
#include "convergence_tolerances.hpp"
#include "hydrostatic_pressure.hpp"
#include "study_results.hpp"

#include "wcbsmpm/case_config.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

namespace tol = wcbsmpm::verification::convergence;
using wcbsmpm::verification::describe;
using wcbsmpm::verification::load_study;
using wcbsmpm::verification::TaitHydrostatics;

struct HydrostaticCheck {
  const char* study;
  double min_order;
};

std::string study_name(const testing::TestParamInfo<HydrostaticCheck>& param_info) {
  return std::string(param_info.param.study).substr(std::string("hydrostatic_").size());
}

class HydrostaticPressure : public testing::TestWithParam<HydrostaticCheck> {};

// The largest error over the run (0 … 0.05 s) is the measure: the start is
// the continuum equilibrium, so the discrete imbalance (an O(discretisation)
// force) sets both the offset of the discrete equilibrium and the undamped
// oscillation about it; the maximum does not depend on the oscillation's phase.
TEST_P(HydrostaticPressure, ObservedOrderReachesTheMeasuredOrder) {
  const auto& c = GetParam();
  const auto s = load_study(c.study, "pressure_max");
  SCOPED_TRACE(describe(c.study, s));
  ASSERT_EQ(s.n_levels(), tol::all_levels);
  EXPECT_GE(s.order(tol::finest_levels), c.min_order);
}

INSTANTIATE_TEST_SUITE_P(Orders, HydrostaticPressure,
                         testing::Values(HydrostaticCheck{"hydrostatic_q1_uniform_ppc2", tol::hydrostatic_second_order},
                                         HydrostaticCheck{"hydrostatic_q2_uniform_ppc2", tol::hydrostatic_q2_order},
                                         HydrostaticCheck{"hydrostatic_q3_gauss_ppc2", tol::hydrostatic_second_order}),
                         study_name);

TEST(HydrostaticPressure, CubicPaperConfigurationDoesNotConverge) {
  const auto p = load_study("hydrostatic_q3_uniform_ppc2", "pressure_max");
  const auto v = load_study("hydrostatic_q3_uniform_ppc2", "max_speed");
  SCOPED_TRACE(describe("hydrostatic_q3_uniform_ppc2", p) + describe("hydrostatic_q3_uniform_ppc2", v));
  EXPECT_LE(p.order(tol::finest_levels), tol::hydrostatic_q3_paper_max_order);
  EXPECT_LE(v.order(tol::finest_levels), tol::hydrostatic_q3_paper_max_speed_order);
}

TEST(HydrostaticPressure, CaseFileStartKeepsItsWeakCompressibilityImbalance) {
  // The case's hydrostatic start sets P = ρ0 g (h − y); the Tait column is
  // P = B[(1 + (γ−1) g d/c²)^{γ/(γ−1)} − 1] ≈ ρ0 g d (1 + g d/(2c²)). Its L2
  // norm over the column (uniform particle mass to O(gh/c²)), by the midpoint
  // rule on 3000 layers:
  const auto config = wcbsmpm::load_case(std::string(WCBSMPM_CASES_DIR) + "/hydrostatic_column.toml");
  const double h = config.blocks.front().max_m[1], g = -config.gravity_m_per_s2[1], rho0 = config.rho0_kg_per_m3;
  const auto tait = TaitHydrostatics::of_height(rho0, config.sound_speed_m_per_s, config.gamma, g, h);
  double s = 0.0;
  constexpr int layers = 3000;
  for (int i = 0; i < layers; ++i) {
    const double y = (i + 0.5) * h / layers, d = rho0 * g * (h - y) - tait.pressure(y);
    s += d * d;
  }
  const double mismatch = std::sqrt(s / layers) / (rho0 * g * h);
  const auto e = load_study("hydrostatic_q1_uniform_ppc2_case_start", "pressure_end");
  SCOPED_TRACE(describe("hydrostatic_q1_uniform_ppc2_case_start", e) + "mismatch norm " + std::to_string(mismatch));
  EXPECT_LE(std::abs(e.order()), tol::case_start_max_abs_order);
  for (const double err : e.errors()) EXPECT_GE(err, tol::case_start_min_fraction * mismatch);
}

}  // namespace
