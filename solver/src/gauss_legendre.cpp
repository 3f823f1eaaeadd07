// The n-point Gauss–Legendre rule (particle placement, sensor-face integrals).
#include "wcbsmpm/gauss_legendre.hpp"

#include <cmath>

namespace wcbsmpm {

// Newton iteration on the Legendre polynomial from the Chebyshev guess; converges to round-off in a few steps
// for n <= 16.
void gauss_legendre(int n, std::vector<double>& nodes, std::vector<double>& weights) {
  nodes.assign(static_cast<std::size_t>(n), 0.0);
  weights.assign(static_cast<std::size_t>(n), 0.0);
  for (int k = 0; k < n; ++k) {
    double z = std::cos(M_PI * (k + 0.75) / (n + 0.5)), dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;  // P_{j-1}, P_j from P_0, P_1 by Bonnet's recursion up to j = n
      for (int j = 2; j <= n; ++j) {
        const double p2 = ((2.0 * j - 1.0) * z * p1 - (j - 1.0) * p0) / j;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    nodes[static_cast<std::size_t>(n - 1 - k)] = z;  // ascending order
    weights[static_cast<std::size_t>(n - 1 - k)] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
}

}  // namespace wcbsmpm
