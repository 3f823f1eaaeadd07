// Hydrostatic pressure convergence (issue 5, case 3): Δ = 0.04 … 0.005 m, per q, against the exact Tait column.
#include "convergence_tolerances.hpp"
#include "hydrostatic_pressure.hpp"
#include "study_results.hpp"

#include "wcbsmpm/case_config.hpp"
#include "wcbsmpm/setup.hpp"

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

TEST(HydrostaticPressure, CaseFileStartIsTheExactTaitColumn) {
  // The solver's hydrostatic start (block[].density = "hydrostatic") must be the
  // continuum equilibrium that the studies above start from; a linear start
  // P = ρ0 g (h − y) leaves an imbalance of g d/(2c²) relative (1.5e-4 at the
  // bottom) that the non-dissipative scheme keeps as an undamped oscillation.
  const auto config = wcbsmpm::load_case(std::string(WCBSMPM_CASES_DIR) + "/hydrostatic_column.toml");
  const auto fluid = wcbsmpm::make_fluid(config);
  const auto grid = wcbsmpm::make_grid<2>(config);
  const auto particles = wcbsmpm::make_particles<2>(config, grid, fluid.eos);
  const double h = config.blocks.front().max_m[1], g = -config.gravity_m_per_s2[1], rho0 = config.rho0_kg_per_m3;
  const auto exact = TaitHydrostatics::of_height(rho0, config.sound_speed_m_per_s, config.gamma, g, h);
  ASSERT_GT(particles.n_particles(), 0u);
  for (std::size_t p = 0; p < particles.n_particles(); ++p) {
    const double y = particles.x_p[p][1], P = exact.pressure(y);
    ASSERT_NEAR(particles.pressure_p[p], P, tol::case_start_relative_pressure * rho0 * g * h) << "particle at y = " << y;
    ASSERT_NEAR(particles.rho_p[p], fluid.eos.density(P), 1e-12 * rho0) << "particle at y = " << y;
  }
}

}  // namespace
