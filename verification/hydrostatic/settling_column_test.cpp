// Layer 3, settling start: the column starts at uniform density ρ0 (P = 0) and is released under gravity.
//
// With the physical viscosity only (μ = 1e-3 Pa s) and no artificial damping
// the column does not settle: it oscillates acoustically (period 4h/c = 12 ms)
// with the energy of its initial compression, E0 = L_x (ρ0 g)² h³/(6 ρ0 c²) =
// 1.73e-2 J per metre of depth. These tests record that: energy bounded by E0
// (no spurious generation) and retained after 2 s (no settling), so the
// pressure bound of the at-rest start does not apply (verification/README.md
// gives the numbers). Runs: Δ = 0.04 m, q = 1, 2 (paper's placement) and q = 3
// (the fixed configuration), to 2 s (0.25 s in the sanitizer build; CMakeLists.txt).
#include "hydrostatic_tolerances.hpp"
#include "run_outputs.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace wcbsmpm::verification::hydrostatic {
namespace {

constexpr double box_width_m = 0.4, water_height_m = 0.3;

double compression_energy() {
  const ColumnPhysics f;
  const double w = f.rho0 * f.g;
  return box_width_m * w * w * water_height_m * water_height_m * water_height_m / (6.0 * f.rho0 * f.c * f.c);
}

class SettlingColumn : public testing::TestWithParam<int> {
 protected:
  RunOutputs run() const { return RunOutputs::named(WCBSMPM_RUNS_DIR, fmt::format("settling_q{}_d004", GetParam())); }
};

TEST_P(SettlingColumn, KineticEnergyNeverExceedsInitialCompressionEnergy) {
  const auto energy = run().probe("kinetic_energy");  // every 1 ms over the run
  EXPECT_LE(*std::max_element(energy.begin(), energy.end()), (1.0 + tolerance::settling_energy_excess) * compression_energy());
}

TEST_P(SettlingColumn, DoesNotSettleWithoutDampingWithinTwoSeconds) {
  const RunOutputs r = run();
  ASSERT_EQ(r.status(), "completed");
  const auto t = r.probe("t"), energy = r.probe("kinetic_energy");
  ASSERT_GE(t.back(), WCBSMPM_SETTLING_END_S - 1e-9);
  double last_window = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t.back() - 0.1) last_window = std::max(last_window, energy[i]);
  EXPECT_GE(last_window, tolerance::settling_energy_retained * compression_energy());
}

INSTANTIATE_TEST_SUITE_P(UniformDensityStart, SettlingColumn, testing::Values(1, 2, 3),
                         [](const testing::TestParamInfo<int>& order) { return fmt::format("q{}", order.param); });

}  // namespace
}  // namespace wcbsmpm::verification::hydrostatic
