// StripSchedule: a deterministic, race-free order for parallel particle-to-grid scatters.
#pragma once

#include "wcbsmpm/weights.hpp"

#include <algorithm>
#include <vector>

namespace wcbsmpm {

/// Groups particles into strips of `width` ≥ q+1 cells along x. A particle in
/// strip s writes only DOFs of x-index [s·w, s·w + 2q], so strips s and s+2
/// never share a DOF: all even strips run in parallel, then all odd ones.
/// Every DOF receives its contributions in the same order (even strip, then
/// odd strip, each in ascending particle index) whatever the thread count,
/// so results are bit-identical for any number of threads.
class StripSchedule {
 public:
  StripSchedule(int n_cells_x, int order)
      : width_(order + 1), n_strips_((n_cells_x + width_ - 1) / width_), offsets_(static_cast<std::size_t>(n_strips_) + 1) {}

  /// Bin the particles by the x-cell of their stencil (a stable counting
  /// sort, O(n), no allocation after the first call).
  template <int Dim, int Order>
  void build(const std::vector<ParticleWeights<Dim, Order>>& weights) {
    std::fill(offsets_.begin(), offsets_.end(), 0);
    strip_of_.resize(weights.size());
    for (std::size_t p = 0; p < weights.size(); ++p) {
      const int s = std::min(weights[p].first[0] / width_, n_strips_ - 1);
      strip_of_[p] = s;
      ++offsets_[static_cast<std::size_t>(s) + 1];
    }
    for (int s = 0; s < n_strips_; ++s) offsets_[static_cast<std::size_t>(s) + 1] += offsets_[static_cast<std::size_t>(s)];
    order_.resize(weights.size());
    cursor_.assign(offsets_.begin(), offsets_.end() - 1);
    for (std::size_t p = 0; p < weights.size(); ++p) order_[cursor_[static_cast<std::size_t>(strip_of_[p])]++] = p;
  }

  /// f(p) for every particle: even strips in parallel, then odd strips.
  template <class F>
  void for_each_particle(F&& f) const {
    for (int colour = 0; colour < 2; ++colour) {
#pragma omp parallel for schedule(static)
      for (int s = colour; s < n_strips_; s += 2)
        for (std::size_t k = offsets_[static_cast<std::size_t>(s)]; k < offsets_[static_cast<std::size_t>(s) + 1]; ++k)
          f(order_[k]);
    }
  }

  int n_strips() const { return n_strips_; }

 private:
  int width_;
  int n_strips_;
  std::vector<std::size_t> offsets_;
  std::vector<std::size_t> cursor_;
  std::vector<int> strip_of_;
  std::vector<std::size_t> order_;
};

}  // namespace wcbsmpm
