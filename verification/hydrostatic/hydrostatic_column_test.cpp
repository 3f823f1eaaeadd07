// Layer 3: the hydrostatic column from the at-rest start, q = 1, 2, 3 at Δ = 0.04, 0.02, 0.01 m, checked at t = 0.5 s.
//
// The runs are CTest fixtures of the shipped hydrostatic_column.toml
// (CMakeLists.txt); q = 1 and 2 in the paper's configuration, q = 3 in the
// fixed one (Gauss–Legendre placement, 3 particles per cell per axis; see
// verification/README.md, "The q = 3 pitfall").
#include "hydrostatic_tolerances.hpp"
#include "run_outputs.hpp"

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
constexpr long long final_step = 50000;  // t = 0.5 s at Δt = 1e-5 s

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

std::vector<ColumnRun> runs_finer_than(double cell_m) {
  std::vector<ColumnRun> out;
  for (const auto& r : all_runs)
    if (r.cell_m <= cell_m) out.push_back(r);
  return out;
}

RunOutputs outputs(const ColumnRun& run) { return RunOutputs::named(WCBSMPM_RUNS_DIR, run.name); }

// Properties that hold at every resolution.
class HydrostaticColumn : public testing::TestWithParam<ColumnRun> {};

TEST_P(HydrostaticColumn, RunCompletes) {
  EXPECT_EQ(outputs(GetParam()).status(), "completed");
}

TEST_P(HydrostaticColumn, MaxParticleSpeedStaysBelowBound) {
  const auto speed = outputs(GetParam()).probe("max_speed");  // every 5 ms over [0, 0.5] s
  const double worst = *std::max_element(speed.begin(), speed.end());
  EXPECT_LE(worst, tolerance::max_speed_m_per_s);
  const auto final_speed = outputs(GetParam()).snapshot(final_step).speed;
  EXPECT_LE(*std::max_element(final_speed.begin(), final_speed.end()), tolerance::max_speed_m_per_s);
}

TEST_P(HydrostaticColumn, TotalMassIsExact) {
  const RunOutputs run = outputs(GetParam());
  const auto mass = run.probe("mass");
  // Particle masses never change and the total is summed in the same order
  // at every sample: the same double, bit for bit.
  for (std::size_t i = 0; i < mass.size(); ++i) EXPECT_EQ(mass[i], mass.front()) << "sample " << i;
  // And it is the mass of the exact Tait column at rest: the bottom pressure
  // balances the weight, m = L_x P(h)/g with P(h) = B[(1 + (γ−1) g h/c²)^{γ/(γ−1)} − 1].
  const ColumnPhysics f;
  const double B = f.rho0 * f.c * f.c / f.gamma, e = f.gamma / (f.gamma - 1.0);
  const double exact = box_width_m * B * (std::pow(1.0 + (f.gamma - 1.0) * f.g * water_height_m / (f.c * f.c), e) - 1.0) / f.g;
  EXPECT_NEAR(mass.front(), exact, tolerance::initial_mass_rel * exact);
}

TEST_P(HydrostaticColumn, NoParticleLeavesTheBox) {
  const RunOutputs run = outputs(GetParam());
  const Snapshot s = run.snapshot(final_step);
  ASSERT_EQ(s.size(), run.n_particles());
  for (std::size_t p = 0; p < s.size(); ++p) {
    EXPECT_TRUE(s.x[p] >= 0.0 && s.x[p] <= box_width_m) << "particle " << p << " x = " << s.x[p];
    EXPECT_TRUE(s.y[p] >= 0.0 && s.y[p] <= box_height_m) << "particle " << p << " y = " << s.y[p];
  }
}

TEST_P(HydrostaticColumn, SurfaceHeightStaysWithinATenthOfACell) {
  const RunOutputs run = outputs(GetParam());
  const auto y0 = run.snapshot(0).y, y1 = run.snapshot(final_step).y;
  const double h0 = *std::max_element(y0.begin(), y0.end()), h1 = *std::max_element(y1.begin(), y1.end());
  EXPECT_NEAR(h1, h0, tolerance::surface_drift_cells * GetParam().cell_m);
}

INSTANTIATE_TEST_SUITE_P(AtRestStart, HydrostaticColumn, testing::ValuesIn(all_runs), label);

// The pressure bound of issue 3 applies at Δ ≤ 0.02 m.
class HydrostaticPressure : public testing::TestWithParam<ColumnRun> {};

// Against the exact Tait profile (dP/dy = −ρ(P) g with the column's mass: the
// weak-compressibility correction included) and against ρ0 g (h − y) itself;
// the two differ by ~1.5e-4 relative, far inside the bound.
TEST_P(HydrostaticPressure, ParticlePressureMatchesHydrostaticProfile) {
  const RunOutputs run = outputs(GetParam());
  const Snapshot s = run.snapshot(final_step);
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
