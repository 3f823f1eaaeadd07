// Implementation of metrics.hpp.
#include "validation/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wcbsmpm::validation {

double value_at(const Series& curve, double t_star) {
  const auto& t = curve.t_star;
  if (t.empty() || !(t_star >= t.front() && t_star <= t.back())) return not_found;
  return tables::interpolate_linear(curve, t_star);
}

CurveDifference curve_difference(const Series& model, const Series& reference, Window window) {
  CurveDifference d;
  double sum = 0.0, sum2 = 0.0, worst = -1.0;
  for (std::size_t i = 0; i < reference.t_star.size(); ++i) {
    const double t = reference.t_star[i];
    if (!window.contains(t)) continue;
    const double m = value_at(model, t);
    if (std::isnan(m)) continue;
    const double e = m - reference.value[i];
    sum += e;
    sum2 += e * e;
    if (std::abs(e) > worst) {
      worst = std::abs(e);
      d.t_star_of_max = t;
    }
    ++d.n_points;
  }
  if (d.n_points == 0) return d;
  const double n = static_cast<double>(d.n_points);
  d.rms = std::sqrt(sum2 / n);
  d.mean = sum / n;
  d.max_abs = worst;
  return d;
}

double first_crossing(const Series& curve, double level, double from) {
  const auto& t = curve.t_star;
  const auto& v = curve.value;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < from || !(v[i] >= level)) continue;
    if (i == 0 || t[i - 1] < from) return t[i];
    const double w = (level - v[i - 1]) / (v[i] - v[i - 1]);
    return t[i - 1] + w * (t[i] - t[i - 1]);
  }
  return not_found;
}

LineFit fit_line(const Series& curve, Window window) {
  double n = 0.0, st = 0.0, sv = 0.0, stt = 0.0, stv = 0.0;
  for (std::size_t i = 0; i < curve.t_star.size(); ++i) {
    const double t = curve.t_star[i], v = curve.value[i];
    if (!window.contains(t)) continue;
    n += 1.0;
    st += t;
    sv += v;
    stt += t * t;
    stv += t * v;
  }
  if (n < 2.0) throw std::invalid_argument("fit_line: fewer than 2 samples of '" + curve.name + "' in the window");
  LineFit f;
  f.n_points = static_cast<std::size_t>(n);
  // Centred form: slope = S_tv / S_tt with S_ab = Σ(a − ā)(b − b̄).
  const double s_tt = stt - st * st / n, s_tv = stv - st * sv / n;
  f.slope = s_tv / s_tt;
  f.intercept = (sv - f.slope * st) / n;
  return f;
}

double line_reaches(const LineFit& fit, double value) {
  if (!(fit.slope != 0.0)) return not_found;
  return (value - fit.intercept) / fit.slope;
}

double reflected_wave_arrival(const Series& gauge, const ReflectionRule& rule) {
  const auto& t = gauge.t_star;
  const auto& v = gauge.value;
  double running_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < rule.search_from) continue;
    running_min = std::min(running_min, v[i]);
    const double level = running_min + rule.rise;
    if (v[i] < level) continue;
    // Candidate: it must stay at or above the level for `hold`.
    bool held = true;
    std::size_t j = i;
    for (; j < t.size() && t[j] <= t[i] + rule.hold; ++j)
      if (v[j] < level) {
        held = false;
        break;
      }
    if (!held || t.back() < t[i] + rule.hold) continue;
    if (i == 0 || t[i - 1] < rule.search_from) return t[i];
    const double w = (level - v[i - 1]) / (v[i] - v[i - 1]);
    return t[i - 1] + w * (t[i] - t[i - 1]);
  }
  return not_found;
}

double total_variation_per_unit_time(const Series& curve, const std::vector<double>& grid, Window window) {
  double tv = 0.0, previous = not_found;
  for (const double t : grid) {
    if (!window.contains(t)) continue;
    const double h = value_at(curve, t);
    if (std::isnan(h)) continue;
    if (!std::isnan(previous)) tv += std::abs(h - previous);
    previous = h;
  }
  return tv / window.length();
}

}  // namespace wcbsmpm::validation
