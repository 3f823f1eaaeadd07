// The hydrostatic column's exact Tait pressure profile and the particle pressure error of a Stepper run.
#pragma once

#include "tait_hydrostatics.hpp"

#include <cstddef>
#include <string>

namespace wcbsmpm::verification {

/// Particle pressure error of one hydrostatic run.
struct HydrostaticResult {
  double error = 0.0;           ///< at the end time: ‖P_p − P(y_p)‖ (mass-weighted L2) / (ρ0 g h)
  double error_time_max = 0.0;  ///< the largest of the same over the samples of the run
  double max_speed = 0.0;       ///< largest particle speed at the end (m/s)
  std::size_t n_particles = 0;
};

/// How the column starts.
enum class HydrostaticStart {
  case_file,  ///< as the case says (block.density = "hydrostatic": P = ρ0 g (h − y), linear)
  tait,       ///< P_p = the exact Tait profile at y_p, ρ_p = ρ(P_p), m_p = ρ_p V_p
};

/// One level of a hydrostatic study.
struct HydrostaticLevel {
  int order = 2;
  int particles_per_cell = 2;
  std::string placement = "uniform";  ///< block[0].placement
  double cell_m = 0.02;
  double end_time_s = 0.05;
  HydrostaticStart start = HydrostaticStart::tait;
};

/// Run the hydrostatic case file at one level, with the case's time step.
HydrostaticResult run_hydrostatic(const std::string& case_file, const HydrostaticLevel& level, int threads = 1);

}  // namespace wcbsmpm::verification
