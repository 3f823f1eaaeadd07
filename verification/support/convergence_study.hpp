// ConvergenceStudy: (h, error) pairs over refinements, least-squares observed order, CSV table (after MFEM's).
#pragma once


#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace wcbsmpm::verification {

/// The errors of one quantity over a sequence of refinements, kept sorted
/// from the coarsest (largest h) to the finest level.
class ConvergenceStudy {
 public:
  explicit ConvergenceStudy(std::string name = {}) : name_(std::move(name)) {}

  /// Add one level: h is the mesh size (m, or any length), error ≥ 0 (any
  /// unit, the same for every level). Throws std::invalid_argument if h ≤ 0,
  /// the error is negative or not finite, or h repeats a level's.
  void add(double h, double error);

  const std::string& name() const { return name_; }
  std::size_t n_levels() const { return h_.size(); }
  /// Mesh sizes, coarsest first.
  const std::vector<double>& h() const { return h_; }
  /// Errors in the order of h().
  const std::vector<double>& errors() const { return errors_; }

  /// Observed order between levels i−1 and i (i ≥ 1):
  /// log(e_{i−1}/e_i) / log(h_{i−1}/h_i).
  double pairwise_order(std::size_t i) const;

  /// Observed order p of e ≈ C h^p: the least-squares slope of log e against
  /// log h over the n_finest finest levels (0: all levels). Throws
  /// std::invalid_argument if fewer than 2 levels are used or an error in
  /// them is 0.
  double order(std::size_t n_finest = 0) const;

  /// The fitted constant C of e ≈ C h^p over the same levels.
  double constant(std::size_t n_finest = 0) const;

  /// Write the table: '#' lines (the study's name, the given comments, the
  /// least-squares order over n_finest levels), then the header
  /// h,error,pairwise_order and one row per level (pairwise_order is nan on
  /// the coarsest row). Creates the parent directory.
  void write_csv(const std::filesystem::path& path, const std::vector<std::string>& comments = {},
                 std::size_t n_finest = 0) const;

  /// Read a table written by write_csv (the study is named after the file
  /// stem). Throws std::runtime_error naming the file on a bad table.
  static ConvergenceStudy read_csv(const std::filesystem::path& path);

  /// The table as Markdown rows "| h | error | order |" (for messages and READMEs).
  std::string markdown() const;

 private:
  // Slope and intercept of the least-squares line through (log h, log e).
  std::pair<double, double> fit(std::size_t n_finest) const;

  std::string name_;
  std::vector<double> h_;
  std::vector<double> errors_;
};

}  // namespace wcbsmpm::verification
