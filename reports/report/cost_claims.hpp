// Claims C5 and C6 (cost per step against order and cell count, SPEC §4) judged on `wcbsmpm bench`'s bench.csv.
#pragma once

#include "report/report_inputs.hpp"

#include <nlohmann/json.hpp>

#include <map>
#include <vector>

namespace wcbsmpm::report {

namespace cost_tolerance {
/// C5 "about 1.5× per order": every measured ratio ms(q+1)/ms(q) at one Δ lies in this band, with its timing
/// scatter (the interval of the two rows' window intervals; within the scatter of an edge: INCONCLUSIVE). It spans
/// the ratios of the paper's own Table 1 (1.27 to 1.72 over its nine entries), i.e. what the paper itself
/// calls "about 1.5×", widened to round numbers.
inline constexpr double order_ratio_low = 1.25;
inline constexpr double order_ratio_high = 1.80;
/// C6 "roughly linear": the least-squares slope of log(ms/step) against log(number of cells) is within
/// this of 1. The paper's own Table 1 gives 0.97–1.04; 0.2 is about the effect of a cache step (the
/// grid and particle arrays at Δ = 0.01 m outgrow L2) that still reads as "roughly linear".
inline constexpr double cell_slope_band = 0.2;
/// C6 "at the same rate for every order": the slopes of the orders differ by at most this (paper: 0.06).
inline constexpr double cell_slope_spread = 0.15;
/// The paper's Table 1 is serial: only single-thread rows are judged.
inline constexpr int judged_threads = 1;
/// The paper's Table 1 is 3D one cell thick: 3D rows are judged, 2D rows reported.
inline constexpr int judged_dim = 3;
}  // namespace cost_tolerance

/// The thread speed-up reported with C5 (not judged: the paper's numbers are serial): 2 threads against 1
/// at Δ = 0.01 m, the finest cell of Table 1, when bench.csv has such rows (`wcbsmpm bench --threads 1,2`).
inline constexpr int reported_speedup_threads = 2;
inline constexpr double reported_speedup_cell_m = 0.01;

/// Per order, ms(1 thread) / ms(threads) of the rows at (dim, cell_m) (median ms per step); only the
/// orders with both rows, from runs that did not fail.
std::map<int, double> thread_speedups(const std::vector<BenchRow>& rows, int dim, double cell_m, int threads);

/// Number of background cells of the bench's dam break at cell size cell_m in the tank
/// [length_m × height_m] (one cell thick in 3D): round(L/Δ)·round(H/Δ), as the solver's grid.
double bench_cells(double cell_m, double length_m, double height_m);

/// C5 in the claims.json format of wcbsmpm-validate (id, statement, criterion, verdict, summary, checks).
/// Rows whose run failed (BenchRow::failure) are not judged; each check's detail names them.
nlohmann::json claim_c5(const std::vector<BenchRow>& rows);

/// C6 in the same format; tank size for the cell count.
nlohmann::json claim_c6(const std::vector<BenchRow>& rows, double length_m, double height_m);

}  // namespace wcbsmpm::report
