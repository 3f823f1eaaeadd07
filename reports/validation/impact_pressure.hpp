// Impact pressure on the downstream wall against Lobovský et al. (2014): the sensors S1–S4 of a run's pressure.csv,
// their first-impact peaks against Table 2, the S2 history against the Fig. 31 band, the impulse, and the probe's
// late consistency with the water depth at the wall (issue 18).
#pragma once

#include "reference_table.hpp"
#include "validation/run_folder.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace wcbsmpm::validation {

/// A run's pressure.csv as the comparison reads it: Pmean_<sensor>, the mean over each sampling interval (Pa), at
/// T*. (P_<sensor>, the sampled step's own reading, is in the file for inspection; nothing here uses it.)
struct PressureRecord {
  std::vector<double> t_star;
  std::map<std::string, std::vector<double>> mean;
  double interval_s = 0.0;  ///< sampling interval (from the first two rows)
};

/// Reads folder/pressure.csv; an empty record (no t_star) if the run has none. \throws std::runtime_error on a file
/// that exists but cannot be read as a table.
PressureRecord load_pressure_record(const std::string& folder);

/// The pressure record of a run: a wcbsmpm run's pressure.csv, else probes.csv's P_S1…P_S4 (run format: each
/// sample taken as the mean over its interval); an empty record when the run has neither. \throws
/// std::runtime_error naming probes.csv when it has some of P_S1…P_S4 but not all four.
PressureRecord pressure_record(const RunData& run);

/// The experiment's peak percentiles per sensor (reference_data/…/pressure_peak_percentiles.csv), P*.
struct PeakPercentiles {
  double z_m = 0.0, p2_5 = 0.0, median = 0.0, p97_5 = 0.0;
};
std::map<std::string, PeakPercentiles> read_peak_percentiles(const std::string& path);

/// What the comparison defines, each once.
struct ImpactDefinitions {
  /// A reading above this P* marks the impact: between the band's pre-impact scatter (±0.014) and its impact
  /// plateau (0.6–1.9). The experiment's S2 impact time range: the first T* at which its 97.5 % and 2.5 %
  /// percentile curves exceed it.
  double impact_level = 0.5;
  /// The first impact: the window [T_imp − before, T_imp + after] (T*) in which the peak is taken and the
  /// impulse integrated; T_imp is each series' own impact time. after = 0.5 covers the band's rise and fall to
  /// its run-up plateau (median 2.60 → 0.8 by T* ≈ 3.1).
  double before = 0.1, after = 0.5;
  /// The filter: a moving mean over Δ/U, U = 2 √(g h0), Ritter's dry-bed front speed: the time the flow needs to
  /// cross one cell, below which the discrete solution has no information on what arrives at the wall (5.8 ms
  /// at Δ = 0.02 m). The raw reading is kept beside it.
  double filter_cells = 1.0;
  /// Windows (T*) of the S2 history against the band: the run-up plateau and the quasi-steady phase before the
  /// reflected wave returns.
  std::vector<std::pair<double, double>> history_windows = {{2.8, 3.2}, {3.2, 4.0}, {4.0, 5.5}};
  /// The late consistency check of the probe: T* ∈ [7, 8], S1 against ρ0 g (h − z_S1) with h the mean depth at
  /// the wall gauge HW; within 10 % (issue 18).
  double late_begin = 7.0, late_end = 8.0, late_tolerance = 0.10;
  std::string wall_gauge = "HW";
};

struct SensorImpact {
  std::string sensor;
  double peak_raw = 0.0;           ///< P*, largest Pmean (the 20 kHz sample's mean) in the impact window
  double peak_filtered = 0.0;      ///< P*, largest filtered reading in the impact window
  double t_peak_filtered = 0.0;    ///< T*
  double impulse_pa_s = 0.0;       ///< ∫ P dt over the impact window (Pa s)
  bool has_reference = false;
  PeakPercentiles reference;       ///< Table 2
};

struct WindowMean {
  double begin = 0.0, end = 0.0;
  double simulated = 0.0;                         ///< mean filtered S2 P*
  double band_p2_5 = 0.0, band_median = 0.0, band_p97_5 = 0.0;  ///< means of the band's curves
  bool inside() const { return simulated >= band_p2_5 && simulated <= band_p97_5; }
};

struct ImpactMetrics {
  bool present = false;            ///< the run has pressure.csv with S1–S4
  double filter_window_s = 0.0;
  double impact_t_star = 0.0;      ///< first T* with filtered S2 P* above the impact level (NaN if never)
  double band_impact_early = 0.0, band_impact_late = 0.0;  ///< the experiment's range (97.5 % and 2.5 % curves)
  double band_median_impulse_pa_s = 0.0;  ///< S2 median curve's impulse over its own impact window, ρ g H = 2934 Pa
  std::vector<SensorImpact> sensors;
  std::vector<WindowMean> s2_history;
  double late_s1_pa = 0.0, late_depth_m = 0.0, late_hydrostatic_pa = 0.0;  ///< NaN when the run ends before
  double late_ratio() const { return late_s1_pa / late_hydrostatic_pa; }
};

/// The comparison for one run: record from load_pressure_record; cell_m the run's Δ, h0_m and g for T* and P*
/// (P* = P/(ρ0 g h0)); wall_depth_t_star / wall_depth_h_star the HW gauge's series from probes.csv (may be empty);
/// band the S2 percentile table (Fig. 31); peaks Table 2.
ImpactMetrics impact_metrics(const PressureRecord& record, double cell_m, double h0_m, double g, double rho0,
                             const std::vector<double>& wall_depth_t_star, const std::vector<double>& wall_depth_h_star,
                             const tables::PressureBand& band, const std::map<std::string, PeakPercentiles>& peaks,
                             const ImpactDefinitions& d = {});

/// One sensor's series as impact_metrics compares it: P* of the run's Pmean (the "raw" reading) and the centred
/// moving mean of it over window_samples = max(1, round(filter window / sampling interval)) samples, fewer at the
/// ends (the "filtered" one), with the filter window d.filter_cells·Δ/(2√(g h0)). Empty without the sensor or with
/// no sampling interval. For the report's figure data (the same definitions as the peaks).
struct SensorSeries {
  std::vector<double> t_star, p_star_raw, p_star_filtered;
  std::size_t window_samples = 0;
  double window_s = 0.0;
};
SensorSeries filtered_sensor_series(const PressureRecord& record, const std::string& sensor, double cell_m, double h0_m,
                                    double g, double rho0, const ImpactDefinitions& d = {});

nlohmann::json to_json(const ImpactMetrics& m);

/// One run's comparison, named.
struct ImpactRow {
  std::string label;  ///< e.g. "q2_d0.02"
  int order = 0;
  double cell_m = 0.0;
  ImpactMetrics metrics;
  std::string series;  ///< RunSettings::series_name
  bool native = true;  ///< a wcbsmpm run ("runs" of impact_pressure.json; else "peer_runs")
};

/// impact_pressure.md: per run the first-impact peaks (raw and filtered) against Table 2, the impact time against
/// the band's, the impulses, the S2 history windows and the late S1 check; then the convergence over Δ per order.
std::string impact_markdown(const std::vector<ImpactRow>& rows, const ImpactDefinitions& d = {});

}  // namespace wcbsmpm::validation
