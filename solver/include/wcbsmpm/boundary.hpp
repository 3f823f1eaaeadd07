// Essential conditions: free-slip walls on the DOFs, and the lifting gate (SPEC §2.4).
#pragma once

#include "wcbsmpm/grid.hpp"
#include "wcbsmpm/parallel_region.hpp"
#include "wcbsmpm/types.hpp"

#include <algorithm>
#include <array>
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
    apply(field, offset, all_);
  }

  /// The same on the DOFs of a box only (Grid::for_each_dof): a thread
  /// applies the walls to the DOFs it has just updated, with no barrier
  /// between.
  template <class Record>
  void apply(std::vector<Record>& field, int offset, const DofBox<Dim>& box) const {
    for (int a = 0; a < Dim; ++a) {
      const std::size_t last = all_.range[static_cast<std::size_t>(a)].end - 1;
      for (const std::size_t wall : {std::size_t{0}, last}) {
        DofBox<Dim> on_wall = box;  // the box's DOFs of index `wall` along a
        IndexBlock& r = on_wall.range[static_cast<std::size_t>(a)];
        r = {std::max(r.begin, wall), std::min(r.end, wall + 1)};
        for_each_dof_in_box(on_wall, stride_, [&](DofIndex I) { field[I][offset + a] = 0.0; });
      }
    }
  }

 private:
  std::array<std::size_t, Dim> stride_;
  DofBox<Dim> all_;  // of the DOFs, those of index 0 and n − 1 along an axis are on its walls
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
