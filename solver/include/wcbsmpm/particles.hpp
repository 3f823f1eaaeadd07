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
    /// n entries each, for gather_round.
    void resize(std::size_t n) {
      vectors.resize(n);
      scalars.resize(n);
      matrices.resize(n);
      indices.resize(n);
    }
  };

  /// Reorder: the particle now at index k is the one that was at order[k]
  /// (order: a permutation of 0..n-1). Every field moves with it; each field
  /// swaps its storage with a spare of `buffers`.
  void sort_by(const std::vector<std::size_t>& order, SortBuffers& buffers) {
    buffers.resize(order.size());
    for (int round = 0; round < sort_rounds; ++round) {
      gather_round(round, order, buffers, 0, order.size());
      take_round(round, buffers);
    }
  }

  /// sort_by in rounds, for a team of threads: each round moves one field
  /// into each spare of `buffers` (sized by SortBuffers::resize). In a
  /// round, the threads gather disjoint ranges [begin, end) of the new
  /// indices, spare[k] = field[order[k]], and then, once every range is
  /// gathered, one thread swaps the round's fields with their spares
  /// (take_round). The same result as sort_by, whatever the ranges.
  static constexpr int sort_rounds = 4;
  void gather_round(int round, const std::vector<std::size_t>& order, SortBuffers& buffers, std::size_t begin,
                    std::size_t end) {
    for_each_field_of_round(round, buffers, [&](const auto& field, auto& spare) {
      for (std::size_t k = begin; k < end; ++k) spare[k] = field[order[k]];
    });
  }
  void take_round(int round, SortBuffers& buffers) {
    for_each_field_of_round(round, buffers, [](auto& field, auto& spare) { field.swap(spare); });
  }

 private:
  // The fields of sort round r with their spares: one field per spare in a round (the spare of one round
  // holds, after its swap, the old field, and serves the next).
  template <class F>
  void for_each_field_of_round(int round, SortBuffers& b, F&& f) {
    switch (round) {
      case 0: f(x_p, b.vectors), f(m_p, b.scalars), f(sigma_p, b.matrices), f(id_p, b.indices); break;
      case 1: f(X_p, b.vectors), f(rho_p, b.scalars); break;
      case 2: f(v_p, b.vectors), f(V_p, b.scalars); break;
      case 3: f(half_size_p, b.vectors), f(pressure_p, b.scalars); break;
      default: break;
    }
  }
};

}  // namespace wcbsmpm
