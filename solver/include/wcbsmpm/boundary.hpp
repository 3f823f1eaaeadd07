// Essential conditions: free-slip walls on the DOFs, and the lifting gate (SPEC §2.4).
#pragma once

#include "wcbsmpm/bed_drag.hpp"
#include "wcbsmpm/grid.hpp"
#include "wcbsmpm/parallel_region.hpp"
#include "wcbsmpm/types.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace wcbsmpm {

/// How a wall acts on the wall-normal motion of its DOFs (case key walls.contact).
enum class WallContact {
  /// SPEC §2.4 revised (the default): a wall stops motion into it and never
  /// holds fluid that moves away from it.
  separable,
  /// The first revision: the normal velocity and acceleration of a wall DOF
  /// are zeroed in both directions (a particle that reaches the ceiling stays
  /// on it). Kept for the sensitivity study.
  holding,
  /// Plane flow along this axis (walls.contact_z = "plane", 3D): the velocity
  /// and acceleration along it are zeroed on every DOF, not only on the walls,
  /// so the one-cell-thick slab is the 2D flow computed by the 3D scheme. With
  /// the interior z DOFs free (holding), the slab is a thin 3D flow with z
  /// modes of its own (verification/README.md, "The one-cell slab").
  plane,
};

/// How the walls act, per pair of faces (case keys walls.contact and walls.contact_z).
struct WallContacts {
  WallContact x_and_y = WallContact::separable;  ///< the faces normal to x and to y
  /// The faces normal to z (3D). Holding by default: in the paper's 3D set-up,
  /// one cell thick, they stand for the symmetry planes of a 2D flow (SPEC
  /// §3.1: it must agree with the 2D run), where v_z = 0 holds both ways.
  /// Separable there, a slab in tension (P < 0) leaves both z walls and is no
  /// longer the 2D flow (measured: the smoke test's 3D/2D gap grew to 2e-4).
  /// Holding walls leave the slab's interior z DOFs free; the shipped 3D case
  /// uses plane, which also holds those.
  WallContact z = WallContact::holding;
  /// A shear stress on the bed, the face y = 0 (walls.bed_drag; off by default).
  BedDrag bed;
};

/// The faces of the box [0, size] that a particle's extent, x ± half_size,
/// meets: bit 2a for the face x_a = 0, bit 2a + 1 for x_a = L_a. A particle
/// laid against a wall (its centre half its spacing from it) meets it; the
/// slack, 1e-9 of the box, absorbs the rounding of that centre.
template <int Dim>
inline std::uint8_t faces_touched(const Vec<Dim>& x, const Vec<Dim>& half_size, const Vec<Dim>& size) {
  std::uint8_t bits = 0;
  for (int a = 0; a < Dim; ++a) {
    const double slack = 1.0e-9 * size[a];
    if (x[a] - half_size[a] <= slack) bits |= static_cast<std::uint8_t>(1u << (2 * a));
    if (x[a] + half_size[a] >= size[a] - slack) bits |= static_cast<std::uint8_t>(1u << (2 * a + 1));
  }
  return bits;
}

/// Free-slip walls on every face of the box (paper step 4 and the remap of
/// step 6). With an open knot vector only the first and last DOF of an axis
/// have a basis function that is non-zero on the wall, so the wall-normal
/// component there is the interpolated normal velocity on the wall itself.
template <int Dim>
class SlipWalls {
 public:
  explicit SlipWalls(const Grid<Dim>& grid, WallContacts contacts = {});

  /// How the walls normal to axis a act.
  WallContact contact(int a) const { return contact_[static_cast<std::size_t>(a)]; }

  /// The faces_touched() bits of the separable walls, the only ones whose
  /// contact depends on touching fluid: P2G records no others (in the
  /// one-cell-thick 3D slab every particle touches both holding z walls).
  std::uint8_t faces_in_contact_rule() const {
    std::uint8_t bits = 0;
    for (int a = 0; a < Dim; ++a)
      if (contact(a) == WallContact::separable) bits |= static_cast<std::uint8_t>(3u << (2 * a));
    return bits;
  }

  /// Step 4 on the wall DOFs of `box` (all DOFs by default), after
  /// v_I^{k+1} = v_I + Δt a_I: field[I] holds a_I at a_offset and v_I^{k+1}
  /// at v_offset (the free values, as if there were no wall); touched[I] the
  /// faces that fluid in the DOF's support touches (Grid::faces_touched_I).
  ///
  /// Separable: a wall DOF is in contact this step when fluid touches its
  /// wall (a particle's extent meets it) and moves or is pushed into it (the
  /// normal v_I^{k+1} or a_I points into the wall); it is released when both
  /// point away, i.e. when holding it would take a wall that pulls. In
  /// contact, the wall's reaction stops it: the normal v_I^{k+1} becomes 0 and
  /// a_I the acceleration that does so, a_I − v_I^{k+1}/Δt, so that
  /// v^{k+1} = v + Δt a still holds and step 5 (FLIP) gives the particles the
  /// contact impulse. Measured (2D dam break, q = 2 and 3, Δ = 0.02 m):
  ///  * release on the velocity alone: a wall DOF is released whenever its
  ///    noisy mass-averaged velocity points away; the film that runs up the
  ///    right wall, pressed against it, peels off, and the reflected bore
  ///    reached H4 at T* 5.2 and 4.1 (pre-reflection RMS 0.27 and 0.38; with
  ///    the force also deciding: 5.7, 5.6 and 0.015, 0.016; experiment 6.1);
  ///  * a_I = 0 in contact (the first revision's rule): a particle keeps its
  ///    velocity into a wall, and one on the ceiling never falls back;
  ///  * contact before the fluid touches the wall: the impulse acts on the
  ///    whole support of the wall DOF, the last cell, and stopped the surge
  ///    front there, a cell short of the wall (arrival T* 2.76 and 2.72 instead
  ///    of the experiment's 2.59).
  ///
  /// Holding (the first revision): both normal components are zeroed,
  /// whatever their sign and whether fluid touches the wall. Plane: the
  /// component along the axis is zeroed on every DOF of the box.
  template <class Record>
  void stop_motion_into_walls(std::vector<Record>& field, int a_offset, int v_offset, double dt,
                              const std::vector<std::uint8_t>& touched, const DofBox<Dim>& box) const {
    for_each_plane_axis(box, [&](DofIndex I, int a) {
      field[I][a_offset + a] = 0.0;
      field[I][v_offset + a] = 0.0;
    });
    for_each_wall_dof(box, [&](DofIndex I, int a, double inward, std::uint8_t face) {
      Record& r = field[I];
      if (contact(a) != WallContact::separable) {
        r[a_offset + a] = 0.0;
        r[v_offset + a] = 0.0;
      } else if ((touched[I] & face) && (inward * r[v_offset + a] < 0.0 || inward * r[a_offset + a] < 0.0)) {
        r[a_offset + a] -= r[v_offset + a] / dt;
        r[v_offset + a] = 0.0;
      }
    });
  }
  template <class Record>
  void stop_motion_into_walls(std::vector<Record>& field, int a_offset, int v_offset, double dt,
                              const std::vector<std::uint8_t>& touched) const {
    stop_motion_into_walls(field, a_offset, v_offset, dt, touched, all_);
  }

  /// After step 4, with walls.bed_drag: the bed DOFs of `box` that fluid
  /// wets (its extent meets the bed; with holding walls, every one with
  /// mass) are braked along the bed by BedDrag, v_t^{k+1} ← factor·v_t^{k+1},
  /// and a_I takes the change, Δa_t = Δv_t/Δt, so that step 5 (FLIP) gives
  /// the particles the impulse, as for the normal reaction. A no-op without
  /// walls.bed_drag.
  void brake_on_bed(Grid<Dim>& grid, double dt, double mass_threshold, const DofBox<Dim>& box) const {
    if (!bed_.active() || box.range[1].begin != 0) return;
    constexpr int v_offset = Grid<Dim>::padded;
    const std::size_t k_end = Dim == 3 ? box.range[Dim - 1].end : 1;
    for (std::size_t k = Dim == 3 ? box.range[Dim - 1].begin : 0; k < k_end; ++k) {
      for (std::size_t i = box.range[0].begin; i < box.range[0].end; ++i) {
        const DofIndex I = i * stride_[0] + (Dim == 3 ? k * stride_[Dim - 1] : 0);
        const double m_I = grid.m_I(I);
        const bool wetted = contact(1) == WallContact::holding || (grid.faces_touched_I[I] & bed_face);
        if (!wetted || m_I <= mass_threshold) continue;
        auto& r = grid.a_v_I[I];
        double speed_sq = 0.0;
        for (int a = 0; a < Dim; ++a)
          if (a != 1) speed_sq += r[v_offset + a] * r[v_offset + a];
        const double area = bed_length_[0][i] * (Dim == 3 ? bed_length_[1][k] : 1.0);
        const double factor = bed_.braking_factor(std::sqrt(speed_sq), area, m_I, dt);
        for (int a = 0; a < Dim; ++a) {
          if (a == 1) continue;
          const double dv = (factor - 1.0) * r[v_offset + a];
          r[v_offset + a] += dv;
          r[a] += dv / dt;
        }
      }
    }
  }

  /// Step 6 on the wall DOFs of `box`: the remapped velocity v̄_I
  /// (v_bar[I] at v_bar_offset) of a DOF that step 4 held in contact (its
  /// normal v_I^{k+1}, motion[I] at v_offset, is then 0) has no normal
  /// component; a DOF that step 4 released keeps it unless it points into
  /// the wall; one that no fluid touches keeps it. Holding: zero whatever its
  /// sign; plane: zero on every DOF. The contact is decided once a step, by the momentum update:
  /// deciding it again on v̄_I alone lets the acoustic noise of a column at
  /// rest release the bed every other step, and the strain rate of those
  /// one-sided releases decompressed the bottom of the at-rest column by 10 %
  /// in 0.5 s (q = 2, Δ = 0.02 m).
  template <class Record, class MotionRecord>
  void stop_remapped_velocity(std::vector<Record>& v_bar, int v_bar_offset, const std::vector<MotionRecord>& motion,
                              int v_offset, const std::vector<std::uint8_t>& touched, const DofBox<Dim>& box) const {
    for_each_plane_axis(box, [&](DofIndex I, int a) { v_bar[I][v_bar_offset + a] = 0.0; });
    for_each_wall_dof(box, [&](DofIndex I, int a, double inward, std::uint8_t face) {
      double& v = v_bar[I][v_bar_offset + a];
      if (contact(a) != WallContact::separable) {
        v = 0.0;
      } else if (touched[I] & face) {
        const bool released = inward * motion[I][v_offset + a] > 0.0;
        if (!released || inward * v < 0.0) v = 0.0;
      }
    });
  }
  template <class Record, class MotionRecord>
  void stop_remapped_velocity(std::vector<Record>& v_bar, int v_bar_offset, const std::vector<MotionRecord>& motion,
                              int v_offset, const std::vector<std::uint8_t>& touched) const {
    stop_remapped_velocity(v_bar, v_bar_offset, motion, v_offset, touched, all_);
  }

  /// After step 5: a particle whose update took its centre across a wall is
  /// put back on the wall and loses its velocity into it. The DOF conditions
  /// make the normal velocity vanish on the wall, so a centre approaches a
  /// wall but reaches it only by rounding (one ulp through the ceiling ended
  /// a q = 3 dam break); a particle exactly on the wall is inside the box.
  /// Returns true if it acted.
  bool keep_inside(Vec<Dim>& x, Vec<Dim>& v) const {
    bool acted = false;
    for (int a = 0; a < Dim; ++a) {
      if (x[a] < 0.0) {
        x[a] = 0.0;
        v[a] = std::max(v[a], 0.0);
        acted = true;
      } else if (x[a] > size_[a]) {
        x[a] = size_[a];
        v[a] = std::min(v[a], 0.0);
        acted = true;
      }
    }
    return acted;
  }

 private:
  // f(I, axis, inward, face) for every DOF of `box` on a wall: inward = +1
  // on the wall at 0 of the axis, −1 on the wall at L (the inward normal's
  // sign); face: the wall's bit of faces_touched().
  template <class F>
  void for_each_wall_dof(const DofBox<Dim>& box, F&& f) const {
    for (int a = 0; a < Dim; ++a) {
      const std::size_t last = all_.range[static_cast<std::size_t>(a)].end - 1;
      for (const std::size_t wall : {std::size_t{0}, last}) {
        DofBox<Dim> on_wall = box;  // the box's DOFs of index `wall` along a
        IndexBlock& r = on_wall.range[static_cast<std::size_t>(a)];
        r = {std::max(r.begin, wall), std::min(r.end, wall + 1)};
        const double inward = wall == 0 ? 1.0 : -1.0;
        const auto face = static_cast<std::uint8_t>(1u << (2 * a + (wall == 0 ? 0 : 1)));
        for_each_dof_in_box(on_wall, stride_, [&](DofIndex I) { f(I, a, inward, face); });
      }
    }
  }

  // f(I, a) for every DOF of `box` and every axis a of plane flow.
  template <class F>
  void for_each_plane_axis(const DofBox<Dim>& box, F&& f) const {
    for (int a = 0; a < Dim; ++a)
      if (contact(a) == WallContact::plane) for_each_dof_in_box(box, stride_, [&](DofIndex I) { f(I, a); });
  }

  std::array<std::size_t, Dim> stride_;
  DofBox<Dim> all_;  // of the DOFs, those of index 0 and n − 1 along an axis are on its walls
  Vec<Dim> size_;
  std::array<WallContact, Dim> contact_;  // per axis
  static constexpr std::uint8_t bed_face = 1u << 2;  // faces_touched() bit of y = 0
  BedDrag bed_;
  // KnotVector::basis_integral of each DOF along x and (3D) z: the bed area
  // of DOF (i, 0, k) is their product.
  std::array<std::vector<double>, Dim - 1> bed_length_;
};

/// Where the gate plate meets a particle (case key gate.contact).
enum class GateContact {
  /// SPEC §2.4 (the default): a particle is a volume; the plate stops it when
  /// its extent along x, centre ± its half width, meets the plate.
  extent,
  /// The plate stops a particle's centre (the first revision; the column's
  /// last particles then creep half a spacing into the plate before it lifts).
  centre,
};

/// A thin vertical plate at x = position that rises at `speed` from t = 0,
/// its bottom edge at y = speed·t (axis 1 is vertical). While a particle's
/// centre is above the bottom edge it cannot cross the plate: a particle
/// whose update would take its extent across is put back in contact with the
/// plate and its x-velocity towards the plate is removed (a particle–plate
/// contact; the remap then carries the stopped velocity to the grid, so the
/// fluid behind the plate compresses and pushes back). speed = 0 is the
/// instantaneous removal.
struct Gate {
  double position = 0.0;  ///< x of the plate (m)
  double speed = 0.0;     ///< lifting speed (m/s); 0 = removed at t = 0
  bool present = false;   ///< no gate at all when false
  GateContact contact = GateContact::extent;

  /// Height (m) of the bottom edge at time t.
  double bottom(double t) const { return speed * t; }

  /// Whether the plate blocks a particle at height y at time t.
  bool blocks(double y, double t) const { return present && speed > 0.0 && y > bottom(t); }

  /// Enforce the contact for a particle of half width half_width (m, along x)
  /// whose centre moved from x_old to x (x, v are the updated position and
  /// velocity). The side is that of the centre before the update. Returns
  /// true if it acted.
  template <int Dim>
  bool enforce(double x_old, double half_width, Vec<Dim>& x, Vec<Dim>& v, double t) const {
    if (!blocks(x[1], t)) return false;
    const double reach = contact == GateContact::extent ? half_width : 0.0;
    if (x_old <= position && x[0] + reach > position) {
      x[0] = position - reach;
      if (v[0] > 0.0) v[0] = 0.0;
      return true;
    }
    if (x_old >= position && x[0] - reach < position) {
      x[0] = position + reach;
      if (v[0] < 0.0) v[0] = 0.0;
      return true;
    }
    return false;
  }
};

}  // namespace wcbsmpm
