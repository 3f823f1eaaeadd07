// The q = 3 pitfall (SPEC §7) on the column: the paper's configuration (clamped knots, 2 particles per cell per axis
// at the centres of equal sub-boxes) fails layer 3, by a circulation that grows with refinement. Characterisation.
#include "hydrostatic_tolerances.hpp"
#include "run_outputs.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace wcbsmpm::verification::hydrostatic {
namespace {

constexpr double box_width_m = 0.4;

struct PaperRun {
  double cell_m;
  const char* name;
};
// Coarse to fine (Δ = 0.01 m is reported in verification/README.md, not run here).
const std::vector<PaperRun> paper_runs = {{0.04, "hydrostatic_q3_paper_d004"}, {0.02, "hydrostatic_q3_paper_d002"}};

double pressure_error(const RunOutputs& run) {
  const Snapshot s = run.snapshot(run.n_steps());
  const double mass_per_width = run.probe("mass").front() / box_width_m;
  std::vector<double> tait(s.size());
  for (std::size_t p = 0; p < s.size(); ++p) tait[p] = tait_hydrostatic_pressure(ColumnPhysics{}, mass_per_width, s.y[p]);
  return relative_l2(s.p, tait);
}

double final_max_speed(const RunOutputs& run) {
  const auto speed = run.snapshot(run.n_steps()).speed;
  return *std::max_element(speed.begin(), speed.end());
}

// Measured (verification/README.md): L2 = 0.78, 1.22 (1.79 at Δ = 0.01 m)
// and max speed at 0.5 s 0.11, 0.21 (0.37) m/s at Δ = 0.04, 0.02 m — about
// 100 times the pressure bound and 100–200 times the speed bound.
TEST(PaperCubicConfiguration, FailsThePressureAndSpeedBounds) {
  for (const auto& r : paper_runs) {
    SCOPED_TRACE(r.name);
    const RunOutputs run = RunOutputs::named(WCBSMPM_RUNS_DIR, r.name);
    ASSERT_EQ(run.status(), "completed");
    ASSERT_GE(run.probe("t").back(), WCBSMPM_PAPER_COLUMN_END_S - 1e-9);
    EXPECT_GT(pressure_error(run), tolerance::pressure_l2);
    EXPECT_GT(final_max_speed(run), tolerance::max_speed_m_per_s);
  }
}

// The spurious wall force is a fixed fraction of the wall pressure at every
// Δ while the restoring weight of the near-wall DOFs shrinks with Δ: the
// circulation it drives grows with refinement (SPEC §7).
TEST(PaperCubicConfiguration, SpuriousCirculationGrowsWithRefinement) {
  double coarser = 0.0;
  for (const auto& r : paper_runs) {
    SCOPED_TRACE(r.name);
    const double v = final_max_speed(RunOutputs::named(WCBSMPM_RUNS_DIR, r.name));
    EXPECT_GT(v, coarser);
    coarser = v;
  }
}

}  // namespace
}  // namespace wcbsmpm::verification::hydrostatic
