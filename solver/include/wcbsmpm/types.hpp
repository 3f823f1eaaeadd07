// Small fixed-size linear-algebra types and index types shared by the solver.
//
// Naming convention in kernels (the MPM literature's): suffix _p for a
// particle quantity, _I for a DOF (B-spline basis function) quantity, e.g.
// m_I, v_p, S_Ip, grad_S_Ip. Outside kernels, full words.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>

namespace wcbsmpm {

/// Column vector of a spatial dimension (m, m/s, N, ... as the field says).
template <int Dim>
using Vec = Eigen::Matrix<double, Dim, 1>;

/// Square matrix of a spatial dimension (stress in Pa, strain increment).
template <int Dim>
using Mat = Eigen::Matrix<double, Dim, Dim>;

/// Index of a DOF of the tensor-product B-spline space (flat, x fastest).
using DofIndex = std::size_t;

/// Index of a particle.
using ParticleIndex = std::size_t;

}  // namespace wcbsmpm
