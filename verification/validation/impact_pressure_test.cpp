// Issue 18: the pressure sensors S1–S4 of the Δ = 0.02 m dam break (q = 2, 3) against Lobovský et al. (2014): the
// S2 peak against Table 2's 2.5–97.5 % range, the impact time against the Fig. 31 band's, the impulse, the S2
// history after the impact, and the probe's late consistency with the water depth at the wall. The misses are
// known findings, asserted the way they are measured (verification/README.md, "Impact pressure"): a change that
// meets a bound fails here, and the finding is turned into a plain bound.
#include "validation/dambreak_metrics.hpp"
#include "validation/experiment.hpp"
#include "validation/impact_pressure.hpp"
#include "validation/run_folder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>

namespace {

namespace v = wcbsmpm::validation;

// Appends instead of "q" + std::to_string(): GCC 12 warns about the latter (-Wrestrict, a false positive).
std::string order_name(const ::testing::TestParamInfo<int>& info) {
  std::string name = "q";
  name += std::to_string(info.param);
  return name;
}

std::string run_folder(int order) {
  std::string folder = WCBSMPM_RUNS_DIR;
  folder += "/validation_q";
  folder += std::to_string(order);
  folder += "_d002";
  return folder;
}

/// Each order's comparison (fixture validation_q<q>_d002: the shipped case carries S1–S4 and the wall gauge HW).
const v::ImpactMetrics& impact(int order) {
  static std::map<int, std::unique_ptr<v::ImpactMetrics>> cache;
  auto& slot = cache[order];
  if (!slot) {
    const std::string folder = run_folder(order);
    const std::string reference = std::string(WCBSMPM_REFERENCE_DIR) + "/lobovsky2014_h300";
    const v::RunData run = v::load_run(folder);
    const auto wall = run.gauges.find(v::ImpactDefinitions{}.wall_gauge);
    if (wall == run.gauges.end()) throw std::runtime_error(folder + ": no wall gauge HW");
    slot = std::make_unique<v::ImpactMetrics>(v::impact_metrics(
        v::load_pressure_record(folder), run.settings.cell_m, run.settings.h0_m, run.settings.gravity_m_per_s2,
        run.settings.rho0_kg_per_m3, wall->second.t_star, wall->second.value,
        wcbsmpm::tables::read_pressure_band(reference + "/pressure_S2_percentiles.csv"),
        v::read_peak_percentiles(reference + "/pressure_peak_percentiles.csv")));
  }
  return *slot;
}

const v::SensorImpact& sensor(const v::ImpactMetrics& m, const std::string& name) {
  for (const auto& s : m.sensors)
    if (s.sensor == name) return s;
  throw std::runtime_error("no sensor " + name);
}

class ImpactPressure : public ::testing::TestWithParam<int> {};

TEST_P(ImpactPressure, RunHasTheFourSensors) {
  const auto& m = impact(GetParam());
  ASSERT_TRUE(m.present);
  EXPECT_EQ(m.sensors.size(), 4u);
  EXPECT_TRUE(std::isfinite(m.impact_t_star)) << "S2 never exceeded P* = 0.5";
}

/// Known finding: the filtered S2 peak lies above Table 2's 97.5 % percentile (P* 2.16). Measured 6.41 (q = 2) and
/// 6.04 (q = 3); raw 20 kHz samples 80 and 43. The impulse is the experiment's (next test): the discrete contact
/// stops the tongue's momentum on the corner DOFs within a few steps instead of over the experiment's rise of
/// ~20 ms (the peak scales as 1/window from 0.2 to 5 ms, a single impulse).
TEST_P(ImpactPressure, S2PeakAboveTheBandKnownFinding) {
  const auto& s2 = sensor(impact(GetParam()), "S2");
  ASSERT_TRUE(s2.has_reference);
  EXPECT_GT(s2.peak_filtered, s2.reference.p97_5)
      << "the filtered S2 peak " << s2.peak_filtered << " is now inside or below Table 2's band [" << s2.reference.p2_5
      << ", " << s2.reference.p97_5 << "]: turn this known finding into the plain bound";
  EXPECT_GT(s2.peak_raw, s2.peak_filtered) << "a moving mean cannot raise the peak";
}

/// The S2 impulse over the first impact, ∫P dt on [T_imp − 0.1, T_imp + 0.5] T*, against the Fig. 31 median curve's
/// over its own window (378 Pa s). Bound ±25 %: the band's 2.5 % and 97.5 % curves integrate to 332 and 422 Pa s
/// (±12 %), and the corner rows' quadrature bias of the wall reaction, measured at rest, is up to 10 % at q ≤ 3
/// (verification/transfer/wall_pressure_test.cpp). Measured: 296 (q = 2, −22 %) and 431 Pa s (q = 3, +14 %).
TEST_P(ImpactPressure, S2ImpulseNearTheExperimentsMedian) {
  const auto& m = impact(GetParam());
  EXPECT_NEAR(sensor(m, "S2").impulse_pa_s / m.band_median_impulse_pa_s, 1.0, 0.25)
      << "S2 impulse " << sensor(m, "S2").impulse_pa_s << " Pa s, median curve " << m.band_median_impulse_pa_s;
}

/// Known finding: the impact comes after the band's range (its 97.5 % and 2.5 % curves exceed P* = 0.5 at T*
/// 2.441 and 2.491). Measured 2.588 (q = 2) and 2.538 (q = 3). The band rises before the front table's
/// extrapolated wall arrival, T* 2.59 (reference_data/README.md: the time origin of Fig. 31 and of Figs. 12/16
/// seem to differ), so the impact is also checked against the run's own front arrival next.
TEST_P(ImpactPressure, ImpactAfterTheBandKnownFinding) {
  const auto& m = impact(GetParam());
  EXPECT_GT(m.impact_t_star, m.band_impact_late)
      << "impact T* " << m.impact_t_star << " is now within or before the band's [" << m.band_impact_early << ", "
      << m.band_impact_late << "]: turn this known finding into the plain bound";
}

/// The sensors feel the impact when the front reaches the wall: the impact T* within 0.05 of the run's front
/// arrival (metrics of probes.csv). 0.05 T* = the front's 2 ms sampling (0.011 T*) + the filter's half window
/// (0.017 T*) + the time a 1.5 m/s tongue needs to press S2 beyond P* = 0.5 after touching (a few cells'
/// travel, ~0.02 T*). Measured differences: 0.019 (q = 2), 0.024 (q = 3).
TEST_P(ImpactPressure, ImpactWhenTheFrontReachesTheWall) {
  // The front's wall arrival as the validation metrics define it (dambreak_metrics: first T* with L* at contact).
  const double arrival =
      v::compute_run_metrics(v::load_run(run_folder(GetParam())),
                             v::load_experiment(WCBSMPM_REFERENCE_DIR)).front.arrival;
  ASSERT_TRUE(std::isfinite(arrival));
  EXPECT_NEAR(impact(GetParam()).impact_t_star, arrival, 0.05);
}

/// The S2 history after the impact: the filtered reading's mean over the run-up plateau and the quasi-steady phase
/// within the band's mean 2.5–97.5 % range. q = 2 is inside in all three windows (0.82, 0.67, 0.68). Known finding
/// for q = 3: above the band on [2.8, 3.2) and [3.2, 4.0) (1.63 and 1.18 against 1.09 and 0.725), inside on
/// [4.0, 5.5) (0.70).
TEST_P(ImpactPressure, S2HistoryAgainstTheBand) {
  const int q = GetParam();
  for (const auto& w : impact(q).s2_history) {
    SCOPED_TRACE(::testing::Message() << "T* [" << w.begin << ", " << w.end << "): simulated " << w.simulated
                                      << ", band " << w.band_p2_5 << " / " << w.band_median << " / " << w.band_p97_5);
    const bool known_finding = q == 3 && w.end <= 4.0;
    if (known_finding)
      EXPECT_GT(w.simulated, w.band_p97_5) << "known finding now met: make it a plain bound";
    else
      EXPECT_TRUE(w.inside());
  }
}

/// Known finding: late in the run (T* ∈ [7, 8]) S1 reads 0.69 (q = 2) and 0.66 (q = 3) of ρ0 g (h − z_S1), h the
/// mean depth at the wall gauge HW (0.23 m), against the 10 %. Faces two and four cells tall read 0.83 and
/// 0.91 of their hydrostatic means in the same run (q = 2), and S1/S2 alternate from window to window (S1 −179 and
/// S2 3486 Pa over T* [7.2, 7.4), 2278 and 750 over [7.8, 8.0)): the lowest wall DOFs split the force unevenly.
TEST_P(ImpactPressure, LateS1AgainstTheWallDepthKnownFinding) {
  const auto& m = impact(GetParam());
  ASSERT_TRUE(std::isfinite(m.late_ratio()));
  EXPECT_GT(std::abs(m.late_ratio() - 1.0), v::ImpactDefinitions{}.late_tolerance)
      << "S1 " << m.late_s1_pa << " Pa against " << m.late_hydrostatic_pa
      << " Pa is now within 10 %: turn this known finding into the plain bound";
}

INSTANTIATE_TEST_SUITE_P(ValidatedOrders, ImpactPressure, ::testing::Values(2, 3), order_name);

}  // namespace
