// ConvergenceStudy: least-squares observed order and the CSV table of a refinement study.
#include "convergence_study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace wcbsmpm::verification {

void ConvergenceStudy::add(double h, double error) {
  if (!(h > 0.0) || !std::isfinite(h))
    throw std::invalid_argument(fmt::format("{}: mesh size {} is not > 0", name_, h));
  if (!(error >= 0.0) || !std::isfinite(error))
    throw std::invalid_argument(fmt::format("{}: error {} at h = {} is not a finite number >= 0", name_, error, h));
  // Coarsest first: insert before the first level with a smaller h.
  const auto at = std::find_if(h_.begin(), h_.end(), [h](double other) { return other <= h; });
  if (at != h_.end() && *at == h) throw std::invalid_argument(fmt::format("{}: level h = {} added twice", name_, h));
  const auto i = at - h_.begin();
  h_.insert(at, h);
  errors_.insert(errors_.begin() + i, error);
}

double ConvergenceStudy::pairwise_order(std::size_t i) const {
  if (i == 0 || i >= h_.size()) throw std::out_of_range(fmt::format("{}: no level pair ending at {}", name_, i));
  return std::log(errors_[i - 1] / errors_[i]) / std::log(h_[i - 1] / h_[i]);
}

std::pair<double, double> ConvergenceStudy::fit(std::size_t n_finest) const {
  const std::size_t n = n_finest == 0 ? h_.size() : n_finest;
  if (n < 2 || n > h_.size())
    throw std::invalid_argument(fmt::format("{}: cannot fit an order over {} of {} levels", name_, n, h_.size()));
  const std::size_t first = h_.size() - n;
  double sx = 0.0, sy = 0.0;
  for (std::size_t i = first; i < h_.size(); ++i) {
    if (!(errors_[i] > 0.0))
      throw std::invalid_argument(fmt::format("{}: error 0 at h = {} has no logarithm", name_, h_[i]));
    sx += std::log(h_[i]);
    sy += std::log(errors_[i]);
  }
  const double mx = sx / static_cast<double>(n), my = sy / static_cast<double>(n);
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = first; i < h_.size(); ++i) {
    const double dx = std::log(h_[i]) - mx;
    sxx += dx * dx;
    sxy += dx * (std::log(errors_[i]) - my);
  }
  const double slope = sxy / sxx;
  return {slope, my - slope * mx};
}

double ConvergenceStudy::order(std::size_t n_finest) const { return fit(n_finest).first; }

double ConvergenceStudy::constant(std::size_t n_finest) const { return std::exp(fit(n_finest).second); }

void ConvergenceStudy::write_csv(const std::filesystem::path& path, const std::vector<std::string>& comments,
                                 std::size_t n_finest) const {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  out << "# convergence study: " << name_ << "\n";
  for (const auto& c : comments) out << "# " << c << "\n";
  const std::size_t n = n_finest == 0 ? h_.size() : n_finest;
  if (h_.size() >= 2 && n >= 2 && n <= h_.size()) {
    bool positive = true;
    for (std::size_t i = h_.size() - n; i < h_.size(); ++i) positive = positive && errors_[i] > 0.0;
    if (positive) out << fmt::format("# least-squares order over the finest {} levels: {:.4f}\n", n, order(n));
  }
  out << "h,error,pairwise_order\n";
  for (std::size_t i = 0; i < h_.size(); ++i) {
    const double p = (i == 0 || errors_[i] == 0.0 || errors_[i - 1] == 0.0) ? std::numeric_limits<double>::quiet_NaN()
                                                                            : pairwise_order(i);
    out << fmt::format("{:.17g},{:.17g},{:.6g}\n", h_[i], errors_[i], p);
  }
  if (!out) throw std::runtime_error("error writing " + path.string());
}

ConvergenceStudy ConvergenceStudy::read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open convergence table " + path.string());
  ConvergenceStudy study(path.stem().string());
  std::string line;
  bool header = false;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      if (line.rfind("h,error", 0) != 0) throw std::runtime_error(path.string() + ": header is not h,error,...");
      header = true;
      continue;
    }
    std::istringstream row(line);
    std::string h, e;
    std::getline(row, h, ',');
    std::getline(row, e, ',');
    try {
      study.add(std::stod(h), std::stod(e));
    } catch (const std::exception& ex) {
      throw std::runtime_error(fmt::format("{}:{}: {}", path.string(), line_number, ex.what()));
    }
  }
  if (!header || study.n_levels() == 0) throw std::runtime_error(path.string() + ": no levels");
  return study;
}

std::string ConvergenceStudy::markdown() const {
  std::string s = "| h | error | order |\n|---|---|---|\n";
  for (std::size_t i = 0; i < h_.size(); ++i)
    s += fmt::format("| {:.6g} | {:.3e} | {} |\n", h_[i], errors_[i],
                     i == 0 || errors_[i] == 0.0 ? std::string("–") : fmt::format("{:.2f}", pairwise_order(i)));
  return s;
}

}  // namespace wcbsmpm::verification
