// Grid<Dim>: the DOF space of the tensor-product B-spline basis (paper Fig. 2b).
#pragma once

#include "wcbsmpm/knot_vector.hpp"
#include "wcbsmpm/parallel_region.hpp"
#include "wcbsmpm/types.hpp"
#include "wcbsmpm/weights.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace wcbsmpm {

/// A box of DOFs: per-axis index ranges [begin, end).
template <int Dim>
struct DofBox {
  std::array<IndexBlock, Dim> range;

  bool empty() const {
    for (const IndexBlock& r : range)
      if (r.begin >= r.end) return true;
    return false;
  }
  /// The DOFs of this box whose x-index is in `columns`.
  DofBox with_columns(IndexBlock columns) const {
    DofBox box = *this;
    box.range[0] = {std::max(range[0].begin, columns.begin), std::min(range[0].end, columns.end)};
    return box;
  }
  /// The smallest box holding both.
  static DofBox hull(const DofBox& a, const DofBox& b) {
    if (a.empty()) return b;
    if (b.empty()) return a;
    DofBox box;
    for (std::size_t i = 0; i < Dim; ++i)
      box.range[i] = {std::min(a.range[i].begin, b.range[i].begin), std::max(a.range[i].end, b.range[i].end)};
    return box;
  }
};

/// f(I) for every DOF of a box, in memory order (I = Σ_a i_a stride[a], y
/// the unit stride, x the largest: Grid): column by column, each column's
/// y-runs contiguous. A thread's share of a grid loop is the box of DOFs
/// that the particles' stencils cover, cut to its columns
/// (StripSchedule::grid_box): one contiguous stretch of each field.
template <int Dim, class Strides, class F>
void for_each_dof_in_box(const DofBox<Dim>& box, const Strides& stride, F&& f) {
  if (box.empty()) return;
  const IndexBlock x = box.range[0], y = box.range[1];
  const IndexBlock z = Dim == 3 ? box.range[Dim - 1] : IndexBlock{0, 1};
  const std::size_t z_stride = Dim == 3 ? stride[Dim - 1] : 0;
  for (std::size_t i = x.begin; i < x.end; ++i)
    for (std::size_t k = z.begin; k < z.end; ++k) {
      const DofIndex run = i * stride[0] + k * z_stride;
      for (DofIndex I = run + y.begin; I < run + y.end; ++I) f(I);
    }
}

/// The box [0, L_0] × … of the computation, its cells and its DOFs.
/// Fields are stored as structures of arrays, indexed by the flat DOF index
/// I = i_1 + n_1·i_0 in 2D and I = i_1 + n_1·(i_2 + n_2·i_0) in 3D: x, the
/// axis the threads split the grid loops and the scatters along
/// (StripSchedule), is the slowest, so that a thread's columns are one
/// contiguous stretch of every field. With x fastest, each thread had a
/// piece of every box row, and on two threads the grid loops took 2–4 times
/// as long per DOF as on one (docs/performance_threads.md).
template <int Dim>
class Grid {
 public:
  /// size: box extents (m); n_cells: cells per axis; order: B-spline order q.
  Grid(const Vec<Dim>& size, const std::array<int, Dim>& n_cells, int order);

  int order() const { return order_; }
  const Vec<Dim>& size() const { return size_; }
  /// Actual cell spacing L_a / N_a per axis (m).
  const Vec<Dim>& spacing() const { return spacing_; }
  int n_cells(int axis) const { return n_cells_[static_cast<std::size_t>(axis)]; }
  /// DOFs per axis, N_a + q.
  int n_dofs(int axis) const { return n_dofs_[static_cast<std::size_t>(axis)]; }
  std::size_t n_dofs() const { return sums_I.size(); }
  std::size_t stride(int axis) const { return stride_[static_cast<std::size_t>(axis)]; }
  const std::array<std::size_t, Dim>& strides() const { return stride_; }
  const std::array<KnotVector, Dim>& knot_vectors() const { return knots_; }

  /// The stride of y, the unit stride, as a constant: the stencil loops then
  /// need no load and no multiplication for it (and GCC made a second copy of
  /// the 3D P2G loop for the case that it is 1).
  static constexpr std::size_t y_stride = 1;
  /// Axes from the unit stride up: y, (z,) x.
  static constexpr std::array<std::size_t, Dim> fastest_first = [] {
    if constexpr (Dim == 2) return std::array<std::size_t, 2>{1, 0};
    else return std::array<std::size_t, 3>{1, 2, 0};
  }();
  /// The per-axis indices (i_0, i_1, …) of the flat DOF index I.
  std::array<int, Dim> dof_indices(DofIndex I) const {
    std::array<int, Dim> i{};
    for (std::size_t a = 0; a < Dim; ++a)
      i[a] = static_cast<int>((I / stride_[a]) % static_cast<std::size_t>(n_dofs_[a]));
    return i;
  }
  /// The DOF a steps along x from I (a stencil row's a-th DOF).
  DofIndex along_x(DofIndex I, int a) const { return along_x(I, a, stride_[0]); }
  /// The same with the x-stride given: for kernels that hold it in a local,
  /// since their stores to the DOF records may alias the grid object.
  static DofIndex along_x(DofIndex I, int a, std::size_t x_stride) { return I + static_cast<std::size_t>(a) * x_stride; }

  /// Flat index of the first DOF of a particle's stencil.
  template <int Order>
  DofIndex first_dof(const ParticleWeights<Dim, Order>& w) const {
    DofIndex I = 0;
    for (int a = 0; a < Dim; ++a) I += static_cast<DofIndex>(w.first[static_cast<std::size_t>(a)]) * stride(a);
    return I;
  }

  /// Every DOF.
  DofBox<Dim> all_dofs() const {
    DofBox<Dim> box;
    for (std::size_t a = 0; a < Dim; ++a) box.range[a] = {0, static_cast<std::size_t>(n_dofs_[a])};
    return box;
  }

  /// The calling thread's band of all the DOFs: a thread_block of the
  /// columns (x-indices), every row.
  DofBox<Dim> thread_band() const {
    return all_dofs().with_columns(thread_block(static_cast<std::size_t>(n_dofs_[0])));
  }

  /// f(I) for every DOF of a box (for_each_dof_in_box).
  template <class F>
  void for_each_dof(const DofBox<Dim>& box, F&& f) const {
    for_each_dof_in_box(box, stride_, f);
  }

  /// Zero the fields that P2G accumulates into. In a parallel region each
  /// thread zeroes a band of columns, then all meet at a barrier.
  void clear();
  /// Zero them on the DOFs of a box only, without a barrier.
  void clear(const DofBox<Dim>& box);

  /// What P2G sums on one DOF (eqs. 5–7), packed in one record of 64 bytes
  /// (32-byte aligned) so that a particle's row of DOFs is one stream of
  /// stores and a DOF's update is two 4-lane multiply-adds, one on each half:
  /// 2D [m_I, 0, (mv)_I | f_I, 0, 0], 3D [m_I, (mv)_I | f_I, 0]. The slots
  /// that stay 0 pad the halves. (2D had 48 bytes and three 2-lane updates a
  /// DOF, since a 4-lane half of a 48-byte record crosses a cache line every
  /// other DOF; the 64-byte form is faster at every order: docs/roofline.md.)
  using Sums = Eigen::Matrix<double, 8, 1>;
  static constexpr int momentum_offset = Dim == 2 ? 2 : 1;
  static constexpr int force_offset = 4;
  /// m_I (kg), (mv)_I (kg m/s) and f_I (N) of the last P2G.
  double m_I(DofIndex I) const { return sums_I[I][0]; }
  auto mv_I(DofIndex I) const { return sums_I[I].template segment<Dim>(momentum_offset); }
  auto f_I(DofIndex I) const { return sums_I[I].template segment<Dim>(force_offset); }

  /// A DOF vector padded to whole SIMD registers: Vec<2> itself in 2D, four
  /// doubles in 3D, the fourth staying 0.
  static constexpr int padded = Dim == 2 ? 2 : 4;
  using Padded = Eigen::Matrix<double, padded, 1>;
  /// What G2P reads on one DOF, [a_I, v_I^{k+1}], each padded: one record,
  /// so that a DOF's share of step 5 is one or two register-wide
  /// multiply-adds.
  using Motion = Eigen::Matrix<double, 2 * padded, 1>;
  /// a_I (m/s²) and v_I^{k+1} (m/s) of the last grid update.
  auto a_I(DofIndex I) { return a_v_I[I].template head<Dim>(); }
  auto a_I(DofIndex I) const { return a_v_I[I].template head<Dim>(); }
  auto v_I(DofIndex I) { return a_v_I[I].template segment<Dim>(padded); }
  auto v_I(DofIndex I) const { return a_v_I[I].template segment<Dim>(padded); }
  /// Remapped momentum (kg m/s) and velocity (m/s) of step 6 (eq. 13).
  auto mv_bar_I(DofIndex I) { return mv_bar_padded_I[I].template head<Dim>(); }
  auto mv_bar_I(DofIndex I) const { return mv_bar_padded_I[I].template head<Dim>(); }
  auto v_bar_I(DofIndex I) { return v_bar_padded_I[I].template head<Dim>(); }
  auto v_bar_I(DofIndex I) const { return v_bar_padded_I[I].template head<Dim>(); }

  /// The box faces that the extent of a particle in the DOF's support meets
  /// (bit 2a: the face x_a = 0, bit 2a + 1: x_a = L_a), set by P2G: a wall
  /// acts on a DOF only once fluid touches the wall (SlipWalls).
  std::vector<std::uint8_t> faces_touched_I;

  // DOF fields, stored for the kernels; read them through the accessors above.
  std::vector<Sums> sums_I;
  std::vector<Motion> a_v_I;
  std::vector<Padded> mv_bar_padded_I;
  std::vector<Padded> v_bar_padded_I;

 private:
  Vec<Dim> size_;
  Vec<Dim> spacing_;
  std::array<int, Dim> n_cells_;
  std::array<int, Dim> n_dofs_;
  std::array<std::size_t, Dim> stride_;
  std::array<KnotVector, Dim> knots_;
  int order_;
};

/// Visit the (q+1)^Dim DOFs of a particle's stencil: f(I, S_Ip, grad_S_Ip).
template <int Dim, int Order, class F>
inline void for_each_stencil_dof(const Grid<Dim>& grid, const ParticleWeights<Dim, Order>& w, F&& f) {
  constexpr int s = Order + 1;
  const DofIndex I0 = grid.first_dof(w);
  if constexpr (Dim == 2) {
    for (int b = 0; b < s; ++b) {
      const DofIndex row = I0 + static_cast<std::size_t>(b) * Grid<Dim>::y_stride;
      const double Sy = w.S[1][b], dSy = w.dS[1][b];
      for (int a = 0; a < s; ++a) {
        const Vec<2> grad(w.dS[0][a] * Sy, w.S[0][a] * dSy);
        f(grid.along_x(row, a), w.S[0][a] * Sy, grad);
      }
    }
  } else {
    static_assert(Dim == 3, "Dim must be 2 or 3");
    const std::size_t nz = grid.stride(2);
    for (int c = 0; c < s; ++c) {
      const double Sz = w.S[2][c], dSz = w.dS[2][c];
      for (int b = 0; b < s; ++b) {
        const DofIndex row = I0 + static_cast<std::size_t>(c) * nz + static_cast<std::size_t>(b) * Grid<Dim>::y_stride;
        const double Syz = w.S[1][b] * Sz, dSy_z = w.dS[1][b] * Sz, Sy_dz = w.S[1][b] * dSz;
        for (int a = 0; a < s; ++a) {
          const Vec<3> grad(w.dS[0][a] * Syz, w.S[0][a] * dSy_z, w.S[0][a] * Sy_dz);
          f(grid.along_x(row, a), w.S[0][a] * Syz, grad);
        }
      }
    }
  }
}

/// The transverse factors of row (b, c) of a particle's stencil (c: the
/// z-index, 3D only): S_t = S[1][b]·S[2][c] and dS_t, the same product with
/// axis k+1 differentiated (2D: S_t = S[1][b], dS_t = {dS[1][b]}).
template <int Dim>
struct RowFactors {
  double S_t;
  std::array<double, Dim - 1> dS_t;
};

template <int Dim, int Order>
inline RowFactors<Dim> stencil_row_factors(const ParticleWeights<Dim, Order>& w, int b, int c) {
  if constexpr (Dim == 2)
    return {w.S[1][b], {w.dS[1][b]}};
  else
    return {w.S[1][b] * w.S[2][c], {w.dS[1][b] * w.S[2][c], w.S[1][b] * w.dS[2][c]}};
}

/// f(I_row, b, c) for each of the (q+1)^(Dim−1) rows along x of the stencil
/// that starts at DOF I0: the row (b, c) holds the DOFs
/// grid.along_x(I_row, a), a = 0..q (2D: c = 0).
template <int Dim, int Order, class F>
inline void for_each_stencil_row_index(const Grid<Dim>& grid, DofIndex I0, F&& f) {
  constexpr int s = Order + 1;
  if constexpr (Dim == 2) {
    for (int b = 0; b < s; ++b) f(I0 + static_cast<std::size_t>(b) * Grid<Dim>::y_stride, b, 0);
  } else {
    const std::size_t z_stride = grid.stride(2);
    for (int c = 0; c < s; ++c)
      for (int b = 0; b < s; ++b)
        f(I0 + static_cast<std::size_t>(c) * z_stride + static_cast<std::size_t>(b) * Grid<Dim>::y_stride, b, c);
  }
}

/// Visit a particle's stencil row by row along x (sum factorisation): for each
/// of the (q+1)^(Dim−1) rows, f(I_row, S_t, dS_t) where the row holds the DOFs
/// grid.along_x(I_row, a), a = 0..q, with S_Ip = S[0][a]·S_t and
/// ∇S_Ip = (dS[0][a]·S_t, S[0][a]·dS_t[0], …): S_t is the product of the
/// transverse factors and dS_t[k] the same product with axis k+1
/// differentiated (stencil_row_factors). Kernels then apply the x-factors in a
/// short inner loop.
template <int Dim, int Order, class F>
inline void for_each_stencil_row(const Grid<Dim>& grid, const ParticleWeights<Dim, Order>& w, F&& f) {
  for_each_stencil_row_index<Dim, Order>(grid, grid.first_dof(w), [&](DofIndex I_row, int b, int c) {
    const RowFactors<Dim> row = stencil_row_factors(w, b, c);
    f(I_row, row.S_t, row.dS_t);
  });
}

}  // namespace wcbsmpm
