// Grid<Dim> and SlipWalls<Dim>: construction of the DOF space and of its walls.
#include "wcbsmpm/boundary.hpp"
#include "wcbsmpm/grid.hpp"

#include <algorithm>
#include <cassert>

namespace wcbsmpm {
namespace {

template <int Dim, std::size_t... A>
std::array<KnotVector, Dim> make_knots(const Vec<Dim>& size, const std::array<int, Dim>& n_cells, int order,
                                       std::index_sequence<A...>) {
  return {KnotVector::open_uniform(size[A], n_cells[A], order)...};
}

}  // namespace

template <int Dim>
Grid<Dim>::Grid(const Vec<Dim>& size, const std::array<int, Dim>& n_cells, int order)
    : size_(size),
      n_cells_(n_cells),
      knots_(make_knots<Dim>(size, n_cells, order, std::make_index_sequence<Dim>{})),
      order_(order) {
  for (int a = 0; a < Dim; ++a) {
    const auto i = static_cast<std::size_t>(a);
    spacing_[a] = size_[a] / n_cells_[i];
    n_dofs_[i] = n_cells_[i] + order;
  }
  // y fastest, then z, x slowest (Grid's comment says why).
  std::size_t n = 1;
  for (const std::size_t axis : fastest_first) {
    stride_[axis] = n;
    n *= static_cast<std::size_t>(n_dofs_[axis]);
  }
  assert(stride_[1] == y_stride);
  faces_touched_I.assign(n, 0);
  sums_I.assign(n, Sums::Zero());
  a_v_I.assign(n, Motion::Zero());
  mv_bar_padded_I.assign(n, Padded::Zero());
  v_bar_padded_I.assign(n, Padded::Zero());
}

template <int Dim>
void Grid<Dim>::clear() {
  // Shared out over the calling region's threads: a serial clear is a tenth
  // of a 2-thread step at Δ = 0.01 m.
  clear(thread_band());
#pragma omp barrier
}

template <int Dim>
void Grid<Dim>::clear(const DofBox<Dim>& box) {
  for_each_dof(box, [&](DofIndex I) {
    sums_I[I].setZero();
    mv_bar_padded_I[I].setZero();
    faces_touched_I[I] = 0;
  });
}

template <int Dim>
SlipWalls<Dim>::SlipWalls(const Grid<Dim>& grid, WallContacts contacts)
    : stride_(grid.strides()), all_(grid.all_dofs()), size_(grid.size()), bed_(contacts.bed) {
  contact_.fill(contacts.x_and_y);
  if constexpr (Dim == 3) contact_[2] = contacts.z;
  for (int t = 0; t < Dim - 1; ++t) {
    const KnotVector& knots = grid.knot_vectors()[static_cast<std::size_t>(t == 0 ? 0 : 2)];
    for (int i = 0; i < knots.n_basis(); ++i) bed_length_[static_cast<std::size_t>(t)].push_back(knots.basis_integral(i));
  }
}

template class Grid<2>;
template class Grid<3>;
template class SlipWalls<2>;
template class SlipWalls<3>;

}  // namespace wcbsmpm
