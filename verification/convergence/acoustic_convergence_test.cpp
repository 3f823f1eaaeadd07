// Observed orders of the small-amplitude standing wave (issue 5, case 1): q = 1, 2, the q = 3 plateau and its fix.
#include "convergence_tolerances.hpp"
#include "study_results.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

namespace tol = wcbsmpm::verification::convergence;
using wcbsmpm::verification::describe;
using wcbsmpm::verification::level_column;
using wcbsmpm::verification::load_study;

// One asserted order: the study folder, the table (quantity_time), the
// number of finest levels in the fit and the lower bound.
struct OrderCheck {
  const char* study;
  const char* table;
  std::size_t levels;
  double min_order;
};

std::string check_name(const testing::TestParamInfo<OrderCheck>& param_info) {
  return std::string(param_info.param.table) + "_" + std::to_string(param_info.param.levels) + "levels";
}

std::string gauss_check_name(const testing::TestParamInfo<OrderCheck>& param_info) {
  return std::string(param_info.param.study).substr(std::string("wave_q3_gauss_").size()) + "_" +
         check_name(param_info);
}

class SmallAmplitudeWave : public testing::TestWithParam<OrderCheck> {};

TEST_P(SmallAmplitudeWave, ObservedOrderReachesTheExpectedOrder) {
  const OrderCheck& c = GetParam();
  const auto s = load_study(c.study, c.table);
  SCOPED_TRACE(describe(c.study, s));
  ASSERT_EQ(s.n_levels(), tol::all_levels);
  EXPECT_GE(s.order(c.levels), c.min_order);
}

// q = 1 (classic MPM): velocity (at t − Δt/2, T/4 only: at T it is
// insensitive to the phase error) and displacement second order, pressure first.
INSTANTIATE_TEST_SUITE_P(
    LinearQ1, SmallAmplitudeWave,
    testing::Values(OrderCheck{"wave_q1_uniform_ppc2", "velocity_T4", tol::finest_levels, tol::second_order},
                    OrderCheck{"wave_q1_uniform_ppc2", "displacement_T4", tol::finest_levels, tol::second_order},
                    OrderCheck{"wave_q1_uniform_ppc2", "displacement_T", tol::finest_levels, tol::second_order},
                    OrderCheck{"wave_q1_uniform_ppc2", "pressure_T4", tol::finest_levels, tol::first_order_q1_pressure},
                    OrderCheck{"wave_q1_uniform_ppc2", "pressure_T", tol::finest_levels, tol::first_order_q1_pressure}),
    check_name);

// q = 2: displacement second order at T/4 and T; velocity and pressure at
// least first order on the 4-level fit.
INSTANTIATE_TEST_SUITE_P(
    QuadraticQ2, SmallAmplitudeWave,
    testing::Values(OrderCheck{"wave_q2_uniform_ppc2", "displacement_T4", tol::finest_levels, tol::second_order},
                    OrderCheck{"wave_q2_uniform_ppc2", "displacement_T", tol::finest_levels, tol::second_order},
                    OrderCheck{"wave_q2_uniform_ppc2", "velocity_T4", tol::all_levels, tol::first_order},
                    OrderCheck{"wave_q2_uniform_ppc2", "pressure_T4", tol::all_levels, tol::first_order},
                    OrderCheck{"wave_q2_uniform_ppc2", "pressure_T", tol::all_levels, tol::first_order}),
    check_name);

// q = 3 with the wall-quadrature fix (block[].placement = "gauss"): it
// converges, displacement second order, for 2 and 3 particles per cell.
INSTANTIATE_TEST_SUITE_P(
    CubicQ3GaussPlacement, SmallAmplitudeWave,
    testing::Values(OrderCheck{"wave_q3_gauss_ppc2", "displacement_T4", tol::finest_levels, tol::second_order},
                    OrderCheck{"wave_q3_gauss_ppc2", "displacement_T", tol::finest_levels, tol::second_order},
                    OrderCheck{"wave_q3_gauss_ppc3", "displacement_T4", tol::finest_levels, tol::second_order},
                    OrderCheck{"wave_q3_gauss_ppc3", "displacement_T", tol::finest_levels, tol::second_order}),
    gauss_check_name);

// The errors the orders are fitted to are spatial: halving Δt at N = 128
// changes none of them by more than 10 %.
class TimeStepCheck : public testing::TestWithParam<const char*> {};

TEST_P(TimeStepCheck, HalvingTheStepChangesNoAssertedError) {
  const std::string study = GetParam();
  const auto N = level_column(study, "N");
  const auto cfl = level_column(study, "cfl");
  std::size_t coarse = N.size(), fine = N.size();
  for (std::size_t i = 0; i < N.size(); ++i) {
    if (N[i] == 128 && cfl[i] == 0.1) coarse = i;
    if (N[i] == 128 && cfl[i] == 0.05) fine = i;
  }
  ASSERT_LT(coarse, N.size()) << study << ": no N = 128 run at CFL 0.1";
  ASSERT_LT(fine, N.size()) << study << ": no N = 128 run at CFL 0.05";
  for (const char* column : {"velocity_T4", "displacement_T4", "displacement_T", "pressure_T4", "pressure_T"}) {
    const auto e = level_column(study, column);
    EXPECT_LE(std::abs(e[fine] - e[coarse]), tol::time_step_sensitivity * e[coarse])
        << study << " " << column << ": " << e[coarse] << " at CFL 0.1, " << e[fine] << " at CFL 0.05";
  }
}

INSTANTIATE_TEST_SUITE_P(Studies, TimeStepCheck,
                         testing::Values("wave_q1_uniform_ppc2", "wave_q2_uniform_ppc2", "wave_q3_gauss_ppc2"));

// The paper's clamped configuration at q = 3 (particles at the centres of
// equal sub-boxes): the wall DOFs' gradient quadrature is not exact and the
// errors stop falling with Δ, at a level set by the particles per cell.
const char* const paper_cubic_studies[] = {"wave_q3_uniform_ppc2", "wave_q3_uniform_ppc3", "wave_q3_uniform_ppc4"};

TEST(CubicPaperConfiguration, ErrorsStopConvergingAtEveryParticleCount) {
  for (const char* study : paper_cubic_studies)
    for (const char* table : {"displacement_T4", "displacement_T", "pressure_T4"}) {
      const auto s = load_study(study, table);
      SCOPED_TRACE(describe(study, s));
      EXPECT_LE(s.order(tol::finest_levels), tol::plateau_max_order);
    }
}

TEST(CubicPaperConfiguration, PlateauFallsWithParticlesPerCellAsTheirInverseSquare) {
  // Least-squares exponent s of e(N = 256) ∝ ppc^−s over ppc = 2, 3, 4.
  const double ppc[] = {2.0, 3.0, 4.0};
  for (const char* table : {"displacement_T4", "displacement_T"}) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    std::string trace;
    for (int i = 0; i < 3; ++i) {
      const auto s = load_study(paper_cubic_studies[i], table);
      const double x = std::log(ppc[i]), y = std::log(s.errors().back());
      sx += x, sy += y, sxx += x * x, sxy += x * y;
      trace += describe(paper_cubic_studies[i], s);
    }
    SCOPED_TRACE(trace);
    const double exponent = -(3 * sxy - sx * sy) / (3 * sxx - sx * sx);
    EXPECT_GE(exponent, tol::plateau_ppc_exponent_min) << table;
    EXPECT_LE(exponent, tol::plateau_ppc_exponent_max) << table;
  }
}

}  // namespace
