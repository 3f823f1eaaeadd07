// Lanes4: four doubles as one GCC/Clang vector, for the transfers' register-wide updates of a DOF record.
#pragma once

#include <cstring>

namespace wcbsmpm {

/// Four doubles that the compiler keeps in one 256-bit register where the
/// target has them (x86-64-v3: AVX2) and in two 128-bit ones otherwise; the
/// arithmetic operators act lane by lane, so a lane's result is the scalar
/// expression's. Why not an Eigen 4-vector: one built from scalars (m_p and
/// m_p v_p, a column of σ_p V_p and a zero lane) goes through the stack, and
/// the 256-bit load of the scalars' 64- and 128-bit stores cannot be
/// forwarded; a Lanes4 built from the same scalars stays in registers
/// (docs/roofline.md, "Records built in registers").
/// Plain arrays of Lanes4, not std::array: GCC drops a vector type's
/// attribute in a template argument.
typedef double Lanes4 __attribute__((vector_size(32)));

/// lanes = p[0, 4) (any alignment; by reference, so that no function passes
/// a 256-bit vector by value in a build without AVX: its ABI differs).
inline void load_lanes(Lanes4& lanes, const double* p) { std::memcpy(&lanes, p, sizeof lanes); }

/// p[0, 4) = lanes.
inline void store_lanes(double* p, const Lanes4& lanes) { std::memcpy(p, &lanes, sizeof lanes); }

}  // namespace wcbsmpm
