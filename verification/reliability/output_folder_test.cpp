// A new run into a folder that holds an earlier run's outputs: nothing of the earlier run is left to mix with it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>

namespace {

namespace fs = std::filesystem;

int run(const fs::path& out, const std::string& vtu_dt) {
  const std::string command = std::string("'") + WCBSMPM_CLI + "' run '" + WCBSMPM_CASES_DIR +
                              "/dambreak_lobovsky_h300.toml' --out '" + out.string() +
                              "' --quiet --set domain.cell=0.04 --set time.end=0.1 --set output.vtu_dt=" + vtu_dt +
                              " --set output.snapshot_csv=true --set 'output.snapshot_times=[]'";
  return std::system(command.c_str());
}

std::set<std::string> files_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

// The snapshot files particles.pvd lists.
std::set<std::string> listed_snapshots(const fs::path& pvd) {
  std::ifstream in(pvd);
  const std::string text(std::istreambuf_iterator<char>(in), {});
  const std::regex file_attribute(R"(file="snapshots/([^"]+)\")");
  std::set<std::string> names;
  for (std::sregex_iterator m(text.begin(), text.end(), file_attribute), end; m != end; ++m) names.insert((*m)[1]);
  return names;
}

TEST(OutputFolder, ANewRunRemovesTheEarlierRunsSnapshotsAndKeepsOtherFiles) {
  const fs::path out = fs::path(WCBSMPM_RUNS_DIR) / "output_folder_rerun";
  fs::remove_all(out);
  ASSERT_EQ(run(out, "0.025"), 0);  // snapshots at t = 0, 0.025, …, 0.1
  const auto first = listed_snapshots(out / "particles.pvd");
  ASSERT_EQ(first.size(), 5u);
  std::ofstream(out / "snapshots" / "notes.txt") << "a user's file\n";

  ASSERT_EQ(run(out, "0.05"), 0);  // t = 0, 0.05, 0.1: two of the first run's times are gone
  const auto listed = listed_snapshots(out / "particles.pvd");
  EXPECT_EQ(listed.size(), 3u);
  std::set<std::string> expected = {"notes.txt"};
  for (const auto& vtu : listed) {  // each snapshot as .vtu and as .csv (output.snapshot_csv)
    expected.insert(vtu);
    expected.insert(fs::path(vtu).replace_extension(".csv").string());
  }
  EXPECT_EQ(files_in(out / "snapshots"), expected);
}

}  // namespace
