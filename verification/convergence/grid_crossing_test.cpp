// The large-amplitude standing wave whose particles cross cells (issue 5, case 2), against the Lagrangian1D reference.
#include "convergence_tolerances.hpp"
#include "lagrangian_1d.hpp"
#include "study_results.hpp"

#include "wcbsmpm/case_config.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace {

namespace tol = wcbsmpm::verification::convergence;
using wcbsmpm::verification::describe;
using wcbsmpm::verification::Lagrangian1D;
using wcbsmpm::verification::load_study;

const char* const tables[] = {"velocity_T4",    "velocity_T2", "velocity_T",  "displacement_T4", "displacement_T2",
                              "displacement_T", "pressure_T4", "pressure_T2", "pressure_T"};

TEST(GridCrossing, LinearMpmErrorGrowsOnceParticlesCrossCells) {
  // q = 1: the basis gradient jumps when a particle crosses a cell face; the
  // error does not fall with refinement (the defect the paper is about).
  for (const char* table : tables) {
    const auto s = load_study("crossing_q1_uniform_ppc2", table);
    SCOPED_TRACE(describe("crossing_q1_uniform_ppc2", s));
    EXPECT_LE(s.order(tol::finest_levels), tol::crossing_q1_max_order);
    EXPECT_GE(s.errors().back(), tol::crossing_q1_min_finest_error);
  }
}

TEST(GridCrossing, QuadraticErrorStaysBounded) {
  for (const char* table : tables) {
    const auto s = load_study("crossing_q2_uniform_ppc2", table);
    SCOPED_TRACE(describe("crossing_q2_uniform_ppc2", s));
    for (const double e : s.errors()) EXPECT_LE(e, tol::crossing_q2_bound);
  }
}

TEST(GridCrossing, ReferenceErrorIsNegligible) {
  // The reference error, estimated from the 1024- and 2048-cell solutions
  // (second order, tested in lagrangian_1d_test), is far below the smallest
  // MPM error of the same quantity and time in either study.
  const auto config = wcbsmpm::load_case(std::string(WCBSMPM_CASES_DIR) + "/acoustic_standing_wave.toml");
  const double L = config.domain_size_m[0], c = config.sound_speed_m_per_s, rho0 = config.rho0_kg_per_m3;
  const double omega = M_PI * c / L, xi = L / 64.0, A = omega * xi;  // the amplitude of the crossing studies
  const double period = 2.0 * L / c;
  const struct {
    const char* tag;
    double fraction;
  } moments[] = {{"T4", 0.25}, {"T2", 0.5}, {"T", 1.0}};
  for (const auto& m : moments) {
    auto u0 = [&](double X) { return A * std::sin(M_PI * X / L); };
    Lagrangian1D coarse(L, rho0, c, config.gamma, 1024, u0), fine(L, rho0, c, config.gamma, 2048, u0);
    coarse.advance_to(m.fraction * period);
    fine.advance_to(m.fraction * period);
    double du = 0, dx = 0, dp = 0;
    constexpr int n = 4096;
    for (int i = 0; i < n; ++i) {
      const double X = (i + 0.5) * L / n;
      du += std::pow(fine.velocity(X) - coarse.velocity(X), 2);
      dx += std::pow(fine.displacement(X) - coarse.displacement(X), 2);
      dp += std::pow(fine.pressure(X) - coarse.pressure(X), 2);
    }
    const double estimate[3] = {std::sqrt(du / n) / A / 3, std::sqrt(dx / n) / xi / 3,
                                std::sqrt(dp / n) / (rho0 * c * A) / 3};
    const char* quantity[3] = {"velocity_", "displacement_", "pressure_"};
    for (int k = 0; k < 3; ++k) {
      double smallest = INFINITY;
      for (const char* study : {"crossing_q1_uniform_ppc2", "crossing_q2_uniform_ppc2"}) {
        const auto s = load_study(study, std::string(quantity[k]) + m.tag);
        smallest = std::min(smallest, *std::min_element(s.errors().begin(), s.errors().end()));
      }
      EXPECT_LE(estimate[k], tol::reference_error_fraction * smallest) << quantity[k] << m.tag;
    }
  }
}

}  // namespace
