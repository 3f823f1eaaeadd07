// Layer 3: the hydrostatic column from the at-rest start, q = 1, 2, 3 at Δ = 0.04, 0.02, 0.01 m, checked at t = 0.5 s
// (the sanitizer build: Δ = 0.04 and 0.02 m to 0.1 s; CMakeLists.txt).
//
// The runs are CTest fixtures of the shipped hydrostatic_column.toml
// (CMakeLists.txt); q = 1 and 2 in the paper's configuration, q = 3 in the
// fixed one (Gauss–Legendre placement, 3 particles per cell per axis; see
// verification/README.md, "The q = 3 pitfall").
#include "hydrostatic_tolerances.hpp"
#include "run_outputs.hpp"
#include "tait_hydrostatics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>
#include <vector>

namespace wcbsmpm::verification::hydrostatic {
namespace {

// The shipped case: a 0.4 m × 0.4 m slip-walled box, water to h = 0.3 m.
constexpr double box_width_m = 0.4, box_height_m = 0.4, water_height_m = 0.3;

struct ColumnRun {
  int order;
  double cell_m;
  const char* name;  // the fixture's run folder
};

std::string label(const testing::TestParamInfo<ColumnRun>& info) { return info.param.name; }
// gtest prints a parameter with this (test names and failure messages).
[[maybe_unused]] void PrintTo(const ColumnRun& run, std::ostream* os) { *os << run.name; }

const std::vector<ColumnRun> all_runs = {
    {1, 0.04, "hydrostatic_q1_d004"}, {1, 0.02, "hydrostatic_q1_d002"}, {1, 0.01, "hydrostatic_q1_d001"},
    {2, 0.04, "hydrostatic_q2_d004"}, {2, 0.02, "hydrostatic_q2_d002"}, {2, 0.01, "hydrostatic_q2_d001"},
    {3, 0.04, "hydrostatic_q3_d004"}, {3, 0.02, "hydrostatic_q3_d002"}, {3, 0.01, "hydrostatic_q3_d001"},
};

// The runs of this build: Δ ≥ WCBSMPM_FINEST_CELL_M, and Δ ≤ cell_m.
std::vector<ColumnRun> runs_finer_than(double cell_m) {
  std::vector<ColumnRun> out;
  for (const auto& r : all_runs)
    if (r.cell_m <= cell_m && r.cell_m >= WCBSMPM_FINEST_CELL_M - 1e-12) out.push_back(r);
  return out;
}

RunOutputs outputs(const ColumnRun& run) { return RunOutputs::named(WCBSMPM_RUNS_DIR, run.name); }

// Properties that hold at every resolution.
class HydrostaticColumn : public testing::TestWithParam<ColumnRun> {};

TEST_P(HydrostaticColumn, RunCompletes) {
  const RunOutputs run = outputs(GetParam());
  EXPECT_EQ(run.status(), "completed");
  EXPECT_GE(run.probe("t").back(), WCBSMPM_COLUMN_END_S - 1e-9);
}

TEST_P(HydrostaticColumn, MaxParticleSpeedStaysBelowBound) {
  const RunOutputs run = outputs(GetParam());
  const auto speed = run.probe("max_speed");  // every 5 ms over the run
  const double worst = *std::max_element(speed.begin(), speed.end());
  EXPECT_LE(worst, tolerance::max_speed_m_per_s);
  const auto final_speed = run.snapshot(run.n_steps()).speed;
  EXPECT_LE(*std::max_element(final_speed.begin(), final_speed.end()), tolerance::max_speed_m_per_s);
}

TEST_P(HydrostaticColumn, TotalMassIsExact) {
  const RunOutputs run = outputs(GetParam());
  const auto mass = run.probe("mass");
  // Particle masses never change and the total is summed in the same order
  // at every sample: the same double, bit for bit.
  for (std::size_t i = 0; i < mass.size(); ++i) EXPECT_EQ(mass[i], mass.front()) << "sample " << i;
  // And it is the mass of the exact Tait column at rest: the bottom pressure
  // balances the weight, m = L_x P(0)/g with P(0) = B[(1 + (γ−1) g h/c²)^{γ/(γ−1)} − 1].
  const ColumnPhysics f;
  const double exact = box_width_m * TaitHydrostatics::of_height(f.rho0, f.c, f.gamma, f.g, water_height_m).mass_per_width;
  EXPECT_NEAR(mass.front(), exact, tolerance::initial_mass_rel * exact);
}

TEST_P(HydrostaticColumn, NoParticleLeavesTheBox) {
  const RunOutputs run = outputs(GetParam());
  const Snapshot s = run.snapshot(run.n_steps());
  ASSERT_EQ(s.size(), run.n_particles());
  for (std::size_t p = 0; p < s.size(); ++p) {
    EXPECT_TRUE(s.x[p] >= 0.0 && s.x[p] <= box_width_m) << "particle " << p << " x = " << s.x[p];
    EXPECT_TRUE(s.y[p] >= 0.0 && s.y[p] <= box_height_m) << "particle " << p << " y = " << s.y[p];
  }
}

TEST_P(HydrostaticColumn, SurfaceHeightStaysWithinATenthOfACell) {
  const RunOutputs run = outputs(GetParam());
  const auto y0 = run.snapshot(0).y, y1 = run.snapshot(run.n_steps()).y;
  const double h0 = *std::max_element(y0.begin(), y0.end()), h1 = *std::max_element(y1.begin(), y1.end());
  EXPECT_NEAR(h1, h0, tolerance::surface_drift_cells * GetParam().cell_m);
}

INSTANTIATE_TEST_SUITE_P(AtRestStart, HydrostaticColumn, testing::ValuesIn(runs_finer_than(1.0)), label);

// The pressure bound of issue 3 applies at Δ ≤ 0.02 m.
class HydrostaticPressure : public testing::TestWithParam<ColumnRun> {};

// Against the exact Tait profile (dP/dy = −ρ(P) g with the column's mass: the
// weak-compressibility correction included) and against ρ0 g (h − y) itself;
// the two differ by ~1.5e-4 relative, far inside the bound.
TEST_P(HydrostaticPressure, ParticlePressureMatchesHydrostaticProfile) {
  const RunOutputs run = outputs(GetParam());
  const Snapshot s = run.snapshot(run.n_steps());
  const double mass_per_width = run.probe("mass").front() / box_width_m;
  const ColumnPhysics f;
  std::vector<double> tait(s.size()), linear(s.size());
  for (std::size_t p = 0; p < s.size(); ++p) {
    tait[p] = tait_hydrostatic_pressure(f, mass_per_width, s.y[p]);
    linear[p] = linear_hydrostatic_pressure(f, water_height_m, s.y[p]);
  }
  EXPECT_LE(relative_l2(s.p, tait), tolerance::pressure_l2) << "against the Tait hydrostatic profile";
  EXPECT_LE(relative_l2(s.p, linear), tolerance::pressure_l2) << "against rho0 g (h - y)";
}

INSTANTIATE_TEST_SUITE_P(AtRestStart, HydrostaticPressure, testing::ValuesIn(runs_finer_than(0.02 + 1e-12)), label);

}  // namespace
}  // namespace wcbsmpm::verification::hydrostatic
