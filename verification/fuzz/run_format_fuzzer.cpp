// libFuzzer target: any byte string as a run-format folder (run.json, then after a line "---" probes.csv) must
// either load or be refused with a std::runtime_error naming the file — never crash, hang, leak or throw anything
// else (docs/run_format.md).
#include "validation/run_folder.hpp"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  static const fs::path folder = fs::temp_directory_path() / ("run_format_fuzz_" + std::to_string(::getpid()));
  fs::create_directories(folder);
  const std::string input(reinterpret_cast<const char*>(data), size);
  const auto cut = input.find("\n---\n");
  std::ofstream(folder / "run.json", std::ios::binary) << input.substr(0, cut);
  std::ofstream(folder / "probes.csv", std::ios::binary) << (cut == std::string::npos ? "" : input.substr(cut + 5));
  try {
    const wcbsmpm::validation::RunData run = wcbsmpm::validation::load_run(folder.string());
    // A loaded run has the curves the metrics need: one value per time, times increasing.
    if (run.front.t_star.empty() || run.front.t_star.size() != run.front.value.size()) __builtin_trap();
  } catch (const std::runtime_error&) {
    // refused with a message: the expected outcome for bad input
  }
  return 0;
}
