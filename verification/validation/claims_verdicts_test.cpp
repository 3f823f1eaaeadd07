// The claims' verdicts on hand-made metrics and a hand-made grid study with known uncertainties (no runs needed):
// each claim is read as comparisons with k = 2 standard uncertainties, judged at every Δ, its verdict the one at the
// paper's Δ with the finest Δ beside it; an ordering inside the combined uncertainty cannot be told.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "synthetic_run.hpp"
#include "validation/claims.hpp"

namespace {

namespace v = wcbsmpm::validation;
using v::Verdict;

const std::vector<double> cells{0.04, 0.02, 0.01, 0.005};

/// Metrics of a run whose front and gauges score the given values; the robust rules read the same gauges.
v::RunMetrics metrics(const v::RunData& run, double front_rms, double early, double late, double arrival_error,
                      double gauge_rms, double tv) {
  v::RunMetrics m;
  m.label = run.label;
  m.folder = run.folder;
  m.status = run.status;
  m.settings = run.settings;
  m.front.window.rms = front_rms;
  m.front.early.mean = early;
  m.front.late.mean = late;
  m.front.arrival_experiment = 2.591;
  m.front.arrival = 2.591 + arrival_error;
  m.front.arrival_error = arrival_error;
  for (const char* g : {"H1", "H2", "H3", "H4"}) {
    v::GaugeMetrics& gm = m.gauges[g];
    gm.pre_reflection["etsin01"].rms = gauge_rms;
    gm.tv_whole = tv;
    gm.value_start = std::string(g) == "H1" ? 0.9 : 0.0;
    gm.value_end = std::string(g) == "H1" ? 0.2 : 0.3;
    gm.value_max_pre = std::string(g) == "H1" ? 0.9 : 0.4;
  }
  m.robust_rules = std::make_shared<v::RunMetrics>(m);
  return m;
}

/// A study in which every SRQ of `names` has the same u_num at every Δ, and u_D = 0.
v::DambreakGridStudy study(const std::vector<int>& orders, const std::vector<std::string>& names, double u_num) {
  v::DambreakGridStudy s;
  for (int q : orders) {
    v::OrderGridStudy o;
    o.order = q;
    o.series = "wcbsmpm-q" + std::to_string(q);
    o.cell_m = {0.005, 0.01, 0.02, 0.04};
    for (const auto& name : names) {
      v::QuantityGridStudy g;
      g.name = name;
      g.cell_m = o.cell_m;
      for (double c : o.cell_m) g.grids.push_back({c, 0.0});
      g.u_num.assign(o.cell_m.size(), u_num);
      g.reliable = true;
      g.experiment.name = name;
      g.experiment.data = name == "front_arrival_T_star" ? 2.591 : 0.0;
      g.experiment.u_data = 0.0;
      o.quantities.push_back(std::move(g));
    }
    s.orders.push_back(std::move(o));
  }
  return s;
}

const std::vector<std::string> srqs{
    "front_rms_L_star", "front_arrival_T_star", "front_mean_early_L_star", "front_mean_late_L_star",
    "H1_rms_Hvol_star", "H2_rms_Hvol_star",     "H3_rms_Hvol_star",        "H4_rms_Hvol_star",
    "H1_rms_H_star",    "H2_rms_H_star",        "H3_rms_H_star",           "H4_rms_H_star",
    "H1_mean_H_star",   "H2_mean_H_star",       "H3_mean_H_star",          "H4_mean_H_star",
    "H1_tv_per_t_star", "H2_tv_per_t_star",     "H3_tv_per_t_star",        "H4_tv_per_t_star"};

const v::Claim& claim(const std::vector<v::Claim>& cs, const std::string& id) {
  for (const auto& c : cs)
    if (c.id == id) return c;
  throw std::runtime_error("no claim " + id);
}

/// Runs of q = 2 and 3 at every Δ of `cells`, each scoring the values `score(q, cell)` gives.
struct Ledger {
  std::vector<v::RunData> runs;
  std::vector<v::RunMetrics> metrics;
  struct Score {
    double front_rms, early, late, gauge_rms, tv;
  };
  template <class F>
  explicit Ledger(F score) {
    for (int q : {2, 3})
      for (double cell : cells) {
        runs.push_back(v::paper_run(q, cell));
        const Score s = score(q, cell);
        metrics.push_back(::metrics(runs.back(), s.front_rms, s.early, s.late, 0.016, s.gauge_rms, s.tv));
      }
  }
};

// A front that agrees (RMS 0.054 against the bound 0.10, arrival +0.016 against ±0.12) and is slower early and
// faster late by 0.03 L*, with q = 3 better than q = 2 by `gain` in every score.
Ledger agreeing(double gain) {
  return Ledger([gain](int q, double) {
    const double g = q == 3 ? gain : 0.0;
    return Ledger::Score{0.054 - g, -0.03, 0.03, 0.03 - g, 1.0 - g};
  });
}

TEST(ClaimsVerdicts, AgreementBeyondTwoStandardUncertaintiesPassesAtEveryGrid) {
  const Ledger l = agreeing(0.0);
  const auto s = study({2, 3}, srqs, 0.005);
  const auto claims = v::evaluate_claims(l.runs, l.metrics, {&s, {}});
  const v::Claim& c1 = claim(claims, "C1");
  EXPECT_EQ(c1.verdict, Verdict::pass);
  ASSERT_TRUE(c1.at_paper_grid && c1.at_finest_grid);
  EXPECT_DOUBLE_EQ(c1.at_paper_grid->cell_m, 0.02);
  EXPECT_DOUBLE_EQ(c1.at_finest_grid->cell_m, 0.005);
  EXPECT_EQ(c1.at_finest_grid->verdict, Verdict::pass);
  // Four comparisons per run (RMS, arrival, early and late sign), two orders: 8 at each Δ.
  EXPECT_EQ(c1.at_paper_grid->comparisons.size(), 8u);
  // The deciding comparison of a PASS is the one nearest its edge in units of k u: the sign means, 0.03 from 0
  // against k u = 0.01, nearer than the RMS (0.046 from its bound).
  ASSERT_TRUE(c1.at_paper_grid->deciding);
  EXPECT_NE(c1.at_paper_grid->deciding->quantity.find("mean ΔL*"), std::string::npos);
  for (const auto& k : c1.checks)
    for (const auto& x : k.comparisons) {
      EXPECT_EQ(x.comparison.k, 2.0);
      EXPECT_DOUBLE_EQ(x.comparison.u, 0.005) << x.quantity;  // u_num alone: u_input and u_D are 0 here
    }
  EXPECT_EQ(claim(claims, "C2").verdict, Verdict::pass);
}

TEST(ClaimsVerdicts, ASignInsideItsUncertaintyCannotBeToldAndBeyondItFails) {
  // The late-window mean −0.027 L*: with u = 0.02 it is inside k u (INCONCLUSIVE), with u = 0.01 the front is
  // slower, not faster, beyond k u (FAIL). Before the verdicts carried u, −0.027 failed C1 at any u.
  const Ledger l([](int, double) { return Ledger::Score{0.054, -0.03, -0.027, 0.03, 1.0}; });
  const auto wide = study({2, 3}, srqs, 0.02);
  EXPECT_EQ(claim(v::evaluate_claims(l.runs, l.metrics, {&wide, {}}), "C1").verdict, Verdict::inconclusive);
  const auto narrow = study({2, 3}, srqs, 0.01);
  const auto c1 = claim(v::evaluate_claims(l.runs, l.metrics, {&narrow, {}}), "C1");
  EXPECT_EQ(c1.verdict, Verdict::fail);
  ASSERT_TRUE(c1.at_paper_grid->deciding);
  EXPECT_NE(c1.at_paper_grid->deciding->quantity.find("last third"), std::string::npos);
}

TEST(ClaimsVerdicts, AnOrderingIsShownOnlyBeyondTheCombinedUncertaintyOfTheTwoOrders) {
  const auto s = study({2, 3}, srqs, 0.004);
  // k √2 u = 0.0113: a gain of 0.0048 (q = 2 0.0542 against q = 3 0.0590 the other way round) cannot be told,
  // a gain of 0.02 is shown, a loss of 0.02 contradicts the claim.
  const Ledger small = agreeing(0.0048), large = agreeing(0.02), loss = agreeing(-0.02);
  EXPECT_EQ(claim(v::evaluate_claims(small.runs, small.metrics, {&s, {}}), "C3").verdict, Verdict::inconclusive);
  EXPECT_EQ(claim(v::evaluate_claims(large.runs, large.metrics, {&s, {}}), "C3").verdict, Verdict::pass);
  EXPECT_EQ(claim(v::evaluate_claims(loss.runs, loss.metrics, {&s, {}}), "C3").verdict, Verdict::fail);
  EXPECT_EQ(claim(v::evaluate_claims(large.runs, large.metrics, {&s, {}}), "C4").verdict, Verdict::pass);
  EXPECT_EQ(claim(v::evaluate_claims(small.runs, small.metrics, {&s, {}}), "C4").verdict, Verdict::inconclusive);
}

TEST(ClaimsVerdicts, WithoutAGridStudyNoComparisonWithTheExperimentIsDecided) {
  const Ledger l = agreeing(0.02);
  const auto claims = v::evaluate_claims(l.runs, l.metrics);
  for (const char* id : {"C1", "C2", "C3", "C4"}) {
    const v::Claim& c = claim(claims, id);
    EXPECT_EQ(c.verdict, Verdict::inconclusive) << id;
    for (const auto& k : c.checks)
      for (const auto& x : k.comparisons) {
        EXPECT_EQ(x.comparison.verdict, Verdict::inconclusive) << id << " " << x.quantity;
        EXPECT_FALSE(x.note.empty()) << id << " " << x.quantity;
      }
  }
}

TEST(ClaimsVerdicts, TheInputAndExperimentalUncertaintiesAddInQuadratureToTheNumericalOne) {
  const Ledger l = agreeing(0.0);
  auto s = study({2, 3}, srqs, 0.003);
  for (auto& o : s.orders)
    for (auto& q : o.quantities) q.experiment.u_data = 0.004;
  const auto claims = v::evaluate_claims(l.runs, l.metrics, {&s, {{"front_rms_L_star", 0.012}}});
  for (const auto& k : claim(claims, "C1").checks)
    for (const auto& x : k.comparisons)
      if (x.quantity.rfind("front L* RMS", 0) == 0) {
        EXPECT_NEAR(x.comparison.u, 0.013, 1e-15);  // √(0.003² + 0.012² + 0.004²) = 0.013
      } else {
        EXPECT_NEAR(x.comparison.u, 0.005, 1e-15);  // no u_input for the others: √(0.003² + 0.004²)
        EXPECT_NE(x.note.find("u_input not measured"), std::string::npos);
      }
}

TEST(ClaimsVerdicts, ARunWithoutTheVolumeDepthIsJudgedByThePapersGaugeRule) {
  Ledger l = agreeing(0.0);
  for (auto& m : l.metrics) m.robust_rules = nullptr;  // no Hvol_* columns (e.g. another solver's run)
  const auto s = study({2, 3}, srqs, 0.005);
  const v::Claim c2 = claim(v::evaluate_claims(l.runs, l.metrics, {&s, {}}), "C2");
  EXPECT_EQ(c2.verdict, Verdict::pass);
  for (const auto& k : c2.checks) {
    EXPECT_EQ(k.scope.find("volume depth"), std::string::npos) << k.scope;
    EXPECT_TRUE(k.counts) << k.scope;
  }
}

}  // namespace
