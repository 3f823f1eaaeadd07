// End-to-end checks of the solver on the coarse (Δ = 0.04 m) Lobovský dam break to T* = 1.
#include "reference_table.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using wcbsmpm::tables::read_column;

std::string run_dir(const std::string& name) { return std::string(WCBSMPM_RUNS_DIR) + "/" + name; }

std::vector<double> probe(const std::string& run, const std::string& column) {
  return wcbsmpm::tables::read_column(run_dir(run) + "/probes.csv", column);
}

nlohmann::json manifest(const std::string& run) {
  std::ifstream in(run_dir(run) + "/manifest.json");
  return nlohmann::json::parse(in);
}

// Particle masses are constant and no particle is created or lost, so the
// total mass is a sum of the same numbers at every sample; it may differ
// only by the rounding of summing ~1e3 terms: 1e-12 relative.
constexpr double mass_round_off = 1e-12;

TEST(DamBreakSmoke, RunCompletesAndWritesEveryOutput) {
  for (const char* run : {"dambreak_d004_2d", "dambreak_d004_3d"}) {
    SCOPED_TRACE(run);
    const auto m = manifest(run);
    EXPECT_EQ(m["status"], "completed");
    EXPECT_TRUE(fs::exists(run_dir(run) + "/probes.csv"));
    EXPECT_FALSE(fs::exists(run_dir(run) + "/probes.csv.part"));
    EXPECT_TRUE(fs::exists(run_dir(run) + "/particles.pvd"));
    EXPECT_GT(m["ms_per_step"].get<double>(), 0.0);
    const auto T = probe(run, "T_star");
    EXPECT_GE(T.back(), 1.0);
    for (const char* gauge : {"H_H1", "H_H2", "H_H3", "H_H4"}) EXPECT_EQ(probe(run, gauge).size(), T.size()) << gauge;
  }
}

TEST(DamBreakSmoke, MassIsConservedToRoundOff) {
  const auto mass = probe("dambreak_d004_2d", "mass");
  for (const double m : mass) EXPECT_NEAR(m, mass.front(), mass_round_off * mass.front());
  // The column is 0.6 m × 0.3 m of water at ρ0 = 1000 kg/m³: 180 kg per metre.
  EXPECT_NEAR(mass.front(), 180.0, mass_round_off * 180.0);
}

TEST(DamBreakSmoke, FrontAdvancesAndColumnFalls) {
  const auto L = probe("dambreak_d004_2d", "L_star");
  const auto H1 = probe("dambreak_d004_2d", "H_H1");
  // The front cannot recede while the column collapses; a particle may jitter
  // by a fraction of its spacing (Δ/2 = 0.02 m, L* 0.067) between samples.
  constexpr double jitter = 0.5 * 0.04 / 0.3;
  for (std::size_t i = 1; i < L.size(); ++i) EXPECT_GE(L[i], L[i - 1] - jitter) << "sample " << i;
  // By T* = 1 the front has left the gate (L* = 2) by well over one cell
  // (Ritter's bound 2 T* = 2 would be reached by an inviscid instant release;
  // the experiment is at 2.8); the column top has fallen.
  EXPECT_GT(L.back(), 2.0 + 2 * 0.04 / 0.3);
  EXPECT_LT(L.back(), 2.0 + 2.0 * 1.0);
  EXPECT_LT(H1.back(), H1.front());
}

// The 2D runs and the 3D slabs of the same order: the shipped plane slab and the free slab (interior z DOFs free,
// z layers at the Gauss points).
struct SlabRuns {
  const char* two_d;
  const char* plane;
  const char* free;
};
constexpr SlabRuns slab_runs[] = {{"dambreak_d004_2d_q1", "dambreak_d004_3d_q1", "dambreak_d004_3d_free_q1"},
                                  {"dambreak_d004_2d", "dambreak_d004_3d", "dambreak_d004_3d_free_q2"},
                                  {"dambreak_d004_2d_q3", "dambreak_d004_3d_q3", "dambreak_d004_3d_free_q3"}};

TEST(DamBreakSmoke, ThreeDimensionalOneCellThickEqualsTwoDimensional) {
  // With slip walls in z and a z-symmetric particle layout, every field is uniform in z and the 3D scheme
  // reduces to the 2D one exactly; the runs can differ only by round-off, amplified by the flow. 1e-9 in L* and
  // H* (a millionth of a particle spacing) bounds that with a wide margin and would catch any real difference in
  // the 3D kernels.
  constexpr double round_off_allowance = 1e-9;
  for (const auto& runs : slab_runs) {
    for (const char* slab : {runs.plane, runs.free}) {
      for (const char* column : {"L_star", "H_H1", "H_H2", "kinetic_energy"}) {
        SCOPED_TRACE(std::string(slab) + " " + column);
        const auto a = probe(runs.two_d, column);
        const auto b = probe(slab, column);
        ASSERT_EQ(a.size(), b.size());
        // 3D energies are for the tank's depth in the case (0.02 m), 2D per metre of depth.
        const double scale = std::string(column) == "kinetic_energy" ? 1.0 / 0.02 : 1.0;
        for (std::size_t i = 0; i < a.size(); ++i)
          EXPECT_NEAR(a[i], scale * b[i], round_off_allowance * std::max(1.0, std::abs(a[i]))) << "sample " << i;
      }
    }
  }
}

TEST(DamBreakSmoke, OneCellThickSlabStaysTwoDimensional) {
  // The plane slab has no z motion by construction (v_z = 0 on every DOF): exactly 0. The free slab keeps v_z and
  // the z displacement at round-off because its Gauss z layers make the particle sums of ∂S_I/∂z exact, so a
  // z-uniform pressure exerts no force on the interior z DOFs (wall_quadrature_test); measured to t = 0.5 s:
  // q = 1 exactly 0, q = 2 2.8e-12 m/s, q = 3 4.7e-11 m/s and 1e-13 m. 1e-9 m/s (a few 1e-10 of the flow speed)
  // and 1e-9 m leave a margin of 20 or more and catch any z motion of the scheme: with the paper's uniform z
  // layers the free q = 3 slab reaches 0.19 m/s within 0.02 s, and so did the shipped case before issue 17.
  for (const auto& runs : slab_runs) {
    for (const char* slab : {runs.plane, runs.free}) {
      SCOPED_TRACE(slab);
      const auto vz = probe(slab, "max_abs_vz");
      const auto dz = probe(slab, "max_abs_dz");
      ASSERT_FALSE(vz.empty());
      for (std::size_t i = 0; i < vz.size(); ++i) {
        EXPECT_LE(vz[i], 1e-9) << "sample " << i;
        EXPECT_LE(dz[i], 1e-9) << "sample " << i;
      }
      if (slab == runs.plane) {
        EXPECT_EQ(*std::max_element(vz.begin(), vz.end()), 0.0) << "v_z = 0 on every DOF";
      }
    }
  }
}

TEST(DamBreakSmoke, ProbesAreBitIdenticalForOneAndTwoThreads) {
  std::ifstream one(run_dir("dambreak_d004_2d") + "/probes.csv"), two(run_dir("dambreak_d004_2d_2threads") + "/probes.csv");
  const std::string a((std::istreambuf_iterator<char>(one)), {}), b((std::istreambuf_iterator<char>(two)), {});
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a == b) << "probes.csv differs between --threads 1 and --threads 2";
}

}  // namespace
