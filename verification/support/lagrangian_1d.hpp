// Lagrangian1D: an independent 1D Lagrangian reference solution of the isentropic Tait fluid between two fixed walls.
#pragma once


#include <functional>
#include <vector>

namespace wcbsmpm::verification {

/// The inviscid weakly compressible fluid of the paper in one dimension, in
/// Lagrangian (mass) coordinates X ∈ [0, L] between two fixed walls:
///   ∂u/∂t = −(1/ρ0) ∂P/∂X,  ∂x/∂t = u,  ρ = ρ0 / (∂x/∂X),
///   P = ρ0 c²/γ · ((ρ/ρ0)^γ − 1)  (the Tait equation, paper eq. 16).
/// Staggered finite differences on a uniform mesh of M cells (nodes carry x
/// and u, cells carry ρ and P), time-stepped by velocity Verlet (kick-drift-
/// kick): second order in space and time, no dissipation. It shares no code
/// with the solver (its own equation of state and kernels), so it is an
/// independent reference for the large-amplitude standing wave, whose
/// particles cross cells.
class Lagrangian1D {
 public:
  /// length L (m); rho0 (kg/m³), c (m/s), gamma: the Tait fluid; n_cells M;
  /// initial_velocity u(X, 0) (m/s); the initial density is ρ0 everywhere.
  Lagrangian1D(double length, double rho0, double c, double gamma, int n_cells,
               const std::function<double(double)>& initial_velocity);

  /// Advance to time t (s) ≥ time() in equal steps no larger than
  /// cfl · min cell width / max sound speed (evaluated at the start).
  void advance_to(double t, double cfl = 0.5);

  double time() const { return time_; }
  int n_cells() const { return static_cast<int>(x_.size()) - 1; }

  /// Velocity u(X) (m/s), displacement x(X) − X (m), linear between nodes.
  double velocity(double X) const;
  double displacement(double X) const;
  /// Pressure (Pa) at X: linear between cell centres, constant over the
  /// half cells at the walls (where ∂P/∂X = 0 because u = 0 there).
  double pressure(double X) const;

  /// Kinetic plus internal energy per unit cross-section (J/m²); the
  /// internal energy per unit mass is e(ρ) = ∫_{ρ0}^{ρ} P/ρ'² dρ'.
  double energy() const;
  /// Current length x_M − x_0 (m); the walls do not move.
  double current_length() const { return x_.back() - x_.front(); }

 private:
  double eos_pressure(double rho) const;
  double internal_energy(double rho) const;  // per unit mass (J/kg)
  void accelerations();                      // a_j from the cell pressures of x_
  // Linear interpolation of a nodal field at X.
  double nodal(const std::vector<double>& field, double X) const;

  double length_, rho0_, c_, gamma_, h_, cell_mass_;
  double time_ = 0.0;
  std::vector<double> x_, u_, a_;  // nodes 0 … M
  std::vector<double> p_;          // cells 0 … M−1
};

}  // namespace wcbsmpm::verification
