// The digitised Lobovský et al. (2014) H = 300 mm curves and the experimental numbers derived from them.
#pragma once

#include "validation/metrics.hpp"

#include <map>
#include <string>
#include <vector>

namespace wcbsmpm::validation {

/// Experimental curves of reference_data/lobovsky2014_h300/.
struct Experiment {
  Series front;  ///< surge_front.csv, L*(T*), one curve
  /// gauge (H1…H4) → series ("etsin01", "etsin02") → H*(T*); H1 has ETSIN 01 only.
  std::map<std::string, std::map<std::string, Series>> gauges;
};

/// Reads every table. reference_dir is the repository's reference_data/.
/// \throws std::runtime_error naming the file on any read error.
Experiment load_experiment(const std::string& reference_dir);

/// How the experiment's front arrival at the downstream wall is derived: the
/// digitised front ends at T* = 2.4206, L* = 5.078, short of the wall, so a
/// least-squares line through its last points (T* ≥ fit_from) is extrapolated
/// to the wall (reference_data/README.md: 2.591 for T* ≥ 2.0, where the front
/// speed has settled at ≈ 1.70; 2.595 for T* ≥ 2.2; 2.641 for T* ≥ 1.0, which
/// includes the slower acceleration phase and is therefore not used).
struct ExperimentalArrival {
  double fit_from = 2.0;       ///< T*
  LineFit fit;                 ///< L* = intercept + slope·T*
  double wall_l_star = 0.0;    ///< 1.61 / 0.3
  double t_star = not_found;   ///< adopted arrival
  double t_star_fit_from_2_2 = not_found;  ///< sensitivity of the derivation
  double t_star_fit_from_1_0 = not_found;
};

ExperimentalArrival experimental_front_arrival(const Series& front, double wall_l_star);

}  // namespace wcbsmpm::validation
