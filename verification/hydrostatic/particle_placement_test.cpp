// The block[].placement case option (solver/src/setup.cpp): where make_particles() puts a block's particles.
#include "wcbsmpm/case_config.hpp"
#include "wcbsmpm/setup.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace wcbsmpm {
namespace {

// Sums of ≤ 2e4 positive terms of the block's size: relative round-off
// ≤ 2e4·ε ≈ 4e-12 in the worst ordering.
constexpr double sum_round_off = 1.0e-11;

// The shipped column (0.4 × 0.3 m of water in a 0.4 m box) at a cell size;
// Δ = 0.04 puts the surface mid-cell, Δ = 0.03 (13 cells of 0.0308 m) puts no
// block face but the walls on a grid line.
CaseConfig column(double cell, int ppc, const char* placement) {
  return load_case(std::string(WCBSMPM_CASES_DIR) + "/hydrostatic_column.toml",
                   {fmt::format("domain.cell={}", cell), fmt::format("block[0].ppc={}", ppc),
                    fmt::format("block[0].placement=\"{}\"", placement), "block[0].density=\"uniform\""});
}

Particles<2> particles_of(const CaseConfig& config) {
  const Grid<2> grid = make_grid<2>(config);
  return make_particles<2>(config, grid, make_fluid(config).eos);
}

TEST(ParticlePlacement, VolumesAddUpToTheBlockAndParticlesLieInside) {
  for (const char* placement : {"uniform", "gauss"})
    for (const double cell : {0.04, 0.03, 0.02})
      for (const int ppc : {1, 2, 3, 4}) {
        SCOPED_TRACE(fmt::format("{} placement, cell {}, ppc {}", placement, cell, ppc));
        const Particles<2> p = particles_of(column(cell, ppc, placement));
        double volume = 0.0;
        for (std::size_t i = 0; i < p.n_particles(); ++i) {
          volume += p.V_p[i];
          EXPECT_TRUE(p.x_p[i][0] > 0.0 && p.x_p[i][0] < 0.4 && p.x_p[i][1] > 0.0 && p.x_p[i][1] < 0.3) << "particle " << i;
        }
        EXPECT_NEAR(volume, 0.4 * 0.3, sum_round_off * 0.12);
      }
}

// Gauss placement: in every piece of the block between grid lines the ppc
// points are the Gauss–Legendre rule, exact for polynomials of degree
// ≤ 2·ppc − 1, so Σ V_p y_p^k = L_x·h^{k+1}/(k+1) for those k. For ppc ≤ 2
// the first inexact degree k = 2·ppc misses by ≥ 1e-6 relative (the rule's
// error ~ (Δ/h)^{2 ppc}), which shows the check bites; for more points that
// error sinks towards round-off and is not asserted.
TEST(ParticlePlacement, GaussPointsIntegratePolynomialsExactlyUpToDegreeTwoPpcMinusOne) {
  for (const double cell : {0.04, 0.03})
    for (const int ppc : {1, 2, 3, 4}) {
      SCOPED_TRACE(fmt::format("cell {}, ppc {}", cell, ppc));
      const Particles<2> p = particles_of(column(cell, ppc, "gauss"));
      for (int k = 0; k <= 2 * ppc; ++k) {
        double sum = 0.0;
        for (std::size_t i = 0; i < p.n_particles(); ++i) sum += p.V_p[i] * std::pow(p.x_p[i][1], k);
        const double exact = 0.4 * std::pow(0.3, k + 1) / (k + 1);
        if (k < 2 * ppc) {
          EXPECT_NEAR(sum, exact, sum_round_off * exact) << "degree " << k;
        } else if (ppc <= 2) {
          EXPECT_GT(std::abs(sum - exact), 1e3 * sum_round_off * exact) << "degree " << k;
        }
      }
    }
}

TEST(ParticlePlacement, UniformIsTheDefaultAndTheCellCentreLattice) {
  const CaseConfig config = load_case(std::string(WCBSMPM_CASES_DIR) + "/hydrostatic_column.toml");
  EXPECT_EQ(config.blocks[0].placement, ParticlePlacement::uniform);
  const Particles<2> p = particles_of(config);
  // 2 per cell per axis at the centres of sub-cells of 0.01 m: the first at (0.005, 0.005).
  ASSERT_EQ(p.n_particles(), 40u * 30u);
  EXPECT_NEAR(p.x_p[0][0], 0.005, 1e-15);
  EXPECT_NEAR(p.x_p[0][1], 0.005, 1e-15);
}

TEST(ParticlePlacement, UnknownPlacementIsRejectedNamingTheKey) {
  try {
    load_case(std::string(WCBSMPM_CASES_DIR) + "/hydrostatic_column.toml", {"block[0].placement=\"random\""});
    FAIL() << "no CaseError";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("block[0].placement"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace wcbsmpm
