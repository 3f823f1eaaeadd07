// The paper's claims C1–C7 (SPEC §4): each read as comparisons of a difference with its uncertainty
// (validation/verdict.hpp, k = 2), judged at every Δ of the paper's set-up, the verdict given at the paper's
// Δ = 0.02 m and at the finest Δ run.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "validation/dambreak_metrics.hpp"
#include "validation/grid_study.hpp"
#include "validation/run_folder.hpp"
#include "validation/verdict.hpp"

namespace wcbsmpm::validation {

/// One comparison of a claim: what is compared (with its order and Δ in `quantity`), the comparison itself and
/// the parts of its uncertainty (NaN: not available; u_num NaN makes the comparison INCONCLUSIVE).
struct ClaimComparison {
  std::string quantity;  ///< e.g. "front L* RMS, q = 2"
  Comparison comparison;
  double u_num = 0.0, u_input = 0.0, u_data = 0.0;
  std::string note;  ///< where an uncertainty is missing or why a part is left out
};

/// One check of a claim on one run or one resolution: its comparisons, combined.
struct ClaimCheck {
  std::string scope;  ///< e.g. "q = 2, Δ = 0.02 m" or "Δ = 0.02 m"
  int order = 0;      ///< 0 when the check spans the orders or the series states none
  std::string series; ///< the refinement series of a check on one run; "" when it spans the orders
  double cell_m = 0.0;
  Verdict verdict = Verdict::inconclusive;
  bool counts = true;  ///< enters the claim's verdict at its Δ (false: reported only)
  std::string detail;  ///< one line with the numbers
  std::vector<ClaimComparison> comparisons;
};

/// A claim's verdict at one Δ: its counted checks there combined, and the comparison that decides it (the first
/// that fails; else the first that cannot tell; else the passing one nearest its edge in units of k u).
struct GridVerdict {
  double cell_m = 0.0;
  Verdict verdict = Verdict::inconclusive;
  std::optional<ClaimComparison> deciding;
  std::vector<ClaimComparison> comparisons;
};

struct Claim {
  std::string id;                           ///< "C1" … "C7"
  std::string statement;                    ///< the paper's claim (SPEC §4)
  std::string reading;                      ///< how it is judged here, in one sentence a reviewer can check
  Verdict verdict = Verdict::inconclusive;  ///< at the paper's Δ (paper_cell_m); without runs there, INCONCLUSIVE
  std::string summary;                      ///< one line
  std::optional<GridVerdict> at_paper_grid, at_finest_grid;
  std::vector<ClaimCheck> checks;
};

/// The paper's Δ (m): the claims' verdicts are given at it and at the finest Δ.
inline constexpr double paper_cell_m = 0.02;
/// The paper's Fig. 6 instants (s), T* = 1.83, 2.34, 2.63 (C7).
inline constexpr double velocity_snapshot_times_s[] = {0.32, 0.41, 0.46};

/// C7 at one instant, from the relative RMS velocity differences d12 = |q1 − q2| and d23 = |q2 − q3|: PASS if
/// d23 < d12, FAIL if d23 > d12, INCONCLUSIVE when |d12 − d23| ≤ resolution · max(d12, d23) (the runs' own
/// scatter at that instant, tolerance::velocity_order_resolution) or either is not a number.
Verdict velocity_order_verdict(double d12, double d23, double resolution);

/// What the claims are judged with beside the runs: the grid study (u_num of each SRQ per order and Δ, D and u_D
/// of each SRQ) and u_input per SRQ (the sensitivity runs). Without a study, u_num is unknown and every comparison
/// with the experiment cannot tell.
struct ClaimUncertainties {
  const DambreakGridStudy* study = nullptr;
  std::map<std::string, double> u_input;
};

/// Evaluates the claims on one solver's runs in their refinement series (RunSettings::in_series, status
/// "completed"; wcbsmpm's sensitivity variants are ignored here): C1–C7 when the runs state a B-spline order, else
/// C1 and C2 only (the order claims C3–C7 need one). runs[i] and metrics[i] describe the same run. \throws
/// std::runtime_error if two such runs have the same series and Δ, or the same order and Δ.
std::vector<Claim> evaluate_claims(const std::vector<RunData>& runs, const std::vector<RunMetrics>& metrics,
                                   const ClaimUncertainties& uncertainties = {});

nlohmann::json to_json(const ClaimComparison& c);
nlohmann::json to_json(const Claim& c);
nlohmann::json to_json(const std::vector<Claim>& claims);

}  // namespace wcbsmpm::validation
