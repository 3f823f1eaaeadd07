// Validation metrics on T* time series: curve differences, arrival times, line fits, total variation.
#pragma once

#include "reference_table.hpp"

#include <cstddef>
#include <limits>
#include <vector>

namespace wcbsmpm::validation {

/// A curve value(T*) with strictly increasing T* (an experimental table or a
/// column of a run's probes.csv).
using Series = tables::ReferenceSeries;

inline constexpr double not_found = std::numeric_limits<double>::quiet_NaN();

/// A closed window [begin, end] of dimensionless time T*.
struct Window {
  double begin = 0.0;
  double end = 0.0;
  bool contains(double t_star) const { return t_star >= begin && t_star <= end; }
  double length() const { return end - begin; }
};

/// Statistics of model − reference over a window. All in the units of the
/// curves (L* or H*); NaN when no reference sample falls in the window.
struct CurveDifference {
  double rms = not_found;            ///< sqrt(mean((model − reference)²))
  double max_abs = not_found;        ///< max |model − reference|
  double mean = not_found;           ///< mean(model − reference), the signed bias
  double t_star_of_max = not_found;  ///< T* where max_abs occurs
  std::size_t n_points = 0;          ///< reference samples used
};

/// model − reference at the reference's own samples that lie in `window` and
/// inside the model's T* range; the model is interpolated linearly there
/// (the reference is never interpolated, so its points are the data).
CurveDifference curve_difference(const Series& model, const Series& reference, Window window);

/// First T* ≥ from at which the curve reaches ≥ level, interpolated linearly
/// between the two samples that bracket the crossing (the first sample itself
/// if it already satisfies it). NaN if the curve never reaches the level.
double first_crossing(const Series& curve, double level, double from = -std::numeric_limits<double>::infinity());

/// Least-squares straight line value = intercept + slope·T*.
struct LineFit {
  double intercept = not_found;
  double slope = not_found;
  std::size_t n_points = 0;
};

/// Fit over the samples with T* in window. \throws std::invalid_argument for fewer than 2 samples.
LineFit fit_line(const Series& curve, Window window);

/// T* at which the fitted line reaches value (NaN for a zero slope).
double line_reaches(const LineFit& fit, double value);

/// Rule for the arrival of the wave reflected from the downstream wall at a
/// gauge: the first T* ≥ search_from at which H* has risen by at least `rise`
/// above its running minimum over [search_from, T*] and stays at or above that
/// level for at least `hold` in T* (so a single spray sample does not count).
struct ReflectionRule {
  double search_from = 4.0;  ///< T*; after the first wave has passed every gauge, before anything returns
  double rise = 0.15;        ///< H*; well above the saw-tooth of a particle gauge, below the bore height ≈ 0.4–0.5
  double hold = 0.1;         ///< T*; longer than any single-particle spike, shorter than the bore front
};

/// Arrival T* of the reflected wave by `rule`, interpolated on the rising
/// sample pair; NaN if none.
double reflected_wave_arrival(const Series& gauge, const ReflectionRule& rule);

/// Total variation Σ|H(t_{i+1}) − H(t_i)| of the curve resampled (linearly)
/// at the points of `grid` that lie in window and in the curve's range,
/// divided by the window length: a saw-tooth measure per unit T*. Using the
/// experiment's own sampling grid for both curves makes the numbers comparable.
double total_variation_per_unit_time(const Series& curve, const std::vector<double>& grid, Window window);

/// Linear interpolation of curve at t_star; NaN outside its range.
double value_at(const Series& curve, double t_star);

}  // namespace wcbsmpm::validation
