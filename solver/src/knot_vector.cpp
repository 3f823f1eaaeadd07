// KnotVector: construction, span lookup and Greville abscissae.
#include "wcbsmpm/knot_vector.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace wcbsmpm {

KnotVector KnotVector::open_uniform(double length, int n_cells, int order) {
  if (!(length > 0.0) || n_cells < 1 || order < 1)
    throw std::invalid_argument("open_uniform: need length > 0, n_cells >= 1, order >= 1");
  std::vector<double> knots;
  knots.reserve(static_cast<std::size_t>(n_cells + 2 * order + 1));
  for (int i = 0; i < order; ++i) knots.push_back(0.0);
  // Interior knots as (i / N)·L so that the last one is exactly L.
  for (int i = 0; i <= n_cells; ++i) knots.push_back(length * (static_cast<double>(i) / n_cells));
  for (int i = 0; i < order; ++i) knots.push_back(length);
  return KnotVector(std::move(knots), order);
}

KnotVector::KnotVector(std::vector<double> knots, int order) : knots_(std::move(knots)), order_(order) {
  if (order_ < 1) throw std::invalid_argument("KnotVector: order must be >= 1, got " + std::to_string(order_));
  if (static_cast<int>(knots_.size()) < 2 * order_ + 2)
    throw std::invalid_argument("KnotVector: " + std::to_string(knots_.size()) + " knots are too few for order " +
                                std::to_string(order_));
  if (!std::is_sorted(knots_.begin(), knots_.end()))
    throw std::invalid_argument("KnotVector: knots must be non-decreasing");
  if (!(back() > front())) throw std::invalid_argument("KnotVector: empty parametric range");
}

int KnotVector::find_span(double xi) const {
  const int n = n_basis();
  if (xi >= back()) {
    // Closed right end: the last non-empty span.
    int k = n - 1;
    while (knot(k) == knot(k + 1)) --k;
    return k;
  }
  if (xi <= front()) {
    int k = order_;
    while (knot(k) == knot(k + 1)) ++k;
    return k;
  }
  // Largest k with ξ_k ≤ ξ (then ξ < ξ_{k+1} by construction).
  const auto it = std::upper_bound(knots_.begin() + order_, knots_.begin() + n + 1, xi);
  return static_cast<int>(it - knots_.begin()) - 1;
}

double KnotVector::greville(int i) const {
  double sum = 0.0;
  for (int j = 1; j <= order_; ++j) sum += knot(i + j);
  return sum / order_;
}

}  // namespace wcbsmpm
