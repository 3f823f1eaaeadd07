// Difference between two particle velocity fields on a common Eulerian bin grid (claim C7).
#pragma once

#include "validation/run_folder.hpp"

namespace wcbsmpm::validation {

/// Result of comparing two snapshots.
struct VelocityFieldDifference {
  double relative_rms = not_found;  ///< sqrt(Σ|v̄a − v̄b|²) / sqrt(Σ(|v̄a|² + |v̄b|²)/2) over common bins
  std::size_t n_common_bins = 0;    ///< bins holding particles of both snapshots
  std::size_t n_bins_a = 0, n_bins_b = 0;  ///< occupied bins of each
};

/// Particle velocities are averaged per square bin of side bin_m (x from 0, y
/// from 0); bins occupied in both snapshots are compared. Particles are not
/// matched one by one: their paths differ between orders, the flow field is
/// what the paper's Fig. 6 compares.
VelocityFieldDifference compare_velocity_fields(const Snapshot& a, const Snapshot& b, double bin_m);

}  // namespace wcbsmpm::validation
