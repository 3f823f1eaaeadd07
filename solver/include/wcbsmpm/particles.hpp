// Particles<Dim>: the material points, as a structure of arrays.
#pragma once

#include "wcbsmpm/types.hpp"

#include <vector>

namespace wcbsmpm {

/// Material-point state (SI units). Mass is constant; volume follows the
/// density (step 8, V_p = m_p/ρ_p).
template <int Dim>
struct Particles {
  std::vector<Vec<Dim>> x_p;      ///< position x_p^k (m)
  std::vector<Vec<Dim>> X_p;      ///< initial position (m), for displacements
  std::vector<Vec<Dim>> v_p;      ///< velocity (m/s)
  std::vector<double> m_p;        ///< mass (kg)
  std::vector<double> rho_p;      ///< density (kg/m³)
  std::vector<double> V_p;        ///< volume (m³)
  std::vector<double> pressure_p; ///< Tait pressure P_p (Pa)
  std::vector<Mat<Dim>> sigma_p;  ///< Cauchy stress (Pa)

  std::size_t n_particles() const { return x_p.size(); }

  /// Append one particle at rest-frame position x with the given state; its
  /// stress is the isotropic −P of the given pressure.
  void add(const Vec<Dim>& x, const Vec<Dim>& v, double mass, double density, double pressure) {
    x_p.push_back(x);
    X_p.push_back(x);
    v_p.push_back(v);
    m_p.push_back(mass);
    rho_p.push_back(density);
    V_p.push_back(mass / density);
    pressure_p.push_back(pressure);
    sigma_p.push_back(-pressure * Mat<Dim>::Identity());
  }
};

}  // namespace wcbsmpm
