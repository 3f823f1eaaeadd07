// Particles<Dim>: the material points, as a structure of arrays.
#pragma once

#include "wcbsmpm/types.hpp"

#include <cstddef>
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
  /// Half the particle's extent along each axis at creation (m): half its
  /// share of the block's lattice (cell/ppc, or its Gauss weight's share of
  /// the cell). A particle is a volume (SPEC §2.4): the gate plate stops its
  /// extent, and a wall acts on it once its extent meets the wall.
  std::vector<Vec<Dim>> half_size_p;
  /// Index at creation. The stepper reorders the particles for memory
  /// locality (sort_by); outputs and messages name a particle by its id.
  std::vector<std::size_t> id_p;

  std::size_t n_particles() const { return x_p.size(); }

  /// Append one particle at rest-frame position x with the given state and
  /// half extents (m; a point by default); its stress is the isotropic −P of
  /// the given pressure.
  void add(const Vec<Dim>& x, const Vec<Dim>& v, double mass, double density, double pressure,
           const Vec<Dim>& half_size = Vec<Dim>::Zero()) {
    x_p.push_back(x);
    X_p.push_back(x);
    v_p.push_back(v);
    m_p.push_back(mass);
    rho_p.push_back(density);
    V_p.push_back(mass / density);
    pressure_p.push_back(pressure);
    sigma_p.push_back(-pressure * Mat<Dim>::Identity());
    half_size_p.push_back(half_size);
    id_p.push_back(id_p.size());
  }

  /// Spare arrays for sort_by, one per field type, reused from call to call.
  struct SortBuffers {
    std::vector<Vec<Dim>> vectors;
    std::vector<double> scalars;
    std::vector<Mat<Dim>> matrices;
    std::vector<std::size_t> indices;
    /// Sized for n particles, so that sort_by allocates nothing.
    void reserve(std::size_t n) {
      vectors.reserve(n);
      scalars.reserve(n);
      matrices.reserve(n);
      indices.reserve(n);
    }
  };

  /// Reorder: the particle now at index k is the one that was at order[k]
  /// (order: a permutation of 0..n-1). Every field moves with it; each field
  /// swaps its storage with a spare of `buffers`.
  void sort_by(const std::vector<std::size_t>& order, SortBuffers& buffers) {
    permute(x_p, order, buffers.vectors);
    permute(X_p, order, buffers.vectors);
    permute(v_p, order, buffers.vectors);
    permute(m_p, order, buffers.scalars);
    permute(rho_p, order, buffers.scalars);
    permute(V_p, order, buffers.scalars);
    permute(pressure_p, order, buffers.scalars);
    permute(sigma_p, order, buffers.matrices);
    permute(half_size_p, order, buffers.vectors);
    permute(id_p, order, buffers.indices);
  }

 private:
  template <class T>
  static void permute(std::vector<T>& field, const std::vector<std::size_t>& order, std::vector<T>& spare) {
    spare.resize(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) spare[k] = field[order[k]];
    field.swap(spare);
  }
};

}  // namespace wcbsmpm
