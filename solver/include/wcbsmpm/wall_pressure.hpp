// Wall pressure sensors: the pressure the fluid exerts on a sensing face of a wall, from the wall's reaction on
// the DOFs (issue 18; Lobovský et al. 2014's sensors S1–S4 on the downstream wall).
#pragma once

#include "wcbsmpm/grid.hpp"
#include "wcbsmpm/types.hpp"

#include <utility>
#include <vector>

namespace wcbsmpm {

/// A sensing face on a wall of the box: the wall normal to `axis` at 0 (side −1) or at L_axis (side +1); the face
/// is a segment (2D) or a square (3D) of width `size` (m) centred at `centre`, a point of that wall.
template <int Dim>
struct SensorFace {
  int axis = 0;
  int side = 1;
  Vec<Dim> centre = Vec<Dim>::Zero();
  double size = 0.0;
};

/// The force (N; per metre of depth in 2D) that the wall put on the fluid at DOF I during the last step, along
/// +e_axis: the part of m_I a_I that neither the internal force f_I nor gravity made, R_I = m_I a_I − f_I − m_I g
/// (eq. 9 with the wall's term). It is what step 5 passes to the particles (FLIP moves them by Δt Σ_I S_Ip a_I),
/// so Σ_steps Δt Σ_wall R_I is the momentum the particles take from the wall. Zero where no wall acted and on an
/// empty DOF (m_I at most mass_threshold), which the update leaves at rest. Read after a step, before the next
/// one clears the sums.
template <int Dim>
double wall_reaction(const Grid<Dim>& grid, DofIndex I, int axis, const Vec<Dim>& gravity, double mass_threshold) {
  const double m = grid.m_I(I);
  if (!(m > mass_threshold)) return 0.0;
  return m * grid.a_I(I)[axis] - grid.f_I(I)[axis] - m * gravity[axis];
}

/// A pressure sensor: the mean, over its face, of the normal traction that the wall reactions of the last step
/// stand for. The reaction F_J on wall DOF J is the traction's moment against that DOF's basis function on the
/// wall, F_J = ∫ t N_J dA (the consistent nodal force), so F_J / A_J, with A_J = ∫_wall N_J dA, is the traction's
/// N_J-weighted mean: for a traction linear along the wall, its value at c_J, the centroid of N_J (the mean of the
/// q + 2 knots of each axis). The sensor reads the piecewise-linear (bilinear in 3D) interpolant of these values
/// at the centroids, flat beyond the outermost ones, averaged over its face:
///   P = Σ_J w_J F_J,  w_J = ∫_face L_J dA / (|face| A_J),  L_J the hat function of node c_J.
/// It reads a linear traction exactly wherever the face lies among the centroids, and is a positive combination of
/// the F_J / A_J, so a wet patch of a few DOFs at the first impact does not ring into other sensors (a consistent
/// L2 projection, M p = F, would oscillate there). Measured against the alternative, the lumped B-spline field
/// Σ_J (F_J/A_J) N_J: it shifts a linear traction by up to a quarter of a cell (q = 2) near the bed, where c_J
/// and the Greville abscissa differ, and read a column at rest 5 % low in the lowest cell
/// (verification/transfer/wall_pressure_test.cpp). Below the first centroid, Δ/(q+2) above the bed, the reading
/// is the value there: within ρ g Δ/(q+2) of a hydrostatic one.
///
/// Why the reaction and not the particles' pressure in the face's footprint: the reaction is the force the
/// discrete momentum balance applies (its integral over time and wall is the momentum the wall took), and it
/// exists wherever fluid presses on the wall, while a 4.2 mm face holds a particle centre only now and then.
template <int Dim>
class WallPressureProbe {
 public:
  /// Precomputes the weights w_J; throws std::invalid_argument if the face is not on the wall or leaves it.
  WallPressureProbe(const Grid<Dim>& grid, const SensorFace<Dim>& face);

  /// The mean pressure (Pa) on the face during the last step (0 when no wall DOF under it acted): Σ_J w_J F_J
  /// with F_J = −side·R_J, the force of the fluid on the wall along its outward normal.
  double read(const Grid<Dim>& grid, const Vec<Dim>& gravity, double mass_threshold) const {
    double p = 0.0;
    for (const auto& [I, w] : weights_) p += w * wall_reaction(grid, I, axis_, gravity, mass_threshold);
    return 0.0 - side_ * p;  // 0.0 − (+0.0): no "-0" in the files
  }

  /// (DOF, weight) pairs of the wall DOFs whose basis functions overlap the face.
  const std::vector<std::pair<DofIndex, double>>& weights() const { return weights_; }

 private:
  int axis_;
  double side_;
  std::vector<std::pair<DofIndex, double>> weights_;
};

extern template class WallPressureProbe<2>;
extern template class WallPressureProbe<3>;

}  // namespace wcbsmpm
