// The n-point Gauss–Legendre rule on [−1, 1].
#pragma once

#include <vector>

namespace wcbsmpm {

/// Nodes (ascending) and weights of the n-point Gauss–Legendre rule on [−1, 1]: exact for polynomials of degree
/// up to 2n − 1.
void gauss_legendre(int n, std::vector<double>& nodes, std::vector<double>& weights);

}  // namespace wcbsmpm
