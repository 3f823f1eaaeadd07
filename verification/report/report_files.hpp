// Paths and JSON reading shared by the report tests (the quick report written by the report_quick fixture).
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace wcbsmpm::verification::report_test {

/// The folder the fixture report.generate_quick writes (reports/generate_report.sh --quick --out …).
inline std::filesystem::path report_dir() { return WCBSMPM_REPORT_DIR; }

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error(p.string() + ": cannot open");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline nlohmann::json read_json(const std::filesystem::path& p) { return nlohmann::json::parse(read_text(p)); }

}  // namespace wcbsmpm::verification::report_test
