// Lanes4 and Lanes<N>: doubles as one GCC/Clang vector, for the register-wide updates of a DOF record (the
// transfers) and of a particle's basis values (SpanPolynomials).
#pragma once

#include <cstring>

namespace wcbsmpm {

/// N doubles (N a power of two) as one vector, which the compiler keeps in
/// registers as wide as the target has (x86-64-v3, AVX2: Lanes<2> one
/// 128-bit register, Lanes<4> one 256-bit, Lanes<8> two); the arithmetic
/// operators act lane by lane, so a lane's result is the scalar expression's.
template <int N>
struct LaneVector {
  static_assert(N >= 2 && (N & (N - 1)) == 0, "vector lanes come in powers of two");
  typedef double type __attribute__((vector_size(N * sizeof(double))));
};
template <int N>
using Lanes = typename LaneVector<N>::type;

/// Four doubles, the transfers' half of a DOF record. Why not an Eigen
/// 4-vector: one built from scalars (m_p and m_p v_p, a column of σ_p V_p and
/// a zero lane) goes through the stack, and the 256-bit load of the scalars'
/// 64- and 128-bit stores cannot be forwarded; a Lanes4 built from the same
/// scalars stays in registers (docs/roofline.md, "Records built in
/// registers"). Plain arrays of Lanes4, not std::array: GCC drops a vector
/// type's attribute in a template argument.
using Lanes4 = Lanes<4>;

/// lanes = p[0, N) for a vector of N lanes (any alignment; by reference, so
/// that no function passes a 256-bit vector by value in a build without AVX:
/// its ABI differs).
template <class V>
inline void load_lanes(V& lanes, const double* p) {
  std::memcpy(&lanes, p, sizeof lanes);
}

/// p[0, N) = lanes.
template <class V>
inline void store_lanes(double* p, const V& lanes) {
  std::memcpy(p, &lanes, sizeof lanes);
}

}  // namespace wcbsmpm
