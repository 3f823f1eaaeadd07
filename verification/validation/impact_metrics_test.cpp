// The impact-pressure definitions (reports/validation/impact_pressure.hpp) on synthetic sensor records of known
// impact time, peak and impulse, and on the experiment's own S2 band (no run needed).
#include "validation/impact_pressure.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace {

namespace v = wcbsmpm::validation;

constexpr double g = 9.81, h0 = 0.3, rho0 = 1000.0, cell = 0.02;
const double time_scale = std::sqrt(g / h0);  // T* per second
const double rho_g_h = rho0 * g * h0;         // P* = 1

/// A 20 kHz record to T* = 8 whose sensor S2 (and S1, S3, S4 scaled by 2, 0.5, 0.25) reads the Gaussian pulse
/// amplitude·exp(−((T* − centre)/width)²) in P* plus a plateau (P* 0.6 by default) from T* 3 on; the band's windows
/// then see the plateau.
v::PressureRecord pulse_record(double amplitude, double centre, double width, double plateau = 0.6) {
  v::PressureRecord r;
  r.interval_s = 5.0e-5;
  const std::map<std::string, double> scale = {{"S1", 2.0}, {"S2", 1.0}, {"S3", 0.5}, {"S4", 0.25}};
  for (int i = 1; i * r.interval_s * time_scale <= 8.0; ++i) {
    const double T = i * r.interval_s * time_scale;
    r.t_star.push_back(T);
    const double p = amplitude * std::exp(-std::pow((T - centre) / width, 2)) + (T >= 3.0 ? plateau : 0.0);
    for (const auto& [s, k] : scale) {
      r.mean[s].push_back(k * p * rho_g_h);
    }
  }
  return r;
}

const wcbsmpm::tables::PressureBand& band() {
  static const auto b = wcbsmpm::tables::read_pressure_band(std::string(WCBSMPM_REFERENCE_DIR) +
                                                                  "/lobovsky2014_h300/pressure_S2_percentiles.csv");
  return b;
}

/// A pulse of P* 3 and width W = 0.05 T* (about 9 ms, longer than the 5.8 ms filter window at Δ = 0.02 m): the
/// impact is where the filtered pulse first exceeds 0.5, centre − W·√ln 6 (to the sampling and the filter's
/// smoothing: 2e-3 T*); the raw peak is the pulse's (to the sampling: half a sample off the centre); the filtered peak is the mean of the
/// Gaussian over the window a = k samples, amplitude·(√π W/a)·erf(a/2W) (to the discrete sum, 1e-4 relative);
/// the impulse is the pulse's area √π·W·3·ρ g h0 / √(g/h0) (the window [T_imp − 0.1, T_imp + 0.5] loses under
/// 1e-6 of it) plus the plateau's part, 0.6 P* over T* [3, T_imp + 0.5], to two samples of the plateau (its two
/// ends fall between samples).
TEST(ImpactMetrics, PulseGivesItsImpactTimePeakAndImpulse) {
  const double amplitude = 3.0, centre = 2.6, width = 0.05;
  const auto m = v::impact_metrics(pulse_record(amplitude, centre, width), cell, h0, g, rho0, {}, {}, band(), {});
  ASSERT_TRUE(m.present);
  EXPECT_NEAR(m.filter_window_s, cell / (2.0 * std::sqrt(g * h0)), 1e-15);
  EXPECT_NEAR(m.impact_t_star, centre - width * std::sqrt(std::log(amplitude / 0.5)), 2e-3);
  const v::SensorImpact& s2 = m.sensors[1];
  ASSERT_EQ(s2.sensor, "S2");
  const double interval = 5.0e-5;
  // The sample nearest the centre is at most half a sample away: the pulse there is lower by (δ/W)².
  const double sampling = amplitude * std::pow(0.5 * interval * time_scale / width, 2);
  EXPECT_NEAR(s2.peak_raw, amplitude, sampling);
  const double k = std::max(1.0, std::round(m.filter_window_s / interval));  // impact_pressure.cpp's window
  const double a = (2.0 * std::floor(k / 2.0) + 1.0) * interval * time_scale;  // the centred window's samples
  EXPECT_NEAR(s2.peak_filtered / amplitude, std::sqrt(M_PI) * width / a * std::erf(a / (2.0 * width)), 1e-4);
  EXPECT_NEAR(s2.t_peak_filtered, centre, 1e-3);
  const double pulse = std::sqrt(M_PI) * width * amplitude * rho_g_h / time_scale;
  const double plateau = 0.6 * rho_g_h * (m.impact_t_star + 0.5 - 3.0) / time_scale;
  EXPECT_NEAR(s2.impulse_pa_s, pulse + plateau, 2.0 * 0.6 * rho_g_h * interval);
  // The other sensors scale with their factor; S1 is twice S2.
  EXPECT_NEAR(m.sensors[0].peak_raw, 2.0 * s2.peak_raw, 1e-12);
  EXPECT_NEAR(m.sensors[0].impulse_pa_s, 2.0 * s2.impulse_pa_s, 1e-9 * s2.impulse_pa_s);
}

/// The history windows from T* 3 on see the plateau (P* 0.6, the pulse is e^{−(0.4/0.05)²} ≈ 1e-28 by then), and
/// the band's numbers come from the table: its impact range is where the 97.5 % and 2.5 % curves first exceed
/// P* 0.5 (2.441 and 2.491 in reference_data/README.md's terms), the median curve's impulse is positive and below
/// its peak times the window (1.871 P* over 0.6 T*).
TEST(ImpactMetrics, HistoryWindowsAndTheBandsNumbers) {
  const auto m = v::impact_metrics(pulse_record(3.0, 2.6, 0.05), cell, h0, g, rho0, {}, {}, band(), {});
  ASSERT_EQ(m.s2_history.size(), 3u);
  for (const auto& w : m.s2_history)
    if (w.begin >= 3.0) {
      EXPECT_NEAR(w.simulated, 0.6, 1e-9) << "window [" << w.begin << ", " << w.end << ")";
    }
  EXPECT_NEAR(m.band_impact_early, 2.441, 1e-3);
  EXPECT_NEAR(m.band_impact_late, 2.491, 1e-3);
  EXPECT_GT(m.band_median_impulse_pa_s, 0.0);
  EXPECT_LT(m.band_median_impulse_pa_s, 1.871 * 997.0 * 9.81 * 0.3 * 0.6 / time_scale);
}

/// No impact (the pulse stays below P* 0.5): no impact time, no peaks, and the late check without a wall depth
/// series is not given (NaN), rather than a number from nothing.
TEST(ImpactMetrics, NoImpactGivesNoNumbers) {
  const auto m = v::impact_metrics(pulse_record(0.3, 2.6, 0.05, 0.3), cell, h0, g, rho0, {}, {}, band(), {});
  ASSERT_TRUE(m.present);
  EXPECT_TRUE(std::isnan(m.impact_t_star));
  for (const auto& s : m.sensors) EXPECT_TRUE(std::isnan(s.peak_filtered)) << s.sensor;
  EXPECT_TRUE(std::isnan(m.late_ratio()));
}

/// The late check: S1 reads ρ0 g (h − z_S1) exactly for a wall depth h held at 0.2 m over T* [7, 8], ratio 1.
TEST(ImpactMetrics, LateCheckOfAHydrostaticReading) {
  v::PressureRecord r = pulse_record(3.0, 2.6, 0.05);
  const double h = 0.2, z = 0.003;
  for (std::size_t i = 0; i < r.t_star.size(); ++i) r.mean["S1"][i] = rho0 * g * (h - z);
  const std::vector<double> t = {6.5, 7.0, 7.5, 8.0}, depth = {h / h0, h / h0, h / h0, h / h0};
  std::map<std::string, v::PeakPercentiles> peaks;
  peaks["S1"] = {z, 2.56, 3.12, 4.46};
  const auto m = v::impact_metrics(r, cell, h0, g, rho0, t, depth, band(), peaks);
  EXPECT_NEAR(m.late_depth_m, h, 1e-12);
  EXPECT_NEAR(m.late_ratio(), 1.0, 1e-12);
}

}  // namespace
