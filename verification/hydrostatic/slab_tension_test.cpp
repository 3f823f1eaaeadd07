// Known finding (verification/README.md, "The one-cell slab"): at q = 3 a one-cell-thick slab is unstable in z
// under tension. The water of tension_slab_3d.toml is at rest in exact discrete equilibrium (Gauss–Legendre
// layout on every axis, the exact Tait column), with P from 0 to −100 kPa; the same column flipped is in
// compression. Nothing differs between the runs but the sign of the stress, so a z motion that grows in one and
// not in the other is the scheme's response to tension. Asserted the way it is measured, so that a fix fails the
// first test and forces this finding to become a plain bound.
#include "reference_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace {

using wcbsmpm::tables::read_column;

double largest_vz(const std::string& run) {
  const auto vz = wcbsmpm::tables::read_column(std::string(WCBSMPM_RUNS_DIR) + "/" + run + "/probes.csv", "max_abs_vz");
  return vz.empty() ? -1.0 : *std::max_element(vz.begin(), vz.end());
}

// Round-off seeds the z motion at ~1e-13 m/s (the compression run stays there); 1e-9 m/s bounds round-off drift
// over 2e4 steps with a margin of 100, and 1e-6 m/s is 1000 times that: a growth no round-off drift reaches. At
// q = 3 in tension the measured growth is exponential, about ×1000 per 0.03 s (2e-13 m/s at t = 0.03 s, 2.2e-7 at
// 0.15, 1.3e-4 at 0.18, 9.6e-3 at 0.2), so by 0.2 s it is far above 1e-6 on any build.
constexpr double round_off_drift = 1e-9;
constexpr double grown = 1e-6;

TEST(OneCellSlabInTension, CubicSlabBreathesInZUnderTension) { EXPECT_GT(largest_vz("slab_tension_q3"), grown); }

TEST(OneCellSlabInTension, CubicSlabStaysTwoDimensionalUnderCompression) {
  const double vz = largest_vz("slab_compression_q3");
  EXPECT_GE(vz, 0.0);
  EXPECT_LE(vz, round_off_drift);
}

// q = 2 has a single interior z DOF, on the mid-plane; it keeps the slab two-dimensional in tension too.
TEST(OneCellSlabInTension, QuadraticSlabStaysTwoDimensionalUnderTension) {
  const double vz = largest_vz("slab_tension_q2");
  EXPECT_GE(vz, 0.0);
  EXPECT_LE(vz, round_off_drift);
}

}  // namespace
