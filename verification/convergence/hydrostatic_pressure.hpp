// The hydrostatic column's exact Tait pressure profile and the particle pressure error of a Stepper run.
#pragma once


#include <cmath>
#include <string>

namespace wcbsmpm::verification {

/// Exact equilibrium of the Tait fluid (B = ρ0c²/γ) under gravity g in a
/// column of mass m per unit width (kg/m²): dP/dy = −ρ(P) g with P(h) = 0
/// integrates to (1 + P/B)^{(γ−1)/γ} = 1 + (γ−1) g (h − y)/c², and the
/// bottom pressure is the weight, P(0) = m g, which fixes the height h.
struct TaitHydrostatics {
  double rho0, c, gamma, g;
  double mass_per_width;  ///< kg/m²

  double bulk() const { return rho0 * c * c / gamma; }  ///< B (Pa)
  /// The column of this fluid whose free surface is at height h (m).
  static TaitHydrostatics of_height(double rho0, double c, double gamma, double g, double h) {
    TaitHydrostatics t{rho0, c, gamma, g, 0.0};
    t.mass_per_width = t.bulk() * (std::pow(1.0 + (gamma - 1.0) * g * h / (c * c), gamma / (gamma - 1.0)) - 1.0) / g;
    return t;
  }
  /// Height of the free surface (m).
  double height() const {
    const double p0 = mass_per_width * g;
    return c * c / ((gamma - 1.0) * g) * (std::pow(1.0 + p0 / bulk(), (gamma - 1.0) / gamma) - 1.0);
  }
  /// Pressure (Pa) at height y (m) below the surface; 0 above it.
  double pressure(double y) const {
    const double depth = height() - y;
    if (depth <= 0.0) return 0.0;
    return bulk() * (std::pow(1.0 + (gamma - 1.0) * g * depth / (c * c), gamma / (gamma - 1.0)) - 1.0);
  }
};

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
