// libFuzzer target: any byte string as a case file (and, after a line "---", as --set overrides)
// must either load or be refused with a CaseError — never crash, hang, leak or throw anything else.
#include "wcbsmpm/case_config.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::string text = input;
  std::vector<std::string> overrides;
  if (const auto cut = input.find("\n---\n"); cut != std::string::npos) {
    text = input.substr(0, cut);
    std::size_t start = cut + 5;
    while (start < input.size()) {
      const auto end = input.find('\n', start);
      overrides.push_back(input.substr(start, end == std::string::npos ? std::string::npos : end - start));
      if (end == std::string::npos) break;
      start = end + 1;
    }
  }
  try {
    const wcbsmpm::CaseConfig config = wcbsmpm::parse_case(text, "fuzz.toml", overrides);
    // A loaded case must be runnable in size: the loader's own bounds.
    if (config.n_cells().empty()) __builtin_trap();
  } catch (const wcbsmpm::CaseError&) {
    // refused with a message: the expected outcome for bad input
  }
  return 0;
}
