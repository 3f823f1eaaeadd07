// PressureRecorder: a run's wall pressure sensors, read after every step and written to pressure.csv (issue 18).
#pragma once

#include "wcbsmpm/checkpoint.hpp"
#include "wcbsmpm/output.hpp"
#include "wcbsmpm/wall_pressure.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace wcbsmpm {

/// Reads every sensor after every step (a step's reaction is all there is of it: the next step clears the
/// grid). probes.csv takes the latest reading at its own rows; pressure.csv, when interval > 0, has a row every
/// `interval` seconds with the reading of that step (P_<name>) and its mean over the steps since the previous row
/// (Pmean_<name>: the sensor averaging over the sampling period, where an instantaneous sample of a weakly
/// compressible reaction can alias the acoustic ringing of the step-to-step solution).
template <int Dim>
class PressureRecorder {
 public:
  /// names: the sensors' names, in the order of probes; time_scale: √(g/h0) for T*. With interval > 0,
  /// pressure.csv(.part) is opened in directory: new, or continued from `restart` (a checkpoint's progress).
  PressureRecorder(std::vector<WallPressureProbe<Dim>> probes, const std::vector<std::string>& names, double interval,
                   double time_scale, const std::filesystem::path& directory, const std::vector<std::string>& comments,
                   const RunProgress* restart)
      : probes_(std::move(probes)), interval_(interval), time_scale_(time_scale),
        latest_(probes_.size(), 0.0), sum_(probes_.size(), 0.0) {
    if (restart) {
      latest_ = restart->pressure_latest.size() == probes_.size() ? restart->pressure_latest : latest_;
      sum_ = restart->pressure_sums.size() == probes_.size() ? restart->pressure_sums : sum_;
      steps_in_sum_ = restart->pressure_steps_in_sum;
      next_row_ = restart->pressure_next_row;
    }
    if (interval_ <= 0.0 || probes_.empty()) return;
    std::vector<std::string> columns = {"t", "T_star"};
    for (const auto& name : names) columns.push_back("P_" + name);
    for (const auto& name : names) columns.push_back("Pmean_" + name);
    file_ = restart ? std::make_unique<ProbeFile>(directory, restart->pressure_rows, columns.size(), "pressure")
                    : std::make_unique<ProbeFile>(directory, comments, columns, "pressure");
  }

  /// After a step of length dt that reached time t: read every sensor; write a pressure.csv row when one is due
  /// (t within half a step of the next multiple of the interval).
  void after_step(const Grid<Dim>& grid, const Vec<Dim>& gravity, double dt, double mass_threshold, double t) {
    for (std::size_t i = 0; i < probes_.size(); ++i) {
      latest_[i] = probes_[i].read(grid, gravity, mass_threshold);
      sum_[i] += latest_[i];
    }
    ++steps_in_sum_;
    if (!file_ || t < static_cast<double>(next_row_) * interval_ - 0.5 * dt) return;
    std::vector<double> row = {t, t * time_scale_};
    row.insert(row.end(), latest_.begin(), latest_.end());
    for (const double s : sum_) row.push_back(s / static_cast<double>(steps_in_sum_));
    file_->row(row);
    std::fill(sum_.begin(), sum_.end(), 0.0);
    steps_in_sum_ = 0;
    while (t >= static_cast<double>(next_row_) * interval_ - 0.5 * dt) ++next_row_;
  }

  /// The readings (Pa) of the last step, in the order of the probes; 0 before the first step.
  const std::vector<double>& latest() const { return latest_; }

  /// What a checkpoint needs to continue bit for bit.
  void save(RunProgress& progress) const {
    progress.pressure_rows = file_ ? file_->content() : std::string();
    progress.pressure_latest = latest_;
    progress.pressure_sums = sum_;
    progress.pressure_steps_in_sum = steps_in_sum_;
    progress.pressure_next_row = next_row_;
  }
  void complete() {
    if (file_) file_->complete();
  }
  void abandon() {
    if (file_) file_->abandon();
  }

 private:
  std::vector<WallPressureProbe<Dim>> probes_;
  double interval_;
  double time_scale_;
  std::vector<double> latest_;
  std::vector<double> sum_;
  std::int64_t steps_in_sum_ = 0;
  std::int64_t next_row_ = 1;  // the next row is at next_row_·interval (none at t = 0: no step, no reaction)
  std::unique_ptr<ProbeFile> file_;
};

}  // namespace wcbsmpm
