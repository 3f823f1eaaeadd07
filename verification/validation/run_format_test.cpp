// The run format dambreak-run/1 (docs/run_format.md) from the outside: folders written here, by this test and not
// by wcbsmpm, are judged by wcbsmpm-validate to the metrics their construction implies; every malformed folder of
// bad_inputs/run_format gets its one-line error and no output; run.json's text never becomes markup.
#include "validation/dambreak_metrics.hpp"
#include "validation/experiment.hpp"
#include "validation/run_folder.hpp"
#include "wcbsmpm/run_description.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
namespace v = wcbsmpm::validation;
using nlohmann::json;

const v::Experiment& experiment() {
  static const v::Experiment e = v::load_experiment(WCBSMPM_REFERENCE_DIR);
  return e;
}

/// A scratch folder of its own per test, emptied first.
fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(WCBSMPM_RUNS_DIR) / "run_format" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

/// Linear interpolation of s at t, clamped to its ends (the writer's own, not the suite's).
double at(const v::Series& s, double t) {
  if (t <= s.t_star.front()) return s.value.front();
  if (t >= s.t_star.back()) return s.value.back();
  const auto hi = std::upper_bound(s.t_star.begin(), s.t_star.end(), t) - s.t_star.begin();
  const auto i = static_cast<std::size_t>(hi);
  const double w = (t - s.t_star[i - 1]) / (s.t_star[i] - s.t_star[i - 1]);
  return s.value[i - 1] + w * (s.value[i] - s.value[i - 1]);
}

/// A folder of the format as another solver would write it: the experiment's front plus front_offset and its
/// ETSIN 01 gauges plus gauge_offset, sampled at every T* where the experiment has a sample (so the suite, which
/// reads the model at the experiment's own samples, sees exactly the offsets).
void write_offset_run(const fs::path& folder, double resolution_m, double front_offset, double gauge_offset,
                      const json& extra = json::object()) {
  fs::create_directories(folder);
  std::set<double> times;
  for (double t : experiment().front.t_star) times.insert(t);
  for (const char* g : {"H1", "H2", "H3", "H4"})
    for (double t : experiment().gauges.at(g).at("etsin01").t_star)
      if (t <= 8.0) times.insert(t);
  std::ofstream p(folder / "probes.csv");
  p << "# written by run_format_test: the experiment's curves plus known offsets\n";
  p << "T_star,L_star,H_H1,H_H2,H_H3,H_H4\n";
  p.precision(17);
  for (double t : times) {
    p << t << ',' << at(experiment().front, t) + front_offset;
    for (const char* g : {"H1", "H2", "H3", "H4"}) p << ',' << at(experiment().gauges.at(g).at("etsin01"), t) + gauge_offset;
    p << '\n';
  }
  json d = {{"format", "dambreak-run/1"}, {"solver", {{"name", "offset writer"}, {"version", "1"}}},
            {"case", "lobovsky2014_h300"}, {"dimension", 2},    {"resolution_m", resolution_m},
            {"series", "offsets"},          {"release", "instantaneous"}, {"front_rule", "centre"}};
  d.update(extra);
  std::ofstream(folder / "run.json") << d.dump(2) << '\n';
}

json read_json(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct ToolResult {
  int status = 0;
  std::string err;
};

/// wcbsmpm-validate ARGS, stderr captured.
ToolResult validate(const std::string& args, const fs::path& err_file) {
  const std::string cmd = std::string(WCBSMPM_VALIDATE) + " " + args + " --quiet 2> " + err_file.string();
  const int raw = std::system(cmd.c_str());
  return {WEXITSTATUS(raw), read_text(err_file)};
}

TEST(RunFormat, AFolderWrittenByAnotherProgramGetsTheMetricsItsOffsetsImply) {
  const fs::path root = scratch("offsets_one");
  // Front 0.05 L* ahead of the experiment, gauges 0.03 H* above ETSIN 01: the RMS of a constant difference is it.
  write_offset_run(root / "run", 0.02, 0.05, 0.03);
  const v::RunData r = v::load_run((root / "run").string());
  EXPECT_FALSE(r.settings.native);
  EXPECT_FALSE(r.settings.states_order);
  EXPECT_EQ(r.settings.series, "offsets");
  EXPECT_EQ(r.label, "offsets_d0.02");
  const v::RunMetrics m = v::compute_run_metrics(r, experiment(), v::MetricDefinitions{});
  // The suite reads the model at the experiment's samples, where the file holds exp + offset: equal to rounding.
  EXPECT_NEAR(m.front.window.rms, 0.05, 1e-9);
  EXPECT_NEAR(m.front.early.mean, 0.05, 1e-9);
  for (const char* g : {"H1", "H2", "H3", "H4"}) EXPECT_NEAR(m.gauges.at(g).pre_reflection.at("etsin01").rms, 0.03, 1e-9) << g;
}

TEST(RunFormat, ThreeResolutionsOfOneSeriesGetAGridStudyAndTheFrontAndGaugeClaimsOnly) {
  const fs::path root = scratch("offsets_series");
  std::string args;
  // An offset that shrinks with the resolution, 0.02 + 2 Δ: a converging series.
  for (double dx : {0.04, 0.02, 0.01}) {
    const fs::path f = root / ("d" + std::to_string(dx));
    write_offset_run(f, dx, 0.02 + 2.0 * dx, 0.01 + dx);
    args += f.string() + " ";
  }
  const ToolResult t = validate(args + "--out " + (root / "out").string() + " --grid-study", root / "err.txt");
  ASSERT_EQ(t.status, 0) << t.err;
  const json claims = read_json(root / "out" / "claims.json");
  ASSERT_EQ(claims["solvers"].size(), 1u);
  EXPECT_EQ(claims["solver"], "offset writer 1");
  // No B-spline order stated: the order claims C3–C7 are not judged.
  ASSERT_EQ(claims["claims"].size(), 2u);
  EXPECT_EQ(claims["claims"][0]["id"], "C1");
  EXPECT_EQ(claims["claims"][1]["id"], "C2");
  for (const auto& k : claims["claims"][0]["checks"]) EXPECT_NE(k["scope"].get<std::string>().find("offsets"), std::string::npos);
  const json study = read_json(root / "out" / "grid_study.json");
  EXPECT_TRUE(study["orders"].empty());
  ASSERT_EQ(study["peer_series"].size(), 1u);
  EXPECT_EQ(study["peer_series"][0]["series"], "offsets");
  EXPECT_EQ(study["peer_series"][0]["cell_m"].size(), 3u);
  // The front RMS over the series is 0.02 + 2 Δ by construction; the study's grids carry those values.
  const json& rms = study["peer_series"][0]["quantities"]["front_rms_L_star"];
  ASSERT_TRUE(rms.is_object());
  const auto cells = rms["cell_m"].get<std::vector<double>>();
  const auto values = rms["values"].get<std::vector<double>>();
  ASSERT_EQ(values.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(values[i], 0.02 + 2.0 * cells[i], 1e-9);
  // The C1 front RMS check at the paper's resolution has a u from that study (a number, not "unknown").
  const json& deciding = claims["claims"][0]["at_paper_grid"]["comparisons"][0];
  EXPECT_EQ(deciding["quantity"], "front L* RMS, offsets");
  EXPECT_TRUE(deciding["u_num"].is_number()) << deciding.dump();
}

TEST(RunFormat, TheArrivalRuleFiresForACodeWhoseFluidStopsAStandoffShortOfTheWall) {
  // A front that runs at 3 L* per T* from the column's face up to 1 cm short of the wall, and stays there: a code
  // whose fluid keeps one 1 cm spacing from its wall particles.
  auto write = [](const fs::path& folder, const json& extra) {
    fs::create_directories(folder);
    std::ofstream p(folder / "probes.csv");
    p.precision(17);  // the front at rest stands exactly at the standoff: written to full precision, as the format asks
    p << "T_star,L_star\n";
    const double stop = (1.61 - 0.01) / 0.3;
    for (int i = 0; i <= 800; ++i) {
      const double t = 0.01 * i;
      p << t << ',' << std::min(2.0 + 3.0 * t, stop) << '\n';
    }
    json d = {{"format", "dambreak-run/1"}, {"solver", "standoff writer"}, {"case", "lobovsky2014_h300"},
              {"dimension", 2},             {"resolution_m", 0.01},       {"series", "standoff"}};
    d.update(extra);
    std::ofstream(folder / "run.json") << d.dump() << '\n';
  };
  const fs::path root = scratch("standoff");
  write(root / "default", json::object());
  write(root / "stated", {{"wall_standoff_m", 0.01}});
  const v::MetricDefinitions defs;
  const v::RunMetrics by_default = v::compute_run_metrics(v::load_run((root / "default").string()), experiment(), defs);
  const v::RunMetrics stated = v::compute_run_metrics(v::load_run((root / "stated").string()), experiment(), defs);
  // Default standoff: half a spacing, 5 mm; the front stops 10 mm short, so it never arrives.
  EXPECT_TRUE(std::isnan(by_default.front.arrival));
  // Stated: it arrives where L* reaches 1.60/0.3, at T* = (5.3333 − 2)/3 = 1.111 (the first sample at or after).
  EXPECT_NEAR(stated.front.arrival, (1.60 / 0.3 - 2.0) / 3.0, 0.01);
}

/// Whether `needle` occurs in `md` without a backslash before it (Markdown's escape).
bool unescaped(const std::string& md, const std::string& needle) {
  for (auto i = md.find(needle); i != std::string::npos; i = md.find(needle, i + 1))
    if (i == 0 || md[i - 1] != '\\') return true;
  return false;
}

TEST(RunFormat, RunJsonTextIsDataInTheMarkdownItReaches) {
  const fs::path root = scratch("escaping");
  std::string args;
  const json hostile = {{"solver", {{"name", "<script>alert(1)</script>"}, {"version", "*1*"}}},
                        {"series", "x](javascript:alert(1))"},
                        {"notes", "<img src=x onerror=alert(1)>"}};
  for (double dx : {0.04, 0.02, 0.01}) {
    const fs::path f = root / ("d" + std::to_string(dx));
    write_offset_run(f, dx, 0.02 + dx, 0.02, hostile);
    args += f.string() + " ";
  }
  const ToolResult t = validate(args + "--out " + (root / "out").string() + " --grid-study", root / "err.txt");
  ASSERT_EQ(t.status, 0) << t.err;
  for (const char* file : {"claims.md", "grid_study.md"}) {
    const std::string md = read_text(root / "out" / file);
    // Markup only where the character is not backslash-escaped: "\<script>" is text, "\](" opens no link.
    EXPECT_FALSE(unescaped(md, "<script>")) << file;
    EXPECT_FALSE(unescaped(md, "](javascript:")) << file;
    // The text is there, escaped, not dropped.
    EXPECT_NE(md.find("javascript:alert(1)"), std::string::npos) << file;
  }
}

TEST(RunFormat, TheSolversRunJsonStatesWhatItsManifestDoes) {
  const json manifest = {
      {"solver", {{"name", "wcbsmpm"}, {"version", "0.2.0"}}},
      {"case_file", "cases/dambreak.toml"},
      {"case",
       {{"dim", 2},
        {"domain", {{"size", {1.61, 0.6}}, {"cell", 0.02}}},
        {"basis", {{"order", 3}}},
        {"block", {{{"ppc", 2}}}},
        {"gate", {{"speed", 2.0}}},
        {"reference", {{"h0", 0.3}}},
        {"gauge", {{{"name", "H1"}, {"x", 0.3}}}}}},
      {"grid", {{"spacing_m", {0.0201, 0.02}}}},
      {"wall_time_s", 12.5},
      {"n_steps", 140000},
      {"n_particles", 1800},
      {"threads", 1}};
  const json d = wcbsmpm::run_description(manifest);
  const v::RunDescription r = v::parse_run_description(d, "run.json");
  EXPECT_EQ(r.series, "wcbsmpm-q3");
  EXPECT_EQ(r.bspline_order, 3);
  EXPECT_EQ(r.release, "gate");
  EXPECT_DOUBLE_EQ(r.gate_speed_m_per_s, 2.0);
  EXPECT_DOUBLE_EQ(r.resolution_m, 0.02);
  EXPECT_DOUBLE_EQ(r.wall_standoff_m, 0.5 * 0.0201 / 2);
  EXPECT_EQ(r.n_steps, 140000);
  // Not the Lobovský tank (a hydrostatic box): no run.json, the format knows no such case.
  json box = manifest;
  box["case"]["domain"]["size"] = {0.5, 1.0};
  EXPECT_TRUE(wcbsmpm::run_description(box).is_null());
}

// ---- the bad-input list: bad_inputs/run_format/expected.txt ------------------------------------------------------

struct BadFolder {
  std::string folder, file, message;
};

std::vector<BadFolder> bad_folders() {
  std::vector<BadFolder> list;
  std::ifstream in(std::string(WCBSMPM_BAD_INPUTS_DIR) + "/run_format/expected.txt");
  std::string line;
  auto trim = [](std::string s) {
    s.erase(0, s.find_first_not_of(' '));
    s.erase(s.find_last_not_of(' ') + 1);
    return s;
  };
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto a = line.find('|'), b = line.find('|', a + 1);
    list.push_back({trim(line.substr(0, a)), trim(line.substr(a + 1, b - a - 1)), trim(line.substr(b + 1))});
  }
  return list;
}

class RunFormatBadInput : public ::testing::TestWithParam<BadFolder> {};

TEST_P(RunFormatBadInput, FailsWithOneLineNamingTheFileAndTheProblemAndWritesNothing) {
  const BadFolder& bad = GetParam();
  const fs::path root = scratch("bad_" + bad.folder);
  const fs::path source = fs::path(WCBSMPM_BAD_INPUTS_DIR) / "run_format" / bad.folder;
  ASSERT_TRUE(fs::is_directory(source)) << source;
  const fs::path out = root / "out";
  const ToolResult t = validate(source.string() + " --out " + out.string(), root / "err.txt");
  EXPECT_EQ(t.status, 1);
  ASSERT_FALSE(t.err.empty());
  EXPECT_EQ(std::count(t.err.begin(), t.err.end(), '\n'), 1) << t.err;
  EXPECT_EQ(t.err.rfind("error: ", 0), 0u) << t.err;
  if (!bad.file.empty()) {
    EXPECT_NE(t.err.find((source / bad.file).string()), std::string::npos) << t.err;
  }
  EXPECT_NE(t.err.find(bad.message), std::string::npos) << t.err;
  EXPECT_FALSE(fs::exists(out)) << "output written on bad input";
}

INSTANTIATE_TEST_SUITE_P(Corpus, RunFormatBadInput, ::testing::ValuesIn(bad_folders()),
                         [](const ::testing::TestParamInfo<BadFolder>& param) { return param.param.folder; });

TEST(RunFormatBadInputList, CoversEveryFolderOfTheCorpus) {
  std::set<std::string> listed, present;
  for (const auto& b : bad_folders()) listed.insert(b.folder);
  for (const auto& e : fs::directory_iterator(fs::path(WCBSMPM_BAD_INPUTS_DIR) / "run_format"))
    if (e.is_directory()) present.insert(e.path().filename().string());
  EXPECT_EQ(listed, present);
  EXPECT_GE(listed.size(), 20u);
}

}  // namespace
