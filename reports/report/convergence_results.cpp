// Implementation of convergence_results.hpp (tables read with the suite's own ConvergenceStudy).
#include "report/convergence_results.hpp"

#include "convergence_study.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>

namespace wcbsmpm::report {

namespace fs = std::filesystem;

ConvergenceResults load_convergence(const fs::path& folder) {
  ConvergenceResults r;
  r.folder = folder;
  r.literature_claims = nullptr;
  r.main_job = nullptr;
  if (folder.empty() || !fs::is_directory(folder)) return r;
  for (const auto& study : fs::directory_iterator(folder)) {
    if (!study.is_directory()) continue;
    for (const auto& file : fs::directory_iterator(study.path())) {
      if (file.path().extension() != ".csv" || file.path().stem() == "levels") continue;
      std::optional<verification::ConvergenceStudy> study_table;
      try {
        study_table = verification::ConvergenceStudy::read_csv(file.path());
      } catch (const std::exception& e) {
        r.unreadable.push_back(e.what());
        continue;
      }
      const auto& s = *study_table;
      ConvergenceTable t;
      t.study = study.path().filename().string();
      t.quantity = file.path().stem().string();
      std::ifstream in(file.path());
      for (std::string line; std::getline(in, line) && !line.empty() && line[0] == '#';)
        t.comments.push_back(line.substr(line.find_first_not_of("# ") == std::string::npos ? line.size()
                                                                                          : line.find_first_not_of("# ")));
      t.h = s.h();
      t.error = s.errors();
      t.pairwise_order.push_back(std::numeric_limits<double>::quiet_NaN());
      for (std::size_t i = 1; i < t.h.size(); ++i)
        t.pairwise_order.push_back(t.error[i] > 0 && t.error[i - 1] > 0 ? s.pairwise_order(i)
                                                                          : std::numeric_limits<double>::quiet_NaN());
      t.n_fit = std::min(convergence_fit_levels, t.h.size());
      const bool positive = std::all_of(t.error.end() - static_cast<std::ptrdiff_t>(t.n_fit), t.error.end(),
                                        [](double e) { return e > 0; });
      t.order = t.n_fit >= 2 && positive ? s.order(t.n_fit) : std::numeric_limits<double>::quiet_NaN();
      r.tables.push_back(std::move(t));
    }
  }
  std::sort(r.tables.begin(), r.tables.end(), [](const ConvergenceTable& a, const ConvergenceTable& b) {
    return a.study != b.study ? a.study < b.study : a.quantity < b.quantity;
  });
  r.measured = !r.tables.empty();
  auto read = [&](const fs::path& file, nlohmann::json& into) {
    if (!fs::exists(file)) return;
    std::ifstream in(file);
    try {
      into = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      r.unreadable.push_back(file.string() + ": " + e.what());
    }
  };
  read(folder / "claims_literature.json", r.literature_claims);
  read(folder / "main_job.json", r.main_job);
  return r;
}

nlohmann::json to_json(const ConvergenceResults& r) {
  using nlohmann::json;
  auto nan_null = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  json tables = json::array();
  for (const auto& t : r.tables) {
    json pairwise = json::array();
    for (const double p : t.pairwise_order) pairwise.push_back(nan_null(p));
    tables.push_back({{"study", t.study},
                      {"quantity", t.quantity},
                      {"comments", t.comments},
                      {"h", t.h},
                      {"error", t.error},
                      {"pairwise_order", pairwise},
                      {"order", nan_null(t.order)},
                      {"fit_levels", t.n_fit}});
  }
  return {{"folder", r.folder.string()},
          {"status", r.measured ? "measured" : "not yet measured (run ctest -L convergence)"},
          {"tables", tables},
          {"literature_claims", r.literature_claims},
          {"main_job", r.main_job},
          {"unreadable", r.unreadable}};
}

bool is_reduced(const nlohmann::json& convergence) {
  const auto& m = convergence.contains("main_job") ? convergence["main_job"] : nlohmann::json();
  return m.is_object() && m.value("study", "") == "reduced";
}

}  // namespace wcbsmpm::report
