// Lagrangian1D: staggered Lagrangian finite differences with velocity Verlet for the 1D Tait fluid.
#include "lagrangian_1d.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wcbsmpm::verification {

Lagrangian1D::Lagrangian1D(double length, double rho0, double c, double gamma, int n_cells,
                           const std::function<double(double)>& initial_velocity)
    : length_(length), rho0_(rho0), c_(c), gamma_(gamma), h_(length / n_cells), cell_mass_(rho0 * length / n_cells) {
  if (n_cells < 2 || !(length > 0.0)) throw std::invalid_argument("Lagrangian1D needs L > 0 and at least 2 cells");
  const auto n = static_cast<std::size_t>(n_cells);
  x_.resize(n + 1);
  u_.resize(n + 1);
  a_.assign(n + 1, 0.0);
  p_.assign(n, 0.0);
  for (std::size_t j = 0; j <= n; ++j) {
    x_[j] = static_cast<double>(j) * h_;
    u_[j] = (j == 0 || j == n) ? 0.0 : initial_velocity(x_[j]);
  }
  accelerations();
}

double Lagrangian1D::eos_pressure(double rho) const {
  return rho0_ * c_ * c_ / gamma_ * (std::pow(rho / rho0_, gamma_) - 1.0);
}

double Lagrangian1D::internal_energy(double rho) const {
  // ∫ B((ρ/ρ0)^γ − 1)/ρ² dρ from ρ0, B = ρ0 c²/γ.
  const double B = rho0_ * c_ * c_ / gamma_;
  return B / ((gamma_ - 1.0) * rho0_) * (std::pow(rho / rho0_, gamma_ - 1.0) - 1.0) + B * (1.0 / rho - 1.0 / rho0_);
}

void Lagrangian1D::accelerations() {
  const std::size_t n = p_.size();
  for (std::size_t i = 0; i < n; ++i) p_[i] = eos_pressure(cell_mass_ / (x_[i + 1] - x_[i]));
  // Interior node j between cells j−1 and j carries the mass of one cell:
  // m a_j = P_{j−1} − P_j. The wall nodes do not move.
  for (std::size_t j = 1; j < n; ++j) a_[j] = (p_[j - 1] - p_[j]) / cell_mass_;
  a_.front() = a_.back() = 0.0;
}

void Lagrangian1D::advance_to(double t, double cfl) {
  if (t < time_) throw std::invalid_argument("Lagrangian1D::advance_to: t is in the past");
  if (t == time_) return;
  double width = length_, c_max = c_;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const double w = x_[i + 1] - x_[i];
    width = std::min(width, w);
    c_max = std::max(c_max, c_ * std::pow(cell_mass_ / w / rho0_, 0.5 * (gamma_ - 1.0)));
  }
  const double dt_max = cfl * width / c_max;
  const auto steps = static_cast<long long>(std::ceil((t - time_) / dt_max));
  const double dt = (t - time_) / static_cast<double>(steps);
  const std::size_t n = x_.size() - 1;
  for (long long s = 0; s < steps; ++s) {
    for (std::size_t j = 1; j < n; ++j) {
      u_[j] += 0.5 * dt * a_[j];
      x_[j] += dt * u_[j];
    }
    accelerations();
    for (std::size_t j = 1; j < n; ++j) u_[j] += 0.5 * dt * a_[j];
  }
  time_ = t;
}

double Lagrangian1D::nodal(const std::vector<double>& field, double X) const {
  const double s = std::clamp(X / h_, 0.0, static_cast<double>(field.size() - 1));
  const auto j = std::min(static_cast<std::size_t>(s), field.size() - 2);
  const double f = s - static_cast<double>(j);
  return (1.0 - f) * field[j] + f * field[j + 1];
}

double Lagrangian1D::velocity(double X) const { return nodal(u_, X); }

double Lagrangian1D::displacement(double X) const {
  const double s = std::clamp(X / h_, 0.0, static_cast<double>(x_.size() - 1));
  const auto j = std::min(static_cast<std::size_t>(s), x_.size() - 2);
  const double f = s - static_cast<double>(j);
  const double x = (1.0 - f) * x_[j] + f * x_[j + 1];
  return x - X;
}

double Lagrangian1D::pressure(double X) const {
  // Cell i is centred at (i + 1/2) h.
  const double s = X / h_ - 0.5;
  if (s <= 0.0) return p_.front();
  if (s >= static_cast<double>(p_.size() - 1)) return p_.back();
  const auto i = static_cast<std::size_t>(s);
  const double f = s - static_cast<double>(i);
  return (1.0 - f) * p_[i] + f * p_[i + 1];
}

double Lagrangian1D::energy() const {
  // Kinetic energy with the node masses of the momentum equation; the wall
  // nodes are at rest.
  double e = 0.0;
  for (std::size_t j = 1; j + 1 < x_.size(); ++j) e += 0.5 * cell_mass_ * u_[j] * u_[j];
  for (std::size_t i = 0; i < p_.size(); ++i) e += cell_mass_ * internal_energy(cell_mass_ / (x_[i + 1] - x_[i]));
  return e;
}

}  // namespace wcbsmpm::verification
