// A block of fluid particles on whole cells of the transfer tests' grid (single_particle.hpp's box).
#pragma once

#include "single_particle.hpp"
#include "wcbsmpm/particles.hpp"

#include <array>
#include <cmath>
#include <cstddef>

namespace wcbsmpm::verification {

/// A block of particles, ppc 2 per cell per axis, filling the cells [lo, hi) of the test grid (in cells), at
/// density rho and velocity v, pressure 0.
template <int Dim>
Particles<Dim> block_of_cells(const Vec<Dim>& lo_cells, const Vec<Dim>& hi_cells, const Vec<Dim>& v, double rho) {
  const Vec<Dim> L = box_size<Dim>();
  const auto N = box_cells<Dim>();
  Vec<Dim> h, lo, step;
  std::array<int, Dim> n{};
  std::size_t total = 1;
  for (int a = 0; a < Dim; ++a) {
    h[a] = L[a] / N[static_cast<std::size_t>(a)];
    lo[a] = lo_cells[a] * h[a];
    step[a] = 0.5 * h[a];
    n[static_cast<std::size_t>(a)] = static_cast<int>(std::lround(2.0 * (hi_cells[a] - lo_cells[a])));
    total *= static_cast<std::size_t>(n[static_cast<std::size_t>(a)]);
  }
  Particles<Dim> particles;
  const double volume = step.prod();
  for (std::size_t k = 0; k < total; ++k) {
    Vec<Dim> x;
    std::size_t rest = k;
    for (int a = 0; a < Dim; ++a) {
      const auto na = static_cast<std::size_t>(n[static_cast<std::size_t>(a)]);
      x[a] = lo[a] + (static_cast<double>(rest % na) + 0.5) * step[a];
      rest /= na;
    }
    particles.add(x, v, rho * volume, rho, 0.0, 0.5 * step);
  }
  return particles;
}

}  // namespace wcbsmpm::verification
