// Tensor-product basis weights of one particle (paper eq. 4).
#pragma once

#include "wcbsmpm/bspline_basis.hpp"
#include "wcbsmpm/types.hpp"

#include <array>

namespace wcbsmpm {

/// S_Ip and ∇S_Ip factors of one particle, per axis: the q+1 non-zero
/// one-dimensional values S[a][r] and derivatives dS[a][r] (1/m) of the
/// functions first[a] + r, r ≤ q (the arrays are padded to
/// SpanPolynomials::lanes, which it writes whole). Computed once per particle
/// per step and reused by P2G, G2P and the remap; fixed size, no allocation.
template <int Dim, int Order>
struct ParticleWeights {
  static constexpr int support = Order + 1;
  std::array<typename SpanPolynomials<Order>::Values, Dim> S;
  std::array<typename SpanPolynomials<Order>::Values, Dim> dS;
  std::array<int, Dim> first;
};

/// The tensor-product B-spline space of the background grid: one
/// SpanPolynomials table per axis.
template <int Dim, int Order>
class TensorBasis {
 public:
  explicit TensorBasis(const std::array<KnotVector, Dim>& axes)
      : axes_{make_axes(axes, std::make_integer_sequence<int, Dim>{})} {}

  const SpanPolynomials<Order>& axis(int a) const { return axes_[static_cast<std::size_t>(a)]; }

  /// Weights of a particle at x (eq. 4: products of the per-axis values).
  void compute(const Vec<Dim>& x, ParticleWeights<Dim, Order>& w) const {
    for (int a = 0; a < Dim; ++a)
      w.first[static_cast<std::size_t>(a)] =
          axes_[static_cast<std::size_t>(a)].evaluate(x[a], w.S[static_cast<std::size_t>(a)], w.dS[static_cast<std::size_t>(a)]);
  }

 private:
  template <int... A>
  static std::array<SpanPolynomials<Order>, Dim> make_axes(const std::array<KnotVector, Dim>& axes,
                                                          std::integer_sequence<int, A...>) {
    return {SpanPolynomials<Order>(axes[A])...};
  }
  std::array<SpanPolynomials<Order>, Dim> axes_;
};

}  // namespace wcbsmpm
