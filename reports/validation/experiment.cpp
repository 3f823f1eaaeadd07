// Implementation of experiment.hpp.
#include "validation/experiment.hpp"

#include <cmath>
#include <filesystem>
#include <limits>

namespace wcbsmpm::validation {

double front_digitisation_u_l_star() { return front_digitisation_bound_l_star / std::sqrt(3.0); }

Experiment load_experiment(const std::string& reference_dir) {
  const std::string dir = reference_dir + "/lobovsky2014_h300/";
  Experiment e;
  e.front = tables::read_two_column_table(dir + "surge_front.csv", "T_star", "L_star");
  for (const char* gauge : {"H1", "H2", "H3", "H4"})
    for (const char* series : {"etsin01", "etsin02"}) {
      const std::string path = dir + "water_level_" + gauge + "_" + series + ".csv";
      if (std::string(gauge) == "H1" && std::string(series) == "etsin02") continue;  // not measured
      e.gauges[gauge][series] = tables::read_two_column_table(path, "T_star", "H_star");
    }
  return e;
}

ExperimentalArrival experimental_front_arrival(const Series& front, double wall_l_star) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  ExperimentalArrival a;
  a.wall_l_star = wall_l_star;
  a.fit = fit_line(front, {a.fit_from, inf});
  a.t_star = line_reaches(a.fit, wall_l_star);
  a.t_star_fit_from_2_2 = line_reaches(fit_line(front, {2.2, inf}), wall_l_star);
  a.t_star_fit_from_1_0 = line_reaches(fit_line(front, {1.0, inf}), wall_l_star);
  const double onset = std::abs(a.t_star - pressure_onset_t_star) / std::sqrt(3.0);
  const double digitisation = front_digitisation_u_l_star() / a.fit.slope;
  const double fit_window = std::abs(a.t_star_fit_from_2_2 - a.t_star);
  a.u_t_star = std::sqrt(onset * onset + digitisation * digitisation + fit_window * fit_window);
  return a;
}

}  // namespace wcbsmpm::validation
