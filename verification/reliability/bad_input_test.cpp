// Every malformed input of verification/bad_inputs/ gets exit status 1, one line naming the problem, and no output.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct BadInput {
  std::string file, args, expected;
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(' '), e = s.find_last_not_of(' ');
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::vector<BadInput> corpus() {
  std::ifstream in(std::string(WCBSMPM_BAD_INPUTS_DIR) + "/expected.txt");
  std::vector<BadInput> inputs;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto a = line.find('|'), b = line.find('|', a + 1);
    inputs.push_back({trim(line.substr(0, a)), trim(line.substr(a + 1, b - a - 1)), trim(line.substr(b + 1))});
  }
  return inputs;
}

std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void PrintTo(const BadInput& input, std::ostream* os) { *os << input.file << " " << input.args; }

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, FailsWithOneLineNamingTheProblemAndWritesNothing) {
  const BadInput& input = GetParam();
  // One folder per input and arguments: ctest runs these in parallel.
  std::string folder = input.file + "_" + input.args;
  for (char& c : folder)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.') c = '_';
  const fs::path work = fs::path(WCBSMPM_RUNS_DIR) / "bad_inputs" / folder;
  fs::remove_all(work);
  fs::create_directories(work);
  const fs::path out = work / "out", err = work / "stderr.txt";
  const std::string case_path = std::string(WCBSMPM_BAD_INPUTS_DIR) + "/" + input.file;
  const std::string command = std::string("'") + WCBSMPM_CLI + "' run '" + case_path + "' --out '" + out.string() +
                              "' --quiet " + input.args + " > /dev/null 2> '" + err.string() + "'";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status)) << "killed by a signal: " << command;
  EXPECT_EQ(WEXITSTATUS(status), 1) << command;
  const std::string message = read(err);
  ASSERT_FALSE(message.empty());
  EXPECT_EQ(message.find('\n'), message.size() - 1) << "not one line: " << message;
  EXPECT_EQ(message.rfind("error: ", 0), 0u) << message;
  EXPECT_NE(message.find(input.expected), std::string::npos) << "expected '" << input.expected << "' in: " << message;
  // A bad case file is named in the message; a bad command line names the option instead.
  if (input.args.empty()) {
    EXPECT_NE(message.find(input.file), std::string::npos) << message;
  }
  EXPECT_FALSE(fs::exists(out)) << "output folder created for a bad input";
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInputTest, ::testing::ValuesIn(corpus()),
                         [](const ::testing::TestParamInfo<BadInput>& param) {
                           std::string name = param.param.file.substr(0, param.param.file.find('.')) + "_" +
                                              std::to_string(param.index);
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(BadInputCorpus, HoldsAtLeastFortyInputs) { EXPECT_GE(corpus().size(), 40u); }

TEST(CaseKeyReference, DocsMatchTheSolversOwnList) {
  const fs::path out = fs::path(WCBSMPM_RUNS_DIR) / "keys.md";
  fs::create_directories(out.parent_path());
  ASSERT_EQ(std::system((std::string("'") + WCBSMPM_CLI + "' keys --markdown > '" + out.string() + "'").c_str()), 0);
  const std::string docs = read(std::string(WCBSMPM_DOCS_DIR) + "/case_keys.md");
  EXPECT_NE(docs.find(read(out)), std::string::npos)
      << "docs/case_keys.md is stale: regenerate its table with 'wcbsmpm keys --markdown'";
}

}  // namespace
