// The MPM literature's claims L1, L2 judged on the convergence studies; writes claims_literature.json and tables.md.
#include "convergence_tolerances.hpp"
#include "study_results.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
namespace tol = wcbsmpm::verification::convergence;
using nlohmann::json;
using wcbsmpm::verification::convergence_folder;
using wcbsmpm::verification::ConvergenceStudy;
using wcbsmpm::verification::level_column;
using wcbsmpm::verification::load_study;

// L2's criterion: one order higher must gain at least this much observed
// order to count as "converges faster" (interpolation theory promises +1);
// a gain at most `no_gain` (the fits' scatter between times, ≈ 0.2) is none.
constexpr double faster_gain = 0.5;
constexpr double no_gain = 0.2;
// L1's criterion: at the finest level q = 2's error is at least 10× below q = 1's.
constexpr double crossing_ratio = 10.0;

// The levels N = L/Δ (L = 1 m) of a study, and "N = 32 … 256" for the texts: the main job's reduced study
// (generate_report.sh --quick, the three coarsest levels) is judged by the same code.
std::vector<int> levels_of(const std::string& study) {
  const ConvergenceStudy table = load_study(study, "displacement_T4");
  std::vector<int> n;
  for (const double h : table.h()) n.push_back(static_cast<int>(std::lround(1.0 / h)));
  return n;
}
std::string range_text(const std::vector<int>& n) { return fmt::format("N = {} … {}", n.front(), n.back()); }

const char* verdict_name(int v) { return v > 0 ? "PASS" : v < 0 ? "FAIL" : "INCONCLUSIVE"; }
int combine(const std::vector<int>& v) {
  if (std::find(v.begin(), v.end(), -1) != v.end()) return -1;
  return std::all_of(v.begin(), v.end(), [](int x) { return x > 0; }) && !v.empty() ? 1 : 0;
}

json claim_l1() {
  const char* tables[] = {"velocity_T4",    "velocity_T2", "velocity_T",  "displacement_T4", "displacement_T2",
                          "displacement_T", "pressure_T4", "pressure_T2", "pressure_T"};
  json numbers = json::object();
  bool q1_defect = true, q2_bounded = true, q2_smaller = true;
  double max_q2 = 0.0, min_ratio = INFINITY;
  for (const char* t : tables) {
    const auto a = load_study("crossing_q1_uniform_ppc2", t), b = load_study("crossing_q2_uniform_ppc2", t);
    const double ratio = a.errors().back() / b.errors().back();
    numbers[t] = {{"q1_errors", a.errors()},
                  {"q2_errors", b.errors()},
                  {"q1_order", a.order(tol::finest_levels)},
                  {"q2_order", b.order(tol::finest_levels)},
                  {"finest_ratio_q1_over_q2", ratio}};
    q1_defect = q1_defect && a.order(tol::finest_levels) <= tol::crossing_q1_max_order;
    for (const double e : b.errors()) max_q2 = std::max(max_q2, e);
    min_ratio = std::min(min_ratio, ratio);
  }
  q2_bounded = max_q2 <= tol::crossing_q2_bound;
  q2_smaller = min_ratio >= crossing_ratio;
  const int v = !q1_defect ? 0 : (q2_bounded && q2_smaller ? 1 : -1);
  const std::vector<int> n = levels_of("crossing_q1_uniform_ppc2");
  numbers["N"] = n;
  json check = {{"scope", fmt::format("standing wave, A/ω = L/64, ppc = 2, {}, t = T/4, T/2, T", range_text(n))},
                {"verdict", verdict_name(v)},
                {"counts", true},
                {"detail", fmt::format("q = 1 errors grow with refinement: {}; q = 2 max error {:.3g} (bound {}); "
                                       "q1/q2 at N = {} ≥ {:.3g} (criterion {})",
                                       q1_defect ? "yes" : "no", max_q2, tol::crossing_q2_bound, n.back(), min_ratio,
                                       crossing_ratio)},
                {"numbers", numbers}};
  return {
      {"id", "L1"},
      {"statement", "B-splines of order ≥ 2 remove the grid-crossing error of linear MPM (MPM literature; SPEC §3.3)."},
      {"criterion", fmt::format("Large-amplitude standing wave against the Lagrangian1D reference. PASS if the q = 1 "
                                "error does not fall with refinement (order ≤ {} over the finest 3 levels, every "
                                "quantity and time) while every q = 2 error stays ≤ {} and is ≥ {}× below q = 1 at "
                                "N = {}; FAIL if q = 1 shows the defect and q = 2 does not meet both; "
                                "INCONCLUSIVE if q = 1 does not show it.",
                                tol::crossing_q1_max_order, tol::crossing_q2_bound, crossing_ratio, n.back())},
      {"verdict", verdict_name(v)},
      {"summary", check["detail"]},
      {"checks", json::array({check})}};
}

json l2_check(const std::string& scope, const std::vector<std::string>& studies) {
  const char* tables[] = {"displacement_T4", "displacement_T", "velocity_T4", "pressure_T4"};
  json numbers = json::object();
  double smallest_gain = INFINITY;
  for (const char* t : tables) {
    std::vector<double> orders, finest;
    for (const auto& s : studies) {
      const auto c = load_study(s, t);
      orders.push_back(c.order(tol::finest_levels));
      finest.push_back(c.errors().back());
    }
    for (std::size_t i = 0; i + 1 < orders.size(); ++i)
      smallest_gain = std::min(smallest_gain, orders[i + 1] - orders[i]);
    numbers[t] = {{"orders_q1_q2_q3", orders},
                  {fmt::format("errors_at_N{}_q1_q2_q3", levels_of(studies[0]).back()), finest}};
  }
  numbers["studies"] = studies;
  const int v = smallest_gain >= faster_gain ? 1 : smallest_gain <= no_gain ? -1 : 0;
  std::string detail;
  for (const char* t : tables) {
    const auto& o = numbers[t]["orders_q1_q2_q3"];
    detail += fmt::format("{}{} orders {:.2f} / {:.2f} / {:.2f}", detail.empty() ? "" : "; ", t, o[0].get<double>(),
                          o[1].get<double>(), o[2].get<double>());
  }
  detail += fmt::format(" (q = 1 / 2 / 3); smallest gain per order {:.2f}", smallest_gain);
  return {{"scope", scope}, {"verdict", verdict_name(v)}, {"counts", true}, {"detail", detail}, {"numbers", numbers}};
}

json claim_l2() {
  json paper = l2_check("small-amplitude standing wave, paper configuration (q = 3 clamped, sub-box-centre particles)",
                        {"wave_q1_uniform_ppc2", "wave_q2_uniform_ppc2", "wave_q3_uniform_ppc2"});
  json fixed = l2_check("small-amplitude standing wave, q = 3 with Gauss–Legendre placement (the wall-quadrature fix)",
                        {"wave_q1_uniform_ppc2", "wave_q2_uniform_ppc2", "wave_q3_gauss_ppc2"});
  std::vector<int> v;
  for (const auto* c : {&paper, &fixed}) {
    const std::string s = (*c)["verdict"];
    v.push_back(s == "PASS" ? 1 : s == "FAIL" ? -1 : 0);
  }
  const int verdict = combine(v);
  // The levels of the least-squares orders: the finest tol::finest_levels.
  std::vector<int> fit_levels = levels_of("wave_q1_uniform_ppc2");
  fit_levels.erase(fit_levels.begin(),
                   fit_levels.end() - static_cast<std::ptrdiff_t>(std::min(fit_levels.size(), tol::finest_levels)));
  return {
      {"id", "L2"},
      {"statement",
       "Higher-order B-splines converge faster (MPM literature; the paper: accuracy improves with order)."},
      {"criterion", fmt::format("Observed orders (least squares, {}) of displacement at T/4 and T, velocity "
                                "and pressure at T/4. PASS if each step q → q+1 gains ≥ {} in every quantity; FAIL if "
                                "some step gains ≤ {}; INCONCLUSIVE otherwise.",
                                range_text(fit_levels), faster_gain, no_gain)},
      {"verdict", verdict_name(verdict)},
      {"summary", fmt::format("paper configuration: {}; with the q = 3 fix: {}", std::string(paper["verdict"]),
                              std::string(fixed["verdict"]))},
      {"checks", json::array({paper, fixed})}};
}

// ---- The tables of verification/convergence/README.md ----------------------

std::string orders_row(const std::vector<ConvergenceStudy>& columns, std::size_t levels) {
  if (levels > columns.front().n_levels()) return "";
  std::string row = levels == columns.front().n_levels() ? fmt::format("| order (all {}) |", levels)
                                                          : fmt::format("| order ({} finest) |", levels);
  for (const auto& c : columns) row += fmt::format(" **{:.2f}** |", c.order(levels));
  return row + "\n";
}

std::string wave_table(const std::string& study, const std::vector<std::string>& tables) {
  std::vector<ConvergenceStudy> columns;
  std::string s = "| N |";
  for (const auto& t : tables) {
    columns.push_back(load_study(study, t));
    s += " " + t + " |";
  }
  s += "\n|---|";
  for (std::size_t i = 0; i < tables.size(); ++i) s += "---|";
  s += "\n";
  const auto& h = columns.front().h();
  for (std::size_t i = 0; i < h.size(); ++i) {
    s += fmt::format("| {} |", static_cast<int>(std::lround(1.0 / h[i])));
    for (const auto& c : columns) {
      const double e = c.errors()[i];
      s += i == 0 ? fmt::format(" {:.3e} |", e) : fmt::format(" {:.3e} ({:.2f}) |", e, c.pairwise_order(i));
    }
    s += "\n";
  }
  s += orders_row(columns, tol::finest_levels);
  s += orders_row(columns, tol::all_levels);
  return s;
}

std::string hydrostatic_table(const std::string& study) {
  const std::vector<std::string> tables = {"pressure_max", "pressure_end", "max_speed"};
  std::vector<ConvergenceStudy> columns;
  for (const auto& t : tables) columns.push_back(load_study(study, t));
  std::string s =
      "| Δ (m) | pressure, max over run | pressure at 0.05 s | max speed at 0.05 s (m/s) |\n|---|---|---|---|\n";
  for (std::size_t i = 0; i < columns.front().n_levels(); ++i) {
    s += fmt::format("| {} |", columns.front().h()[i]);
    for (const auto& c : columns)
      s += i == 0 ? fmt::format(" {:.3e} |", c.errors()[i])
                  : fmt::format(" {:.3e} ({:.2f}) |", c.errors()[i], c.pairwise_order(i));
    s += "\n";
  }
  return s + orders_row(columns, tol::finest_levels) + orders_row(columns, tol::all_levels);
}

TEST(LiteratureClaims, LedgerEntriesL1AndL2AreWrittenWithTheirNumbers) {
  const json claims = json::array({claim_l1(), claim_l2()});
  for (const auto& c : claims) {
    SCOPED_TRACE(c["id"].get<std::string>());
    const std::string v = c["verdict"];
    EXPECT_TRUE(v == "PASS" || v == "FAIL" || v == "INCONCLUSIVE");
    EXPECT_FALSE(c["checks"].empty());
  }
  const fs::path out = convergence_folder();
  std::ofstream(out / "claims_literature.json") << claims.dump(2) << "\n";

  // The tables, in the layout of README.md (errors with the pairwise order in brackets).
  const std::vector<std::string> small = {"velocity_T4", "displacement_T4", "displacement_T", "pressure_T4",
                                          "pressure_T"};
  const std::vector<std::string> crossing = {"velocity_T4",    "velocity_T",  "displacement_T4",
                                             "displacement_T", "pressure_T4", "pressure_T"};
  std::string md = "<!-- written by convergence_order_test (LiteratureClaims); copy into README.md -->\n";
  for (const char* s : {"wave_q1_uniform_ppc2", "wave_q2_uniform_ppc2", "wave_q3_uniform_ppc2", "wave_q3_uniform_ppc3",
                        "wave_q3_uniform_ppc4", "wave_q3_gauss_ppc2", "wave_q3_gauss_ppc3"})
    md += fmt::format("\n#### {}\n\n{}", s, wave_table(s, small));
  for (const char* s : {"crossing_q1_uniform_ppc2", "crossing_q2_uniform_ppc2"})
    md += fmt::format("\n#### {}\n\n{}", s, wave_table(s, crossing));
  for (const char* s : {"hydrostatic_q1_uniform_ppc2", "hydrostatic_q2_uniform_ppc2", "hydrostatic_q3_uniform_ppc2",
                        "hydrostatic_q3_gauss_ppc2"})
    md += fmt::format("\n#### {}\n\n{}", s, hydrostatic_table(s));
  md +=
      "\n#### Time-step check (N = 128, CFL 0.1 vs 0.05)\n\n| study | quantity | CFL 0.1 | CFL 0.05 | change "
      "|\n|---|---|---|---|---|\n";
  for (const char* s : {"wave_q1_uniform_ppc2", "wave_q2_uniform_ppc2", "wave_q3_gauss_ppc2"}) {
    const auto N = level_column(s, "N"), cfl = level_column(s, "cfl");
    for (const auto& q : small) {
      const auto e = level_column(s, q);
      double a = 0, b = 0;
      for (std::size_t i = 0; i < N.size(); ++i) {
        if (N[i] == 128 && cfl[i] == 0.1) a = e[i];
        if (N[i] == 128 && cfl[i] == 0.05) b = e[i];
      }
      md += fmt::format("| {} | {} | {:.4e} | {:.4e} | {:+.1f} % |\n", s, q, a, b, 100.0 * (b - a) / a);
    }
  }
  std::ofstream(out / "tables.md") << md;
  EXPECT_TRUE(fs::exists(out / "claims_literature.json"));
}

}  // namespace
