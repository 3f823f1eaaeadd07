// The section on other solvers' runs on hand-made validation outputs (no fixture): it appears, with a row per peer
// run and the peer's C1 and C2 verdicts, only when metrics.json has peer_runs; the time to solution picks the
// coarsest resolution whose front L* RMS is at most 0.06, or says it is not reached; the solver's and series' names
// are data, escaped in the Markdown and inert in the rendered page.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <tuple>

#include "report/html_page.hpp"
#include "report/peer_section.hpp"

namespace {

namespace r = wcbsmpm::report;
using nlohmann::json;

/// A metrics.json run with the fields the section reads.
json run(const std::string& label, const std::string& solver, const std::string& series, double cell, double front_rms,
         bool native, int order = 0, bool paper_setup = false, json gate = nullptr) {
  json gauges = json::object();
  for (const char* g : {"H1", "H2", "H3", "H4"})
    gauges[g] = {{"pre_reflection", {{"etsin01", {{"rms", 0.02}}}, {"etsin02", {{"rms", 0.04}}}}}};
  return {{"label", label},
          {"folder", "/x/" + label},
          {"solver", solver},
          {"series", series},
          {"native", native},
          {"paper_setup", paper_setup},
          {"variant", ""},
          {"settings", {{"cell_m", cell}, {"order", order}, {"gate", gate}}},
          {"front", {{"window", {{"rms", front_rms}}}, {"arrival_error", 0.1}}},
          {"gauges", gauges},
          {"robust_rules", {{"gauges", gauges}}},
          {"cost", {{"ms_per_step", 2.0}, {"wall_time_s", 10.0}, {"n_steps", 1000}, {"n_particles", 500}, {"threads", 1}}}};
}

json level(double cell, const std::string& verdict) {
  return {{"cell_m", cell},
          {"verdict", verdict},
          {"deciding",
           {{"quantity", "front L* RMS, s"}, {"value", 0.07}, {"reference", 0.1}, {"relation", "≤"}, {"E", -0.03},
            {"u", 0.01}, {"k", 2.0}, {"verdict", verdict}}}};
}

json peer_claims(const std::string& solver) {
  json c1 = {{"id", "C1"}, {"verdict", "PASS"}, {"reading", "front"}, {"checks", json::array()},
             {"at_paper_grid", level(0.02, "PASS")}, {"at_finest_grid", level(0.01, "INCONCLUSIVE")}};
  json c2 = {{"id", "C2"}, {"verdict", "FAIL"}, {"reading", "gauges"}, {"checks", json::array()},
             {"at_paper_grid", level(0.02, "FAIL")}, {"at_finest_grid", level(0.01, "FAIL")}};
  json own = {{"id", "C1"}, {"verdict", "PASS"}, {"checks", json::array()},
              {"at_paper_grid", level(0.02, "PASS")}, {"at_finest_grid", level(0.005, "PASS")}};
  return {{"claims", {own}},
          {"solvers", {{{"solver", "wcbsmpm"}, {"claims", json::array()}}, {{"solver", solver}, {"claims", {c1, c2}}}}}};
}

TEST(PeerSection, AppearsWithARowPerPeerRunAndItsClaimsOnlyWithPeerRuns) {
  json metrics = {{"runs", {run("q2_d0.02", "wcbsmpm", "wcbsmpm-q2", 0.02, 0.05, true, 2, true, 2.0)}}};
  EXPECT_TRUE(r::peer_section(metrics, peer_claims("X"), nullptr, nullptr).is_null());
  metrics["peer_runs"] = json::array();
  EXPECT_TRUE(r::peer_section(metrics, peer_claims("X"), nullptr, nullptr).is_null());
  const json without = {{"peers", nullptr}};
  EXPECT_EQ(r::peer_markdown(without), "");
  EXPECT_EQ(r::peer_markdown(json::object()), "");

  metrics["peer_runs"] = {run("other_d0.02", "OtherSPH 2.1", "other-wcsph", 0.02, 0.07, false),
                          run("other_d0.01", "OtherSPH 2.1", "other-wcsph", 0.01, 0.05, false)};
  const json d = {{"peers", r::peer_section(metrics, peer_claims("OtherSPH 2.1"), nullptr, nullptr)}};
  ASSERT_TRUE(d["peers"].is_object());
  EXPECT_EQ(d["peers"]["rows"].size(), 3u);  // WC-BSMPM q = 2 and the two peer runs
  const std::string md = r::peer_markdown(d);
  EXPECT_NE(md.find("## Appendix J. Another solver judged the same way: OtherSPH 2.1"), std::string::npos) << md;
  EXPECT_NE(md.find("| OtherSPH 2.1 (other-wcsph) | other_d0.02 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| OtherSPH 2.1 (other-wcsph) | other_d0.01 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| WC-BSMPM q = 2 | q2_d0.02 |"), std::string::npos) << md;
  // µs per particle-step: 10 s · 1e6 / (1000 steps · 500 particles) = 20.
  EXPECT_NE(md.find("| 2 | 20 | 10 |"), std::string::npos) << md;
  EXPECT_NE(md.find("instantaneous"), std::string::npos) << md;
  EXPECT_NE(md.find("### Claims C1 and C2 for OtherSPH 2.1"), std::string::npos) << md;
  EXPECT_NE(md.find("Δ\u00a0=\u00a00.02\u00a0m (paper) | front L\\* RMS, s | 0.07 | ≤ 0.1 | -0.03 | 0.01 | **PASS** |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("Δ\u00a0=\u00a00.01\u00a0m (finest) | front L\\* RMS, s | 0.07 | ≤ 0.1 | -0.03 | 0.01 | "
                    "**INCONCLUSIVE** |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("**FAIL**"), std::string::npos) << md;
  // At the shared Δ = 0.02 m the paragraph compares the numbers; an INCONCLUSIVE verdict says "cannot tell".
  EXPECT_NE(md.find("At Δ = 0.02 m WC-BSMPM q = 2 against OtherSPH 2.1 (other-wcsph): lower front L\\* RMS (0.050 "
                    "against 0.070; no u_num for both, not judged), equal arrival error"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("C1 at the paper's resolution (Δ = 0.02 m): WC-BSMPM PASS, OtherSPH 2.1 PASS."), std::string::npos)
      << md;
  EXPECT_NE(md.find("C1 at the finest resolution (WC-BSMPM Δ = 0.005 m, OtherSPH 2.1 Δ = 0.01 m): WC-BSMPM PASS, "
                    "OtherSPH 2.1 INCONCLUSIVE: cannot tell which agrees better with the experiment."),
            std::string::npos)
      << md;
  // Without a grid study the series says why.
  EXPECT_NE(md.find("other-wcsph): not studied:"), std::string::npos) << md;
}

TEST(PeerSection, TheGridStudyOfAPeerSeriesShowsItsValuesUAndVerdict) {
  json metrics = {{"runs", json::array()},
                  {"peer_runs", {run("s_d0.02", "S", "s", 0.02, 0.1, false), run("s_d0.01", "S", "s", 0.01, 0.08, false),
                                 run("s_d0.005", "S", "s", 0.005, 0.07, false)}}};
  const json q = {{"values", {0.07, 0.08, 0.1}},
                  {"U", 0.012},
                  {"u_num", {0.006, 0.01, 0.02}},
                  {"vv20", {{"verdict", "FAIL"}, {"E", 0.06}, {"u_val", 0.008}}}};
  const json grid = {{"peer_series",
                      {{{"series", "s"}, {"solver", "S"}, {"cell_m", {0.005, 0.01, 0.02}},
                        {"quantities", {{"front_rms_L_star", q}, {"H1_rms_Hvol_star", q}, {"H1_rms_H_star", q}}}}}}};
  const std::string md = r::peer_markdown({{"peers", r::peer_section(metrics, peer_claims("S"), grid, nullptr)}});
  EXPECT_NE(md.find("| front_rms_L_star | 0.07 | 0.08 | 0.1 | 0.012 | 0.006 | **FAIL** (E = +0.06, u_val = "
                    "0.008) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("H1_rms_Hvol_star"), std::string::npos) << md;
  EXPECT_EQ(md.find("H1_rms_H_star"), std::string::npos) << "the volume depth's SRQ is shown where it exists";
}

TEST(PeerSection, TimeToSolutionIsTheCoarsestResolutionWithFrontRmsAtMostTheThreshold) {
  // The coarsest (0.04) misses, the middle (0.02) reaches it, the finest (0.01) too: the middle one is picked.
  json rows = json::array();
  for (const auto& [cell, rms, wall] : {std::tuple{0.01, 0.03, 100.0}, std::tuple{0.04, 0.09, 2.0},
                                        std::tuple{0.02, 0.055, 20.0}}) {
    rows.push_back({{"group", "g"}, {"who", "G"}, {"solver", "G"}, {"series", "g"}, {"label", "g"}, {"cell_m", cell},
                    {"front_rms", rms}, {"wall_time_s", wall}, {"ms_per_step", 1.0}, {"us_per_particle_step", 0.5}});
    rows.push_back({{"group", "h"}, {"who", "H"}, {"solver", "H"}, {"series", "h"}, {"label", "h"}, {"cell_m", cell},
                    {"front_rms", rms + 0.1}, {"wall_time_s", wall}, {"ms_per_step", 1.0}, {"us_per_particle_step", 0.5}});
  }
  const json t = r::time_to_solution(rows, 0.06);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_TRUE(t[0]["reached"].get<bool>());
  EXPECT_DOUBLE_EQ(t[0]["cell_m"].get<double>(), 0.02);
  EXPECT_DOUBLE_EQ(t[0]["wall_time_s"].get<double>(), 20.0);
  EXPECT_EQ(t[0]["cells_m"], json({0.04, 0.02, 0.01}));
  EXPECT_FALSE(t[1]["reached"].get<bool>());
  EXPECT_TRUE(t[1]["cell_m"].is_null());

  // The same in the page: the table says "not reached at the resolutions run" for a peer that never gets there.
  json metrics = {{"runs", json::array()},
                  {"peer_runs", {run("a_d0.04", "A", "a", 0.04, 0.09, false), run("a_d0.02", "A", "a", 0.02, 0.055, false),
                                 run("a_d0.01", "A", "a", 0.01, 0.03, false), run("b_d0.02", "A", "b", 0.02, 0.2, false)}}};
  const std::string md = r::peer_markdown({{"peers", r::peer_section(metrics, peer_claims("A"), nullptr, nullptr)}});
  EXPECT_NE(md.find("| A (a) | 0.04, 0.02, 0.01 | Δ = 0.02 m | 0.055 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| A (b) | 0.02 | not reached at the resolutions run |"), std::string::npos) << md;
}

TEST(PeerSection, SolverAndSeriesNamesAreEscapedAndInertInThePage) {
  const std::string solver = "<script>alert(1)</script>", series = "x](javascript:alert(1))";
  json metrics = {{"runs", {run("q2_d0.02", "wcbsmpm", "wcbsmpm-q2", 0.02, 0.05, true, 2, true, 2.0)}},
                  {"peer_runs", {run("p_d0.02", solver, series, 0.02, 0.07, false)}}};
  const std::string md = r::peer_markdown({{"peers", r::peer_section(metrics, peer_claims(solver), nullptr, nullptr)}});
  ASSERT_FALSE(md.empty());
  EXPECT_NE(md.find("\\<script>alert(1)\\</script>"), std::string::npos) << md;
  EXPECT_NE(md.find("x\\](javascript:alert(1))"), std::string::npos) << md;
  // Neither name occurs without a backslash before its '<' and ']'.
  for (auto at = md.find("](javascript:"); at != std::string::npos; at = md.find("](javascript:", at + 1))
    EXPECT_EQ(md[at - 1], '\\') << md.substr(at > 20 ? at - 20 : 0, 60);
  for (auto at = md.find("<script>"); at != std::string::npos; at = md.find("<script>", at + 1))
    EXPECT_EQ(md[at - 1], '\\') << md.substr(at > 20 ? at - 20 : 0, 60);

  const std::string html = r::html_page("t", md);
  EXPECT_EQ(html.find("<script>alert"), std::string::npos) << html;
  EXPECT_EQ(html.find("href=\"javascript:"), std::string::npos) << html;
  EXPECT_NE(html.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos) << html;
}

TEST(PeerSection, TheFrontRmsOrderingIsJudgedAgainstBothValuesUncertainty) {
  // WC-BSMPM 0.050 against the peer's 0.070 at Δ = 0.02 m. With u_num 0.004 and 0.003, u = 0.005: the margin 0.020
  // is beyond k u = 0.010 (lower beyond k u); with 0.04 and 0.03, u = 0.05: within k u = 0.10 (cannot tell).
  const json metrics = {{"runs", {run("q2_d0.02", "wcbsmpm", "wcbsmpm-q2", 0.02, 0.05, true, 2, true, 2.0)}},
                        {"peer_runs", {run("other_d0.02", "OtherSPH 2.1", "other-wcsph", 0.02, 0.07, false)}}};
  auto study = [](double u_own, double u_peer) {
    auto quantity = [](double u) { return json{{"front_rms_L_star", {{"cell_m", {0.02}}, {"u_num", {u}}}}}; };
    return json{{"orders", {{{"order", 2}, {"quantities", quantity(u_own)}}}},
                {"peer_series", {{{"series", "other-wcsph"}, {"solver", "OtherSPH 2.1"}, {"quantities", quantity(u_peer)}}}}};
  };
  const std::string resolved =
      r::peer_markdown({{"peers", r::peer_section(metrics, peer_claims("OtherSPH 2.1"), study(0.004, 0.003), nullptr)}});
  EXPECT_NE(resolved.find("lower front L\\* RMS (0.050 against 0.070; u = 0.005, k = 2: lower beyond k u)"),
            std::string::npos)
      << resolved;
  const std::string unresolved =
      r::peer_markdown({{"peers", r::peer_section(metrics, peer_claims("OtherSPH 2.1"), study(0.04, 0.03), nullptr)}});
  EXPECT_NE(unresolved.find("lower front L\\* RMS (0.050 against 0.070; u = 0.05, k = 2: cannot tell)"),
            std::string::npos)
      << unresolved;
}

}  // namespace
