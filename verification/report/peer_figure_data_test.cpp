// The peer solver's S2 series for the pressure figure (impact_pressure_figure_data): the same filter as the suite's
// own runs, from probes.csv's P_S2, and a file name and gnuplot word made only of safe characters whatever run.json's
// series says.
#include "report/impact_pressure_section.hpp"
#include "report/report_inputs.hpp"
#include "validation/impact_pressure.hpp"
#include "validation/run_folder.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
namespace r = wcbsmpm::report;
namespace v = wcbsmpm::validation;
using nlohmann::json;

TEST(PeerFigureData, ThePeersS2IsFilteredAsTheSuitesAndItsNameIsMadeSafe) {
  const fs::path folder = fs::path(WCBSMPM_RUNS_DIR) / "peer_figure_data" / "run";
  fs::remove_all(folder.parent_path());
  fs::create_directories(folder);
  {
    std::ofstream p(folder / "probes.csv");
    p.precision(17);
    p << "T_star,L_star,P_S1,P_S2,P_S3,P_S4\n";
    // A square pulse at S2 of 100 samples (T* step 0.01): the filter spreads it, the raw reading keeps it.
    for (int i = 0; i < 800; ++i) {
      const double t = 0.01 * i, s2 = (i >= 300 && i < 400) ? 5886.0 : 0.0;
      p << t << ',' << 2.0 + 0.3 * t << ",0," << s2 << ",0,0\n";
    }
  }
  const json d = {{"format", "dambreak-run/1"}, {"solver", "hostile"},  {"case", "lobovsky2014_h300"},
                  {"dimension", 2},             {"resolution_m", 0.02}, {"series", "../x'y](z"}};
  std::ofstream(folder / "run.json") << d.dump();

  r::ReportInputs in;
  in.validation_metrics = {{"peer_runs", json::array({{{"folder", folder.string()}, {"settings", {{"cell_m", 0.02}}}}})}};
  const json section = {{"status", "measured"}, {"figure", {{"cell_m", 0.02}, {"runs", json::array()}}}, {"runs", json::object()}};
  const auto files = r::impact_pressure_figure_data(in, section);

  const std::string expected = "figures/data/pressure_s2_peer_.._x_y__z_d0.02.csv";
  const auto it = std::find_if(files.begin(), files.end(), [&](const auto& f) { return f.first == expected; });
  ASSERT_NE(it, files.end()) << "no " << expected;
  const auto list = std::find_if(files.begin(), files.end(),
                                 [](const auto& f) { return f.first == "figures/data/pressure_s2_peer_files.csv"; });
  ASSERT_NE(list, files.end());
  EXPECT_EQ(list->second, "name,cell_m,file\n.._x_y__z,0.02," + expected + "\n");

  // The same series through the suite's own definitions (validation/impact_pressure.hpp).
  const v::RunData run = v::load_run(folder.string());
  const v::SensorSeries s = v::filtered_sensor_series(v::pressure_record(run), "S2", 0.02, 0.3, 9.81, 1000.0);
  ASSERT_FALSE(s.t_star.empty());
  std::istringstream csv(it->second);
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "T_star,P_star_raw,P_star_filtered,window_samples");
  std::size_t i = 0;
  double largest_raw = 0.0;
  while (std::getline(csv, line)) {
    double t = 0, raw = 0, filtered = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf", &t, &raw, &filtered), 3);
    ASSERT_LT(i, s.t_star.size());
    EXPECT_EQ(filtered, s.p_star_filtered[i]);
    largest_raw = std::max(largest_raw, raw);
    ++i;
  }
  EXPECT_EQ(i, s.t_star.size());
  // 5886 Pa = 2 ρ g h0: P* 2 in the raw reading.
  EXPECT_NEAR(largest_raw, 5886.0 / (1000.0 * 9.81 * 0.3), 1e-12);
}

}  // namespace
