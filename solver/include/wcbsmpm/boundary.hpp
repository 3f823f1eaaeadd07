// Essential conditions: free-slip walls on the DOFs, and the lifting gate (SPEC §2.4).
#pragma once

#include "wcbsmpm/grid.hpp"
#include "wcbsmpm/parallel_region.hpp"
#include "wcbsmpm/types.hpp"

#include <algorithm>
#include <vector>

namespace wcbsmpm {

/// Free-slip walls on every face of the box (paper step 6). With an open
/// knot vector only the first and last DOF of an axis have a basis function
/// that is non-zero on the wall, so zeroing the wall-normal component there
/// makes the interpolated normal velocity vanish on the wall exactly.
template <int Dim>
class SlipWalls {
 public:
  explicit SlipWalls(const Grid<Dim>& grid);

  /// Zero the wall-normal component of a DOF field (velocity or acceleration).
  /// offset: where the vector starts in a field of DOF records.
  template <class Record>
  void apply(std::vector<Record>& field, int offset = 0) const {
    apply(field, offset, {0, field.size()});
  }

  /// The same on the wall DOFs in [block.begin, block.end) only: a thread
  /// applies the walls to the DOFs it has just updated, with no barrier
  /// between (the lists are in ascending DOF order).
  template <class Record>
  void apply(std::vector<Record>& field, int offset, IndexBlock block) const {
    for (int a = 0; a < Dim; ++a) {
      const std::vector<DofIndex>& dofs = wall_dofs_[static_cast<std::size_t>(a)];
      for (auto I = std::lower_bound(dofs.begin(), dofs.end(), block.begin); I != dofs.end() && *I < block.end; ++I)
        field[*I][offset + a] = 0.0;
    }
  }

  /// DOFs on the two walls normal to axis a, in ascending order.
  const std::vector<DofIndex>& wall_dofs(int axis) const { return wall_dofs_[static_cast<std::size_t>(axis)]; }

 private:
  std::array<std::vector<DofIndex>, Dim> wall_dofs_;
};

/// A thin vertical plate at x = position that rises at `speed` from t = 0,
/// its bottom edge at y = speed·t (axis 1 is vertical). While a particle is
/// above the bottom edge it cannot cross the plate: a particle whose update
/// would take it across is put back on the plate and its x-velocity towards
/// the plate is removed (a particle–plate contact; the remap then carries the
/// stopped velocity to the grid, so the fluid behind the plate compresses
/// and pushes back). speed = 0 is the instantaneous removal.
struct Gate {
  double position = 0.0;  ///< x of the plate (m)
  double speed = 0.0;     ///< lifting speed (m/s); 0 = removed at t = 0
  bool present = false;   ///< no gate at all when false

  /// Height (m) of the bottom edge at time t.
  double bottom(double t) const { return speed * t; }

  /// Whether the plate blocks a particle at height y at time t.
  bool blocks(double y, double t) const { return present && speed > 0.0 && y > bottom(t); }

  /// Enforce the contact for a particle that moved from x_old to x (x, v
  /// are the updated position and velocity). Returns true if it acted.
  template <int Dim>
  bool enforce(double x_old, Vec<Dim>& x, Vec<Dim>& v, double t) const {
    if (!blocks(x[1], t)) return false;
    if (x_old <= position && x[0] > position) {
      x[0] = position;
      if (v[0] > 0.0) v[0] = 0.0;
      return true;
    }
    if (x_old >= position && x[0] < position) {
      x[0] = position;
      if (v[0] < 0.0) v[0] = 0.0;
      return true;
    }
    return false;
  }
};

}  // namespace wcbsmpm
