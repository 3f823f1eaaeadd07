// ThreadTimes: where one thread of the step's parallel region spent its time, and at which synchronisation it waited.
#pragma once

#include <array>
#include <cstddef>

namespace wcbsmpm {

/// The places in a step where a thread of its region waits for the others, in the order the step passes them
/// (Stepper::run_kernels, StripSchedule). The scatters and grid updates are named after the stepper's: the
/// schedule counts them since its last build, so the first scatter is P2G and the second G2P + remap.
enum class SyncPoint : std::size_t {
  region_start,               ///< from the master's last clock read before the step (before the region's fork or
                              ///< the barrier after the step before) to the thread's first in the step
  binning,                    ///< the build's first barrier: every thread has counted its particles per strip
  ordering,                   ///< the build's second: every thread has put its particles in strip order
  p2g_flags,                  ///< the strip flags of the first scatter (an odd edge strip waits for its neighbours)
  p2g_barrier,                ///< the barrier that closes it
  grid_update_barrier,        ///< the barrier that closes the first grid update (steps 3–4)
  g2p_remap_flags,            ///< the strip flags of the second scatter (and of any later one)
  g2p_remap_barrier,          ///< the barrier that closes it
  remapped_velocity_barrier,  ///< the barrier that closes the second grid update (the remapped velocity of step 6)
  region_end,                 ///< from the thread's last clock read in the step to the master's first after the
                              ///< barrier that ends it
  count
};

inline constexpr std::size_t n_sync_points = static_cast<std::size_t>(SyncPoint::count);

/// The names bench_waits.csv gives the sync points, in SyncPoint order.
inline constexpr std::array<const char*, n_sync_points> sync_point_names = {
    "region_start", "binning", "ordering", "p2g_flags", "p2g_barrier", "grid_update_barrier",
    "g2p_remap_flags", "g2p_remap_barrier", "remapped_velocity_barrier", "region_end"};

/// Where one thread of the step's region spent its time (s). `waiting`: at the barriers and strip flags of the
/// schedule and for the region's start and end, in all; `waiting_at`: the same per sync point (they add up to
/// `waiting`); `grid`: in the grid loops (the clear before the build, the two grid updates up to their closing
/// barriers), what the grid loops' balance reads; `slab_busy` and `block_busy`: working in the particle loops of
/// its slab (the scatters, flag waits excluded) and of its blocks (weights and binning, stress), what the balances
/// of the particle loops read; `slab_particles` and `block_particles`: the particles in its slab and in its
/// stress loop's block (the weights' and binning's has shares of its own, within a few per cent of it),
/// summed over the steps (busy / particles is its time per particle, and its particles over all threads' its share
/// of the loops).
struct ThreadTimes {
  double waiting = 0.0;
  std::array<double, n_sync_points> waiting_at{};
  double grid = 0.0;
  double slab_busy = 0.0;
  double block_busy = 0.0;
  double slab_particles = 0.0;
  double block_particles = 0.0;

  void wait(SyncPoint point, double seconds) {
    waiting += seconds;
    waiting_at[static_cast<std::size_t>(point)] += seconds;
  }
  ThreadTimes& operator+=(const ThreadTimes& o) {
    waiting += o.waiting;
    for (std::size_t k = 0; k < n_sync_points; ++k) waiting_at[k] += o.waiting_at[k];
    grid += o.grid;
    slab_busy += o.slab_busy;
    block_busy += o.block_busy;
    slab_particles += o.slab_particles;
    block_particles += o.block_particles;
    return *this;
  }
};

}  // namespace wcbsmpm
