// Tests of the ConvergenceStudy helper (verification/support): fitted orders and the CSV table it writes.
#include "convergence_study.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace {

using wcbsmpm::verification::ConvergenceStudy;

// Logarithms and a 2×2 least-squares solve of ≤ 4 points: a few ulps.
constexpr double fit_round_off = 1e-12;

TEST(ConvergenceStudy, PowerLawGivesItsExponentExactly) {
  ConvergenceStudy s("power law");
  for (const double h : {0.1, 0.05, 0.025, 0.0125}) s.add(h, 3.0 * std::pow(h, 2.5));
  EXPECT_NEAR(s.order(), 2.5, fit_round_off);
  EXPECT_NEAR(s.order(2), 2.5, fit_round_off);
  EXPECT_NEAR(s.constant(), 3.0, 3.0 * fit_round_off * 10);
  for (std::size_t i = 1; i < s.n_levels(); ++i) EXPECT_NEAR(s.pairwise_order(i), 2.5, fit_round_off);
}

TEST(ConvergenceStudy, FitUsesOnlyTheFinestLevels) {
  // A pre-asymptotic coarsest level must not enter a fit over the finest 3.
  ConvergenceStudy s;
  s.add(0.1, 1.0);  // far above the h² line (0.01): the 4-level slope is steeper
  for (const double h : {0.05, 0.025, 0.0125}) s.add(h, h * h);
  EXPECT_NEAR(s.order(3), 2.0, fit_round_off);
  EXPECT_GT(s.order(4), 2.1);
}

TEST(ConvergenceStudy, LevelsAreKeptCoarsestFirstWhateverTheInsertionOrder) {
  ConvergenceStudy s;
  s.add(0.025, 3.0);
  s.add(0.1, 1.0);
  s.add(0.05, 2.0);
  ASSERT_EQ(s.n_levels(), 3u);
  EXPECT_EQ(s.h()[0], 0.1);
  EXPECT_EQ(s.h()[2], 0.025);
  EXPECT_EQ(s.errors()[1], 2.0);
}

TEST(ConvergenceStudy, BadInputIsRefused) {
  ConvergenceStudy s("bad");
  EXPECT_THROW(s.add(0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(s.add(0.1, -1.0), std::invalid_argument);
  EXPECT_THROW(s.add(0.1, NAN), std::invalid_argument);
  s.add(0.1, 1.0);
  EXPECT_THROW(s.add(0.1, 2.0), std::invalid_argument);
  EXPECT_THROW(s.order(), std::invalid_argument);  // one level has no slope
  s.add(0.05, 0.0);
  EXPECT_THROW(s.order(), std::invalid_argument);  // log 0
}

TEST(ConvergenceStudy, CsvTableRoundTripsToTheLastBit) {
  ConvergenceStudy s("round trip");
  for (const double h : {1.0 / 32, 1.0 / 64, 1.0 / 128}) s.add(h, std::exp(-1.0 / h) + h / 3.0);
  const auto path = std::filesystem::temp_directory_path() / "wcbsmpm_convergence_study_test" / "round_trip.csv";
  s.write_csv(path, {"a comment"}, 2);
  const auto r = ConvergenceStudy::read_csv(path);
  EXPECT_EQ(r.name(), "round_trip");
  EXPECT_EQ(r.h(), s.h());
  EXPECT_EQ(r.errors(), s.errors());
  std::filesystem::remove_all(path.parent_path());
}

}  // namespace
