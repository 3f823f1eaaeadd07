// StripSchedule: a deterministic, race-free order for parallel particle-to-grid scatters, and which thread owns what.
#pragma once

#include "wcbsmpm/grid.hpp"
#include "wcbsmpm/weights.hpp"

#include <algorithm>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace wcbsmpm {

/// Groups particles into strips of `width` ≥ q+1 cells along x. A particle in
/// strip s writes only DOFs of x-index [s·w, s·w + 2q], so strips s and s+2
/// never share a DOF: all even strips can run in parallel, then all odd ones.
/// Every DOF receives its contributions in the same order (even strip, then
/// odd strip, each in ascending particle index) whatever the thread count,
/// so results are bit-identical for any number of threads.
///
/// Ownership: each thread of the step's region owns a slab of consecutive
/// strips holding about 1/T of the particles, and runs every particle loop
/// of the step on its own slab: the scatters (colour by colour inside the
/// slab) and the per-particle loops (for_each_owned_particle, the same split
/// of the strip order). A particle's data and its DOFs then stay in one
/// core's cache from step to step; only the DOFs at a slab edge are shared.
/// (Measured, 2D q = 1, Δ = 0.01 m, P2G: strips handed out round-robin or
/// dynamically took 1.1–1.6 times the 1-thread time on 2 threads, as the
/// DOF rows moved between the cores each colour.) The width is at least 8
/// cells: DOFs are stored x fastest, and strips of q+1 cells put the DOFs of
/// two threads in every cache line of a grid row.
class StripSchedule {
 public:
  template <int Dim>
  StripSchedule(const Grid<Dim>& grid, int order)
      : width_(std::max(order + 1, 8)),
        n_strips_((grid.n_cells(axis) + width_ - 1) / width_),
        offsets_(static_cast<std::size_t>(n_strips_) + 1) {}

  /// Bin the particles by the x-cell of their stencil (a stable counting
  /// sort, O(n), no allocation after the first call) and split the strips
  /// among the threads of the calling region. Called by every thread of the
  /// region (or outside one): the strips in parallel, the sort on one thread.
  template <int Dim, int Order>
  void build(const std::vector<ParticleWeights<Dim, Order>>& weights) {
    const std::size_t n = weights.size();
#pragma omp single
    strip_of_.resize(n);
    for_each_owned_particle(n, [&](std::size_t p) { strip_of_[p] = std::min(weights[p].first[axis] / width_, n_strips_ - 1); });
#pragma omp single
    {
      std::fill(offsets_.begin(), offsets_.end(), 0);
      for (const int s : strip_of_) ++offsets_[static_cast<std::size_t>(s) + 1];
      for (int s = 0; s < n_strips_; ++s) offsets_[static_cast<std::size_t>(s) + 1] += offsets_[static_cast<std::size_t>(s)];
      order_.resize(n);
      cursor_.assign(offsets_.begin(), offsets_.end() - 1);
      for (std::size_t p = 0; p < n; ++p) order_[cursor_[static_cast<std::size_t>(strip_of_[p])]++] = p;
      split_among(team_size());
    }
  }

  /// f(p) for every particle, for a scatter: even strips, barrier, odd
  /// strips, barrier; each thread the strips of its slab.
  template <class F>
  void for_each_particle(F&& f) const {
    const int T = team_size();
    const bool split = slab_begin_.size() == static_cast<std::size_t>(T) + 1;
    const int t = thread();
    for (int colour = 0; colour < 2; ++colour) {
      if (split) {
        for (int s = slab_begin_[static_cast<std::size_t>(t)]; s < slab_begin_[static_cast<std::size_t>(t) + 1]; ++s)
          if (s % 2 == colour) for_strip(s, f);
#pragma omp barrier
      } else {  // not built by this team: strips round-robin
#pragma omp for schedule(static, 1)
        for (int s = colour; s < n_strips_; s += 2) for_strip(s, f);
      }
    }
  }

  /// f(p) for every particle, each thread the particles of (about) its slab,
  /// in strip order; a barrier at the end. Before the first build, in index
  /// order.
  template <class F>
  void for_each_owned_particle(std::size_t n, F&& f) const {
    const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp for schedule(static)
    for (std::ptrdiff_t k = 0; k < count; ++k) f(particle(static_cast<std::size_t>(k), n));
  }

  /// The k-th particle in strip order (k in index order before the first build).
  std::size_t particle(std::size_t k, std::size_t n) const { return order_.size() == n ? order_[k] : k; }

  /// The strip order of the last build: particle indices, strip by strip.
  const std::vector<std::size_t>& order() const { return order_; }
  /// After the caller put the particles in order(): index order is the strip
  /// order now, and particle(k, n) = k until the next build.
  void forget_order() { order_.clear(); }

  int n_strips() const { return n_strips_; }

 private:
  template <class F>
  void for_strip(int s, F& f) const {
    for (std::size_t k = offsets_[static_cast<std::size_t>(s)]; k < offsets_[static_cast<std::size_t>(s) + 1]; ++k) f(order_[k]);
  }

  // Slab t: strips [slab_begin_[t], slab_begin_[t+1]), the strip boundary
  // nearest to where the static split of for_each_owned_particle puts the
  // start of thread t's particles (chunks of ⌈n/T⌉).
  void split_among(int T) {
    slab_begin_.assign(static_cast<std::size_t>(T) + 1, n_strips_);
    slab_begin_[0] = 0;
    const std::size_t n = order_.size(), chunk = (n + static_cast<std::size_t>(T) - 1) / static_cast<std::size_t>(T);
    for (int t = 1; t < T; ++t) {
      const std::size_t target = std::min(n, chunk * static_cast<std::size_t>(t));
      const auto it = std::lower_bound(offsets_.begin(), offsets_.end(), target);
      auto s = static_cast<int>(it - offsets_.begin());
      if (s > 0 && target - offsets_[static_cast<std::size_t>(s) - 1] < offsets_[static_cast<std::size_t>(s)] - target) --s;
      slab_begin_[static_cast<std::size_t>(t)] = std::clamp(s, slab_begin_[static_cast<std::size_t>(t) - 1], n_strips_);
    }
  }

  static int team_size() {
#ifdef _OPENMP
    return omp_get_num_threads();
#else
    return 1;
#endif
  }
  static int thread() {
#ifdef _OPENMP
    return omp_get_thread_num();
#else
    return 0;
#endif
  }

  static constexpr int axis = 0;
  int width_;
  int n_strips_;
  std::vector<std::size_t> offsets_;
  std::vector<std::size_t> cursor_;
  std::vector<int> strip_of_;
  std::vector<std::size_t> order_;
  std::vector<int> slab_begin_;  // T+1 entries for the team that built it
};

}  // namespace wcbsmpm
