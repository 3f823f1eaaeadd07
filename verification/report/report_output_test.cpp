// The quick report (fixture report_quick): figures are valid images under 2 MB, metrics.json agrees with the ledger
// and bench.csv of the same run and carries every verdict's E, u and k, report.md and index.html show the same page
// (first screen, main part's length, no tracker references or machine paths), index.html refers only to files
// beside it.
#include "html_links.hpp"
#include "page_text.hpp"
#include "png_image.hpp"
#include "reference_table.hpp"
#include "report_files.hpp"
#include "report/cost_claims.hpp"
#include "validation/impact_pressure.hpp"
#include "xml_check.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
namespace v = wcbsmpm::verification;
namespace rt = wcbsmpm::verification::report_test;
using nlohmann::json;

// metrics.json copies numbers from validation/metrics.json through nlohmann's round-trip
// double printing, so they must agree to the last bit; a relative 1e-12 allows for the
// arithmetic of derived values (differences, ratios) done in another order.
constexpr double copy_tolerance = 1e-12;
// A gnuplot figure is mostly white; axes, text and curves must cover more than this fraction
// of it (the sparsest figure, Fig. 4, covers ≈ 5 %); a blank or single-colour image has 0.
constexpr double min_ink_fraction = 0.005;

const json& metrics() {
  static const json m = rt::read_json(rt::report_dir() / "metrics.json");
  return m;
}

std::string fmt_label(int order, const std::string& name) { return "q = " + std::to_string(order) + ", " + name; }

// A cell size as the driver names it in run folders and figure stems (0.04, 0.005).
std::string fmt_cell(double cell) {
  std::ostringstream o;
  o << cell;
  return o.str();
}

bool close(double a, double b) { return std::abs(a - b) <= copy_tolerance * std::max({1.0, std::abs(a), std::abs(b)}); }

// ---- figures -------------------------------------------------------------------------------------------

TEST(ReportFigures, TheQuickReportHasFigures4To7) {
  std::set<std::string> stems;
  for (const auto& f : metrics()["figures"]) stems.insert(f["stem"].get<std::string>());
  for (const char* s : {"fig4_front_d0.04", "fig5_gauges_d0.04", "fig6_snapshots_d0.04", "fig7_cost"})
    EXPECT_TRUE(stems.count(s)) << s;
  // The grid study runs in both modes (issue 16), so its figure is always there.
  EXPECT_TRUE(stems.count("fig_grid_convergence"));
  // The convergence and sensitivity figures exist exactly when their data does.
  EXPECT_EQ(stems.count("fig_convergence") == 1, !metrics()["convergence"]["tables"].empty());
  EXPECT_EQ(stems.count("fig_sensitivity") == 1, !metrics()["sensitivity"].empty());
}

TEST(ReportFigures, EveryFigureHasANonEmptyPngThatDecodesAndIsNotBlank) {
  for (const auto& f : metrics()["figures"]) {
    SCOPED_TRACE(f["stem"].get<std::string>());
    ASSERT_TRUE(f["png"].is_string());
    const fs::path p = rt::report_dir() / f["png"].get<std::string>();
    ASSERT_TRUE(fs::exists(p));
    EXPECT_GT(fs::file_size(p), 0u);
    EXPECT_TRUE(v::has_png_signature(p));
    const v::RgbaImage img = v::read_png(p);  // throws on a bad chunk, CRC, stream or filter
    EXPECT_GT(v::colour_statistics(img).fraction_not_dominant, min_ink_fraction);
  }
}

TEST(ReportFigures, EveryFigureHasAnSvgThatIsWellFormedXmlWithRootSvg) {
  for (const auto& f : metrics()["figures"]) {
    SCOPED_TRACE(f["stem"].get<std::string>());
    // Fig. 6 is PNG only: an SVG of every particle is tens of MB at Δ = 0.005 m.
    const bool png_only = f["stem"].get<std::string>().rfind("fig6_snapshots", 0) == 0;
    ASSERT_EQ(f["svg"].is_string(), !png_only);
    if (png_only) continue;
    const fs::path p = rt::report_dir() / f["svg"].get<std::string>();
    ASSERT_TRUE(fs::exists(p));
    EXPECT_GT(fs::file_size(p), 0u);
    const auto r = v::check_xml(rt::read_text(p));
    EXPECT_TRUE(r.well_formed) << r.error;
    EXPECT_EQ(r.root, "svg");
  }
}

TEST(ReportFigures, EveryImageInTheFiguresFolderIsListed) {
  std::set<std::string> listed;
  for (const auto& f : metrics()["figures"])
    for (const char* k : {"png", "svg"})
      if (f[k].is_string()) listed.insert(f[k].get<std::string>());
  for (const auto& e : fs::directory_iterator(rt::report_dir() / "figures"))
    if (e.path().extension() == ".png" || e.path().extension() == ".svg") {
      EXPECT_TRUE(listed.count("figures/" + e.path().filename().string())) << e.path();
    }
}

// A report folder is read in a browser and shipped as a CI artifact: a figure over this is slow to open and most of
// the folder's size (Fig. 6's SVG at Δ = 0.005 m was 27 MB). The largest quick figure is ≈ 0.7 MB.
constexpr std::uintmax_t max_figure_bytes = 2'000'000;

TEST(ReportFigures, NoFileInTheFiguresFolderExceeds2Mb) {
  std::size_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(rt::report_dir() / "figures"))
    if (e.is_regular_file()) {
      ++n;
      EXPECT_LE(e.file_size(), max_figure_bytes) << e.path().filename();
    }
  EXPECT_GT(n, 0u);
}

// ---- metrics.json against the ledger and bench.csv of the same run -------------------------------------------

TEST(ReportMetrics, ListsClaimsC1ToC7WithVerdicts) {
  const json& c = metrics()["claims"];
  ASSERT_EQ(c.size(), 7u);
  std::map<std::string, int> counts;
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_EQ(c[i]["id"], std::string("C").append(std::to_string(i + 1)));
    const std::string verdict = c[i]["verdict"];
    EXPECT_TRUE(verdict == "PASS" || verdict == "FAIL" || verdict == "INCONCLUSIVE") << verdict;
    ++counts[verdict];
  }
  for (const char* v : {"PASS", "FAIL", "INCONCLUSIVE"}) EXPECT_EQ(metrics()["verdict_counts"][v], counts[v]) << v;
}

TEST(ReportMetrics, ClaimsJudgedByTheValidationToolAreCopiedUnchanged) {
  const json ledger = rt::read_json(rt::report_dir() / "validation" / "claims.json");
  for (const auto& c : metrics()["claims"]) {
    const std::string id = c["id"];
    if (id == "C5" || id == "C6") continue;  // judged from bench.csv, next test
    SCOPED_TRACE(id);
    const auto it = std::find_if(ledger["claims"].begin(), ledger["claims"].end(), [&](const json& l) { return l["id"] == id; });
    ASSERT_NE(it, ledger["claims"].end());
    EXPECT_EQ(c["verdict"], (*it)["verdict"]);
    EXPECT_EQ(c["statement"], (*it)["statement"]);
    EXPECT_EQ(c["checks"], (*it)["checks"]);
  }
}

/// bench.csv rows as (dim, order, cell) → ms per step, read independently of the report tool.
/// A serial bench.csv row's median and its windows' interval (ms_per_step_low, _high).
struct BenchTiming {
  double ms, low, high;
};

std::map<std::tuple<int, int, long long>, BenchTiming> bench_ms() {
  const std::string p = (rt::report_dir() / "bench" / "bench.csv").string();
  const auto dim = wcbsmpm::tables::read_column(p, "dim"), order = wcbsmpm::tables::read_column(p, "order"), cell = wcbsmpm::tables::read_column(p, "cell"),
             ms = wcbsmpm::tables::read_column(p, "ms_per_step"), threads = wcbsmpm::tables::read_column(p, "threads"),
             low = wcbsmpm::tables::read_column(p, "ms_per_step_low"), high = wcbsmpm::tables::read_column(p, "ms_per_step_high");
  std::map<std::tuple<int, int, long long>, BenchTiming> m;
  for (std::size_t i = 0; i < dim.size(); ++i)
    if (threads[i] == 1)
      m[{static_cast<int>(dim[i]), static_cast<int>(order[i]), std::llround(cell[i] * 1e9)}] = {ms[i], low[i], high[i]};
  return m;
}

TEST(ReportMetrics, CostClaimC5RatiosAreThoseOfBenchCsvAndTheVerdictFollowsTheBand) {
  namespace band = wcbsmpm::report::cost_tolerance;
  const auto ms = bench_ms();
  const json& c5 = metrics()["claims"][4];
  ASSERT_EQ(c5["id"], "C5");
  ASSERT_FALSE(c5["checks"].empty());
  bool any_fail = false, all_pass = true;
  for (const auto& k : c5["checks"]) {
    SCOPED_TRACE(k["scope"].get<std::string>());
    const std::string scope = k["scope"];  // "3D, Δ = 0.04 m"
    const int dim = scope[0] - '0';
    const double cell = std::stod(scope.substr(scope.find("= ") + 2));
    const auto& ratios = k["numbers"]["ratios_q_to_q_plus_1"];
    ASSERT_EQ(ratios.size(), 2u);
    bool inside = true, outside = false;
    for (int q = 1; q <= 2; ++q) {
      const BenchTiming& lower = ms.at({dim, q, std::llround(cell * 1e9)});
      const BenchTiming& upper = ms.at({dim, q + 1, std::llround(cell * 1e9)});
      const double expected = upper.ms / lower.ms;
      // bench.csv prints 6 significant digits; the ratio of two such numbers agrees to ~1e-5.
      EXPECT_NEAR(ratios[q - 1].get<double>(), expected, 1e-5 * expected);
      // The ratio's interval from the two rows' window intervals, judged against the band.
      const double low = upper.low / lower.high, high = upper.high / lower.low;
      EXPECT_NEAR(k["numbers"]["ratio_intervals"][q - 1][0].get<double>(), low, 1e-5 * low);
      EXPECT_NEAR(k["numbers"]["ratio_intervals"][q - 1][1].get<double>(), high, 1e-5 * high);
      inside = inside && low >= band::order_ratio_low && high <= band::order_ratio_high;
      outside = outside || high < band::order_ratio_low || low > band::order_ratio_high;
    }
    EXPECT_EQ(k["verdict"], inside ? "PASS" : outside ? "FAIL" : "INCONCLUSIVE");
    if (k["counts"].get<bool>()) {
      EXPECT_EQ(dim, 3);
      any_fail = any_fail || outside;
      all_pass = all_pass && inside;
    }
  }
  EXPECT_EQ(c5["verdict"], any_fail ? "FAIL" : all_pass ? "PASS" : "INCONCLUSIVE");
}

// Each cost row carries its windows' interval from bench.csv, holds its median, and both pages print it.
TEST(ReportMetrics, CostRowsCarryTheirWindowsIntervalAndThePagesShowIt) {
  const auto ms = bench_ms();
  const std::string md = rt::read_text(rt::report_dir() / "report.md");
  const std::string html = rt::read_text(rt::report_dir() / "index.html");
  ASSERT_FALSE(metrics()["cost"]["rows"].empty());
  for (const auto& row : metrics()["cost"]["rows"]) {
    if (row["threads"].get<int>() != 1) continue;
    const BenchTiming& b =
        ms.at({row["dim"].get<int>(), row["order"].get<int>(), std::llround(row["cell_m"].get<double>() * 1e9)});
    const double low = row["ms_per_step_low"].get<double>(), high = row["ms_per_step_high"].get<double>();
    EXPECT_EQ(low, b.low);
    EXPECT_EQ(high, b.high);
    EXPECT_LE(low, row["ms_per_step"].get<double>());
    EXPECT_GE(high, row["ms_per_step"].get<double>());
    const std::string interval = fmt::format("{:.4f}–{:.4f}", low, high);
    EXPECT_NE(md.find(fmt::format("| {:.4f} ({}) |", row["ms_per_step"].get<double>(), interval)), std::string::npos) << interval;
    EXPECT_NE(html.find("(" + interval + ")</td>"), std::string::npos) << interval;
  }
}

TEST(ReportMetrics, EveryValidationRunIsInTheReport) {
  const json vm = rt::read_json(rt::report_dir() / "validation" / "metrics.json");
  EXPECT_EQ(metrics()["validation"]["runs"], vm["runs"]);
  EXPECT_EQ(metrics()["validation"]["experiment"], vm["experiment"]);
}

// Every verdict the report shows carries its E, u and k (the claims' grid verdicts, judged by wcbsmpm-validate or, for
// C5 and C6, by the report); a null is allowed only beside a reason that says why.
TEST(ReportMetrics, EveryClaimsGridVerdictCarriesEUAndKOrSaysWhyNot) {
  for (const auto& c : metrics()["claims"])
    for (const char* key : {"at_paper_grid", "at_finest_grid"}) {
      SCOPED_TRACE(c["id"].get<std::string>() + " " + key);
      ASSERT_TRUE(c.contains(key) && c[key].is_object());
      const json& l = c[key];
      ASSERT_TRUE(l.contains("deciding") && l["deciding"].is_object());
      const json& d = l["deciding"];
      for (const char* k : {"E", "u", "k"}) {
        ASSERT_TRUE(d.contains(k)) << k;
        if (d[k].is_null()) {
          EXPECT_TRUE((d.contains("reason") && d["reason"].is_string() && !d["reason"].get<std::string>().empty()) ||
                      (l.contains("reason") && l["reason"].is_string()))
              << k << " is null without a reason";
        } else {
          EXPECT_TRUE(d[k].is_number()) << k;
        }
      }
      if (l["verdict"].is_string()) {
        const std::string v = l["verdict"];
        EXPECT_TRUE(v == "PASS" || v == "FAIL" || v == "INCONCLUSIVE") << v;
      }
    }
}

// The quick report runs Δ = 0.04 m only: the paper's grid is not run, and its verdicts say so (the paragraph at the
// top must not answer for a grid that was not run).
TEST(ReportMetrics, QuickModeSaysThePapersGridWasNotRun) {
  if (metrics()["generated"]["mode"] != "quick") GTEST_SKIP() << "full report: Δ = 0.02 m is run";
  for (const auto& c : metrics()["claims"]) {
    SCOPED_TRACE(c["id"].get<std::string>());
    EXPECT_TRUE(c["at_paper_grid"]["verdict"].is_null());
    EXPECT_NE(c["at_paper_grid"].value("reason", std::string()).find("not run"), std::string::npos);
  }
}

// ---- the pages -------------------------------------------------------------------------------------------

TEST(ReportPages, IndexHtmlRefersOnlyToFilesThatExistBesideIt) {
  const std::string html = rt::read_text(rt::report_dir() / "index.html");
  const auto refs = v::html_references(html);
  ASSERT_FALSE(refs.empty());
  std::set<std::string> anchors;
  for (const auto& r : refs) {
    SCOPED_TRACE(r);
    EXPECT_FALSE(v::is_external_reference(r)) << "the page must not need the network or absolute paths";
    if (r.empty() || r[0] == '#') {
      anchors.insert(r);
      continue;
    }
    const fs::path target = rt::report_dir() / r.substr(0, r.find_first_of("?#"));
    EXPECT_TRUE(fs::is_regular_file(target));
  }
  // Every in-page link has its target id.
  for (const auto& a : anchors)
    if (a.size() > 1) {
      EXPECT_NE(html.find("id=\"" + a.substr(1) + "\""), std::string::npos) << a;
    }
  // Every figure is on the page.
  for (const auto& f : metrics()["figures"])
    EXPECT_NE(html.find("src=\"" + f["png"].get<std::string>() + "\""), std::string::npos) << f["stem"];
}

// Each run is shown by the paper's rules and the robust ones, side by side, with its own numbers, in both renderings.
TEST(ReportPages, EveryRunIsShownByBothMeasurementRules) {
  const std::string html = rt::read_text(rt::report_dir() / "index.html");
  const std::string md = rt::read_text(rt::report_dir() / "report.md");
  for (const auto& r : metrics()["validation"]["runs"]) {
    SCOPED_TRACE(r["label"].get<std::string>());
    ASSERT_TRUE(r["robust_rules"].is_object()) << "a run of this tree without Hvol_/L_star_depth";
    const std::string both = fmt::format("{:.4f} / {:.4f}", r["front"]["window"]["rms"].get<double>(),
                                         r["robust_rules"]["front"]["window"]["rms"].get<double>());
    EXPECT_NE(html.find("<td>" + r["label"].get<std::string>() + "</td>\n<td>" + both + "</td>"), std::string::npos);
    EXPECT_NE(md.find("| " + r["label"].get<std::string>() + " | " + both + " |"), std::string::npos);
  }
}

// The claims table: a row per claim at the paper's grid, its verdict there in bold (or "—" where that grid has none).
TEST(ReportPages, ReportMdStatesEveryClaimWithItsVerdict) {
  const std::string md = rt::read_text(rt::report_dir() / "report.md");
  EXPECT_NE(md.find(metrics()["title"].get<std::string>()), std::string::npos);
  for (const auto& c : metrics()["claims"]) {
    const std::string row_start = "| **" + c["id"].get<std::string>() + "** ";
    const auto p = md.find(row_start);
    ASSERT_NE(p, std::string::npos) << c["id"];
    const std::string row = md.substr(p, md.find('\n', p) - p);
    const json& v = c["at_paper_grid"]["verdict"];
    EXPECT_NE(row.find(v.is_string() ? "**" + v.get<std::string>() + "** |" : "| — |"), std::string::npos) << row;
  }
}

// The reviewer's first screen (what a CI job summary or a repository page shows before scrolling): the paper and the
// experiment cited in full and the claims table begun.
TEST(ReportPages, ReportMdsFirstScreenHasTheCitationsAndTheClaimsTableHeader) {
  std::istringstream in(rt::read_text(rt::report_dir() / "report.md"));
  std::string first_screen;
  constexpr int screen_lines = 40;  // a terminal or a rendered page's first screen
  int n = 0;
  for (std::string line; n < screen_lines && std::getline(in, line); ++n) first_screen += line + "\n";
  for (const char* s : {"Weakly compressible B-spline material point method for dam-break flow",
                        "Applied Mathematics and Mechanics", "44 (2023)", "Lobovský", "Botia-Vera", "Castellana",
                        "Mas-Soler", "Souto-Iglesias", "Experimental investigation of dynamic pressure loads during dam "
                        "break", "Journal of Fluids and Structures 48, 407–434",
                        "| claim | criterion as read | grid | deciding quantity | value | reference | E | u (k = 2) | verdict |",
                        "combined standard uncertainty u at k = 2"})
    EXPECT_NE(first_screen.find(s), std::string::npos) << s;
}

/// The main part of report.md: everything before the first appendix heading.
std::string main_part() {
  const std::string md = rt::read_text(rt::report_dir() / "report.md");
  const auto a = md.find("\n## Appendix A.");
  EXPECT_NE(a, std::string::npos) << "no appendix heading";
  return md.substr(0, a);
}

// The main part answers the question in about ten minutes of reading (~250 words a minute); the rest is appendices.
// The quick report's main part is ≈ 2000 words; the full one adds the figures of a second grid.
constexpr std::size_t max_main_part_words = 2500;

TEST(ReportPages, TheMainPartBeforeTheAppendicesIsAtMost2500Words) {
  const std::string m = main_part();
  EXPECT_LE(v::word_count(m), max_main_part_words);
  // It is the main part: the answer, the figures, the impact pressure and the findings are in it.
  for (const char* s : {"## The answer", "fig4_front_d", "fig5_gauges_d", "## Impact pressure", "## Findings"})
    EXPECT_NE(m.find(s), std::string::npos) << s;
}

// A reader cannot follow internal tracker references, nor paths of the machine that made the report.
TEST(ReportPages, IndexHtmlsTextHasNoIssueOrFindingNumbersAndNoMachinePaths) {
  const std::string text = v::visible_text(rt::read_text(rt::report_dir() / "index.html"));
  ASSERT_GT(v::word_count(text), 1000u) << "the page has its text";
  for (const auto& t : v::tracker_references_in(text)) ADD_FAILURE() << "tracker reference: " << t;
  const std::string out = fs::absolute(rt::report_dir()).lexically_normal().string();
  for (const auto& p : v::absolute_paths_in(text, {out})) ADD_FAILURE() << "absolute path: " << p;
  const std::string md = rt::read_text(rt::report_dir() / "report.md");
  for (const auto& p : v::absolute_paths_in(md, {out})) ADD_FAILURE() << "absolute path in report.md: " << p;
}

// ---- the grid study of the dam break (issue 16) -----------------------------------------------------------

const json& grid_study() { return metrics()["grid_study"]; }

TEST(ReportGridStudy, MetricsJsonHasTheMeasuredStudyForOrders1To3WithThreeGridsOrMore) {
  ASSERT_EQ(grid_study()["status"], "measured") << grid_study().value("why", std::string());
  std::set<int> orders;
  for (const auto& o : grid_study()["orders"]) {
    orders.insert(o["order"].get<int>());
    EXPECT_GE(o["cell_m"].size(), 3u) << o["order"];
    EXPECT_FALSE(o["quantities"].empty()) << o["order"];
  }
  EXPECT_EQ(orders, (std::set<int>{1, 2, 3}));
}

TEST(ReportGridStudy, GivenSrqsCarryTheValidationToolsNumbersAndTheOthersNone) {
  const json study = rt::read_json(rt::report_dir() / "validation" / "grid_study.json");
  ASSERT_EQ(study["orders"].size(), grid_study()["orders"].size());
  for (std::size_t i = 0; i < study["orders"].size(); ++i) {
    const json& from = study["orders"][i];
    const json& o = grid_study()["orders"][i];
    ASSERT_EQ(o["order"], from["order"]);
    for (const auto& q : o["quantities"]) {
      SCOPED_TRACE(fmt_label(o["order"].get<int>(), q["name"].get<std::string>()));
      const json& f = from["quantities"][q["name"].get<std::string>()];
      const bool given = q["given"].get<bool>();
      // Given exactly when every run of the order reaches the end of the SRQ's window.
      EXPECT_EQ(given, q["needs_t_star"].get<double>() <= o["runs_end_t_star"].get<double>() + 1e-9);
      if (!given) {
        for (const char* k : {"values", "p", "extrapolated", "U", "vv20"}) EXPECT_TRUE(q[k].is_null()) << k;
        continue;
      }
      EXPECT_EQ(q["values"], f["values"]);
      for (const char* k : {"p", "type", "extrapolated", "U"}) EXPECT_EQ(q[k], f[k]) << k;
      if (f["vv20"].is_object()) {
        for (const char* k : {"S", "D", "E", "u_num", "u_input", "u_D", "u_val", "verdict"}) EXPECT_EQ(q["vv20"][k], f["vv20"][k]) << k;
      }
    }
  }
}

TEST(ReportGridStudy, QuickModeSaysWhichSrqsItsShortRunsCannotGive) {
  if (metrics()["generated"]["mode"] != "quick") GTEST_SKIP() << "full report: every run reaches T* = 8";
  // The quick study runs to t = 0.5 s (T* = 2.86): the front SRQs are given, the gauge windows (to T* = 6) and the
  // total variations (over [0, 8]) are not.
  for (const auto& o : grid_study()["orders"])
    for (const auto& q : o["quantities"]) {
      const std::string name = q["name"];
      SCOPED_TRACE(fmt_label(o["order"].get<int>(), name));
      const bool window = name.find("_mean_H_star") != std::string::npos || name.find("_rms_H_star") != std::string::npos ||
                          name.find("_rms_Hvol_star") != std::string::npos ||
                          name.find("_tv_per_t_star") != std::string::npos;
      EXPECT_EQ(q["given"].get<bool>(), !window || name == "front_rms_L_star");
    }
  EXPECT_FALSE(grid_study()["not_given"].empty());
}

/// The part of text from the first occurrence of `from` up to the next `to` (or the end).
std::string between(const std::string& text, const std::string& from, const std::string& to) {
  const auto a = text.find(from);
  if (a == std::string::npos) return {};
  const auto b = text.find(to, a + from.size());
  return text.substr(a, b == std::string::npos ? std::string::npos : b - a);
}

/// A unit or name as report.md writes it: Markdown-escaped ('*' → "\*").
std::string md_escaped(const std::string& text) {
  std::string s;
  for (const char c : text) s += c == '*' ? std::string("\\*") : std::string(1, c);
  return s;
}

TEST(ReportGridStudy, IndexHtmlHasTheSectionWithAGciAndAVv20TablePerOrder) {
  const std::string html = rt::read_text(rt::report_dir() / "index.html");
  const std::string section = between(html, ">Appendix B. Grid study of the dam break", "<h2 ");
  ASSERT_FALSE(section.empty());
  EXPECT_EQ(section.find("Not measured"), std::string::npos);
  for (const auto& o : grid_study()["orders"]) {
    const int q = o["order"];
    SCOPED_TRACE(q);
    // Per order its heading line, then the GCI table, then the V&V 20 table.
    const std::string part = between(section, "<strong>q = " + std::to_string(q) + ":", q < 3 ? "<strong>q = " : "</body>");
    ASSERT_FALSE(part.empty());
    const std::string gci = between(part, "<table>", "</table>");
    ASSERT_FALSE(gci.empty());
    for (const auto& e : o["quantities"]) EXPECT_NE(gci.find("<td>" + e["name"].get<std::string>() + "</td>"), std::string::npos) << e["name"];
    const std::string vv = between(part.substr(part.find("</table>")), "<table>", "</table>");
    ASSERT_FALSE(vv.empty());
    EXPECT_NE(vv.find("<th>u_val</th>"), std::string::npos);
    for (const auto& e : o["quantities"]) {
      if (e["given"].get<bool>()) {
        EXPECT_NE(vv.find("<td>" + e["name"].get<std::string>() + "</td>"), std::string::npos) << e["name"];
      }
    }
  }
}

TEST(ReportGridStudy, ReportMdHasTheSectionWithAGciTableRowPerOrderAndSrq) {
  const std::string md = rt::read_text(rt::report_dir() / "report.md");
  const std::string section = between(md, "## Appendix B. Grid study of the dam break", "\n## ");
  ASSERT_FALSE(section.empty());
  EXPECT_EQ(section.find("Not measured"), std::string::npos);
  for (const auto& o : grid_study()["orders"]) {
    const int q = o["order"];
    SCOPED_TRACE(q);
    const std::string table = between(section, "**q = " + std::to_string(q) + ":", "V&V 20 at");
    ASSERT_FALSE(table.empty());
    for (const auto& e : o["quantities"])
      EXPECT_NE(table.find("| " + e["name"].get<std::string>() + " | " + md_escaped(e["unit"].get<std::string>()) + " |"),
                std::string::npos)
          << e["name"];
  }
}

// ---- every convergence result in the main job (issue 16, item 4) ---------------------------------------------

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

TEST(ReportConvergence, NoSectionSaysNotYetMeasured) {
  // The job runs the convergence studies it reports (quick mode: the reduced study), so on a fresh tree too.
  for (const char* page : {"index.html", "report.md"}) {
    SCOPED_TRACE(page);
    EXPECT_EQ(lower(rt::read_text(rt::report_dir() / page)).find("not yet measured"), std::string::npos);
  }
  const json& c = metrics()["convergence"];
  EXPECT_EQ(c["status"], "measured");
  EXPECT_TRUE(c["unreadable"].empty()) << c["unreadable"].dump();
  ASSERT_TRUE(metrics()["literature_claims"].is_array());
  std::set<std::string> ids;
  for (const auto& l : metrics()["literature_claims"]) ids.insert(l["id"].get<std::string>());
  EXPECT_EQ(ids, (std::set<std::string>{"L1", "L2"}));
}

TEST(ReportConvergence, EveryStudyOfTheSuiteHasItsTablesAndTheReportSaysWhichStudyItIs) {
  const json& c = metrics()["convergence"];
  // The suite's study list (verification/convergence/CMakeLists.txt writes it beside the binaries).
  std::ifstream list(fs::path(WCBSMPM_BUILD_DIR) / "verification" / "convergence" / "studies.txt");
  ASSERT_TRUE(list.good());
  std::set<std::string> studies, reported;
  for (std::string line; std::getline(list, line);)
    if (!line.empty()) studies.insert(line.substr(0, line.find(' ')));
  for (const auto& t : c["tables"]) reported.insert(t["study"].get<std::string>());
  EXPECT_EQ(reported, studies);
  ASSERT_TRUE(c["main_job"].is_object()) << "main_job.json: the job records which study it reports";
  const std::string study = c["main_job"]["study"], description = c["main_job"]["description"];
  ASSERT_TRUE(study == "full" || study == "reduced") << study;
  const std::string html = rt::read_text(rt::report_dir() / "index.html");
  const std::string md = rt::read_text(rt::report_dir() / "report.md");
  EXPECT_NE(md.find(description), std::string::npos);
  if (study == "reduced") {
    // The reduced study: the three coarsest levels of every study, said so on both pages and at L1, L2.
    EXPECT_EQ(metrics()["generated"]["mode"], "quick");
    for (const auto& t : c["tables"]) EXPECT_EQ(t["h"].size(), 3u) << t["study"] << "/" << t["quantity"];
    EXPECT_NE(description.find("3 coarsest levels"), std::string::npos);
    EXPECT_NE(v::visible_text(html).find("judged on the reduced convergence study"), std::string::npos);
    EXPECT_NE(md.find("(judged on the reduced convergence study: see above)"), std::string::npos);
  } else {
    for (const auto& t : c["tables"]) EXPECT_GE(t["h"].size(), 4u) << t["study"] << "/" << t["quantity"];
  }
}

// ---- Fig. 5's uncertainty band (issue 16, item 3) ---------------------------------------------------------------

TEST(ReportGaugeUncertainty, TheBandIsTheFinestRunsGaugeValuesWithANonNegativeU) {
  const fs::path csv = rt::report_dir() / "figures" / "data" / "gauge_uncertainty.csv";
  ASSERT_TRUE(fs::exists(csv));
  const auto order = wcbsmpm::tables::read_column(csv.string(), "order"), cell = wcbsmpm::tables::read_column(csv.string(), "cell_m");
  const auto t = wcbsmpm::tables::read_column(csv.string(), "T_star"), h = wcbsmpm::tables::read_column(csv.string(), "H_star");
  const auto u = wcbsmpm::tables::read_column(csv.string(), "U");
  ASSERT_FALSE(order.empty());
  for (const double x : u) EXPECT_GE(x, 0.0);
  // Each row's H* is the finest run's own probe reading at that T*: look it up in the run's probes.csv.
  std::ifstream runs(rt::report_dir() / "validation" / "grid_study_runs.txt");
  std::map<std::string, fs::path> finest;  // "q,cell" → run folder
  for (std::string folder; std::getline(runs, folder);) {
    const json m = rt::read_json(fs::path(folder) / "manifest.json");
    finest[std::to_string(m["case"]["basis"]["order"].get<int>()) + "," +
           fmt_cell(m["case"]["domain"]["cell"].get<double>())] = folder;
  }
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::map<std::string, wcbsmpm::tables::ReferenceSeries> probes;  // "q,cell,gauge" → the finest run's H* series
  std::size_t checked = 0;
  for (std::size_t i = 0; std::getline(in, line); ++i) {
    std::vector<std::string> fields;
    std::stringstream row(line);
    for (std::string field; std::getline(row, field, ',');) fields.push_back(field);
    ASSERT_EQ(fields.size(), 6u) << line;
    const std::string name = fields[2];
    const std::string key = std::to_string(static_cast<int>(order[i])) + "," + fmt_cell(cell[i]);
    ASSERT_TRUE(finest.count(key)) << key;
    if (!probes.count(key + "," + name))
      probes[key + "," + name] = wcbsmpm::tables::read_two_column_table((finest[key] / "probes.csv").string(), "T_star", "H_" + name);
    const auto& probe = probes[key + "," + name];
    const auto at = std::find_if(probe.t_star.begin(), probe.t_star.end(),
                                 [&](double x) { return std::abs(x - t[i]) <= 1e-5 * std::max(1.0, x); });
    // 1e-5: the CSV prints T* and H* with 6 significant digits (relative 5e-6 rounding).
    ASSERT_NE(at, probe.t_star.end()) << key << " " << name << " T* = " << t[i];
    EXPECT_NEAR(h[i], probe.value[static_cast<std::size_t>(at - probe.t_star.begin())], 1e-5 * std::max(1.0, h[i]));
    ++checked;
  }
  EXPECT_EQ(checked, order.size());
}

TEST(ReportGaugeUncertainty, Fig5HasTheBandExactlyAtTheStudysFinestCell) {
  // Quick mode: the study's finest grid (0.01 m, runs to T* = 2.86) is not a Δ the figures are drawn at, so no
  // Fig. 5 has a band; the full report draws it at Δ = 0.005 m.
  const fs::path csv = rt::report_dir() / "figures" / "data" / "gauge_uncertainty.csv";
  const auto cell = wcbsmpm::tables::read_column(csv.string(), "cell_m");
  ASSERT_FALSE(cell.empty());
  const std::string finest = fmt_cell(*std::min_element(cell.begin(), cell.end()));
  for (const auto& f : metrics()["figures"]) {
    const std::string stem = f["stem"];
    if (stem.rfind("fig5_gauges_d", 0) != 0) continue;
    SCOPED_TRACE(stem);
    const bool at_finest = stem == "fig5_gauges_d" + finest;
    EXPECT_EQ(f["command"].get<std::string>().find("gauge_uncertainty.csv") != std::string::npos, at_finest);
    EXPECT_EQ(f["caption"].get<std::string>().find("H* ± U of the grid study") != std::string::npos, at_finest);
  }
}


// ---- impact pressure (issue 18) -------------------------------------------------------------------------

const json& impact_source() {
  static const json j = rt::read_json(rt::report_dir() / "validation" / "impact_pressure.json");
  return j;
}

TEST(ReportImpactPressure, MetricsJsonHasS1ToS4ForEveryRunWithTheValidationToolsNumbers) {
  const json& ip = metrics()["impact_pressure"];
  ASSERT_EQ(ip["status"], "measured");
  ASSERT_FALSE(impact_source()["runs"].empty());
  std::set<std::string> labels;
  for (const auto& r : impact_source()["runs"]) {
    const std::string label = r["label"];
    SCOPED_TRACE(label);
    labels.insert(label);
    ASSERT_TRUE(ip["runs"].contains(label));
    const json& m = ip["runs"][label]["impact"];
    EXPECT_EQ(m, r["impact"]);  // copied unchanged (nlohmann prints doubles to round-trip)
    ASSERT_TRUE(m["present"].get<bool>());
    for (const char* n : {"S1", "S2", "S3", "S4"}) {
      SCOPED_TRACE(n);
      ASSERT_TRUE(m["sensors"].contains(n));
      EXPECT_TRUE(m["sensors"][n]["peak_raw_p_star"].is_number());
      EXPECT_TRUE(m["sensors"][n]["peak_filtered_p_star"].is_number());
      EXPECT_TRUE(m["sensors"][n]["impulse_pa_s"].is_number());
      EXPECT_TRUE(m["sensors"][n]["table2_p_star"]["median"].is_number());
    }
    // The derived ratio is the quotient of the copied numbers.
    EXPECT_TRUE(close(ip["runs"][label]["s2"]["impulse_over_median"].get<double>(),
                      m["sensors"]["S2"]["impulse_pa_s"].get<double>() / m["band_median_impulse_pa_s"].get<double>()));
  }
  EXPECT_EQ(labels.size(), ip["runs"].size());
  // Quick mode: q = 1, 2, 3 at Δ = 0.04 m, the report's runs to T* = 8.
  for (const char* l : {"q1_d0.04", "q2_d0.04", "q3_d0.04"}) EXPECT_TRUE(labels.count(l)) << l;
  // The convergence table has a row per run, by order.
  std::size_t rows = 0;
  for (const auto& o : ip["convergence"]) rows += o["rows"].size();
  EXPECT_EQ(rows, labels.size());
}

TEST(ReportImpactPressure, PagesHaveTheSectionWithThePeakTableAndStateTheFinding) {
  const std::string html = rt::read_text(rt::report_dir() / "index.html");
  const std::string md = rt::read_text(rt::report_dir() / "report.md");
  // The main part's section (the finding, the peaks against the band) and the appendix (definitions, tables).
  for (const char* s : {">Impact pressure on the downstream wall (S1–S4)</h2>", ">Appendix D. Impact pressure", "far above",
                        "wall_pressure.hpp", "<th>S2 impulse (Pa s)</th>", "<th>impulse ÷ median curve's</th>"})
    EXPECT_NE(html.find(s), std::string::npos) << s;
  for (const char* s : {"## Impact pressure on the downstream wall (S1–S4)", "far above", "experiment: median"})
    EXPECT_NE(md.find(s), std::string::npos) << s;
  for (const auto& [label, r] : metrics()["impact_pressure"]["runs"].items()) {
    EXPECT_NE(html.find("<td>" + label + "</td>"), std::string::npos) << label;
    EXPECT_NE(md.find("| " + label + " |"), std::string::npos) << label;
  }
  bool finding = false;
  for (const auto& f : metrics()["findings"]) finding = finding || f.get<std::string>().rfind("Impact pressure", 0) == 0;
  EXPECT_TRUE(finding);
}

TEST(ReportImpactPressure, TheFig31FigureIsDrawnAtTheReportsCellWithEveryOrder) {
  const json& fig = metrics()["impact_pressure"]["figure"];
  ASSERT_TRUE(fig.is_object());
  EXPECT_EQ(fmt_cell(fig["cell_m"].get<double>()), "0.04");  // quick mode has Δ = 0.04 m only
  EXPECT_EQ(fig["runs"].size(), 3u);
  bool found = false;
  for (const auto& f : metrics()["figures"]) {
    if (f["stem"] != "fig_pressure_s2_d0.04") continue;
    found = true;
    for (const char* ext : {"png", "svg"}) {
      ASSERT_TRUE(f[ext].is_string()) << ext;
      EXPECT_TRUE(fs::exists(rt::report_dir() / f[ext].get<std::string>())) << ext;
    }
    EXPECT_NE(f["caption"].get<std::string>().find("2.5–97.5 %"), std::string::npos);
  }
  EXPECT_TRUE(found);
  const std::string html = rt::read_text(rt::report_dir() / "index.html");
  EXPECT_NE(html.find("figures/fig_pressure_s2_d0.04.png"), std::string::npos);
}

TEST(ReportImpactPressure, FigureDataIsTheCentredMovingMeanOfTheRunsS2AndGivesTheTablesPeaks) {
  namespace val = wcbsmpm::validation;
  const fs::path list = rt::report_dir() / "figures" / "data" / "pressure_s2_files.csv";
  const auto files = wcbsmpm::tables::read_text_column(list.string(), "file");
  const auto orders = wcbsmpm::tables::read_column(list.string(), "order");
  ASSERT_EQ(files.size(), 3u);
  const val::ImpactDefinitions d{};
  for (std::size_t f = 0; f < files.size(); ++f) {
    SCOPED_TRACE(files[f]);
    const std::string data = (rt::report_dir() / files[f]).string();
    const auto t = wcbsmpm::tables::read_column(data, "T_star"), raw = wcbsmpm::tables::read_column(data, "P_star_raw"),
               filtered = wcbsmpm::tables::read_column(data, "P_star_filtered"), window = wcbsmpm::tables::read_column(data, "window_samples");
    // The run the file stands for, and its own inputs.
    const std::string cell = fmt_cell(metrics()["impact_pressure"]["figure"]["cell_m"].get<double>());
    const int q = static_cast<int>(orders[f]);
    const fs::path run = rt::report_dir() / "runs" / ("dambreak_q" + std::to_string(q) + "_d" + cell);
    const json c = rt::read_json(run / "manifest.json")["case"];
    const double rho0 = c["fluid"].value("rho0", 1000.0), g = std::abs(c["gravity"][1].get<double>()),
                 h0 = c["reference"]["h0"].get<double>(), dx = c["domain"]["cell"].get<double>();
    const std::string pressure = (run / "pressure.csv").string();
    const auto pt = wcbsmpm::tables::read_column(pressure, "t"), pmean = wcbsmpm::tables::read_column(pressure, "Pmean_S2");
    ASSERT_EQ(raw.size(), pmean.size());
    ASSERT_GE(pt.size(), 2u);
    // The window: one cell's crossing time at 2√(g h0), in samples of the 20 kHz record.
    const auto k = static_cast<std::size_t>(std::max(1.0, std::round(dx / (2.0 * std::sqrt(g * h0)) / (pt[1] - pt[0]))));
    EXPECT_GT(k, 1u);
    for (double w : window) ASSERT_EQ(static_cast<std::size_t>(w), k);
    // Raw: Pmean/(ρ0 g h0); the file prints 17 digits, so only the scaling's rounding differs (a few ulp).
    for (std::size_t i = 0; i < raw.size(); ++i)
      ASSERT_NEAR(raw[i], pmean[i] / (rho0 * g * h0), 1e-14 * std::max(1.0, std::abs(raw[i]))) << i;
    // Filtered: the centred mean of k samples (fewer at the ends), summed directly here. The tool sums by prefix
    // sums over the whole record (≈ 28 000 samples of |P*| ≲ 10): their rounding, √N ε Σ|P*| ≈ 170·1.1e-16·3e5
    // ≈ 6e-9 at worst on a window's sum, is below 1e-10 on its mean (k > 100 here), so 1e-9 tells a real
    // difference (one sample more or less in a window moves the mean by ≳ 1e-4 near the impact) from rounding.
    const std::size_t half = k / 2;
    double max_diff = 0.0;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      const std::size_t lo = i >= half ? i - half : 0, hi = std::min(raw.size(), i + half + 1);
      long double sum = 0.0L;
      for (std::size_t j = lo; j < hi; ++j) sum += raw[j];
      max_diff = std::max(max_diff, std::abs(filtered[i] - static_cast<double>(sum / static_cast<long double>(hi - lo))));
    }
    EXPECT_LT(max_diff, 1e-9);
    // The section's filtered and raw S2 peaks are this series' largest values in the impact window.
    const std::string label = "q" + std::to_string(q) + "_d" + cell;
    const json& m = metrics()["impact_pressure"]["runs"][label]["impact"];
    const double t_imp = m["impact_t_star"].get<double>();
    double peak_f = -INFINITY, peak_r = -INFINITY;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] >= t_imp - d.before && t[i] <= t_imp + d.after) {
        peak_f = std::max(peak_f, filtered[i]);
        peak_r = std::max(peak_r, raw[i]);
      }
    EXPECT_NEAR(peak_f, m["sensors"]["S2"]["peak_filtered_p_star"].get<double>(), 1e-9);
    EXPECT_NEAR(peak_r, m["sensors"]["S2"]["peak_raw_p_star"].get<double>(), 1e-9);
  }
}

}  // namespace
