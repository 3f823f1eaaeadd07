// The verification oracle of the hydrostatic column: the exact Tait pressure profile, written from the column's mass.
// It checks the solver's own TaitEquationOfState::hydrostatic_pressure (the at-rest start) and is kept apart from it.
#pragma once

#include <cmath>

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

}  // namespace wcbsmpm::verification
