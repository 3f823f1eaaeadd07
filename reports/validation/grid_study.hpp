// The grid study of the 2D dam break: every SRQ of dambreak_quantities.hpp over runs of the
// paper's set-up that differ only in Δ, per basis order, through grid_convergence() (Celik et al. 2008;
// Eça & Hoekstra 2014 from four grids), and at the finest grid the ASME V&V 20 comparison with the
// experiment. Results as JSON and as Markdown tables.
#pragma once

#include <cstddef>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "validation/dambreak_quantities.hpp"
#include "validation/experiment.hpp"
#include "validation/grid_convergence.hpp"
#include "validation/run_folder.hpp"
#include "validation/validation_uncertainty.hpp"

namespace wcbsmpm::validation {

namespace dambreak_study {
/// The formal order given to grid_convergence() for every SRQ and order q. Not q + 1 (the B-splines'
/// interpolation order) nor q: the particles, 2 × 2 per cell, are the moving quadrature points of every
/// grid integral, a midpoint-like rule that is at best second order in Δ and degrades as they move
/// (Steffen, Kirby & Berzins 2008, Int. J. Numer. Meth. Eng. 76), and the free surface is carried by those
/// particles (Lagrangian transport) and read at their centres: 2 is the most the scheme gives for these
/// SRQs at any q. Time: the MUSL step is explicit, first order in Δt, but Δt = 1e-5 s on every grid, so
/// the time error is not refined; it does not enter the observed order and stays in the extrapolated
/// value. The probes read particle centres half a particle spacing inside the surface, an O(Δ) term
/// (Δ/(4H) in H*) that can make the observed order 1: the formal order only bounds the plausible range
/// [0.5, 2.1) of both procedures; an observed p ≈ 1 is accepted with F_s = 1.25.
inline constexpr double formal_order = 2.0;
/// Celik et al.'s procedure needs three grids: orders with fewer cell sizes are listed as skipped.
inline constexpr std::size_t min_grids = 3;
}  // namespace dambreak_study

struct GridStudyOptions {
  double formal_order = dambreak_study::formal_order;
  /// u_input per SRQ name (standard uncertainty, units of the SRQ), e.g. from the sensitivity runs
  /// through standard_uncertainty_from_sensitivity. An SRQ without one enters V&V 20 with u_input = 0
  /// and is flagged "u_input not measured".
  std::map<std::string, double> u_input;
  QuantityDefinitions quantities;
};

/// One run's SRQs and its place in the study.
struct RunQuantities {
  std::string label, folder;
  int order = 0;
  double cell_m = 0.0;  ///< nominal Δ (case.domain.cell, run.json "resolution_m"), m
  double h_m = 0.0;     ///< representative cell size handed to grid_convergence(), m
  std::vector<QuantityValue> values;
  /// The refinement series the run belongs to (run.json "series"); "" means "wcbsmpm-q<order>".
  std::string series;
  std::string solver = "wcbsmpm";
  bool native = true;  ///< a wcbsmpm run (RunSettings::native)
};

/// The V&V 20 comparison of one SRQ at the finest grid of its order (validation_uncertainty.hpp: k = 2;
/// INCONCLUSIVE where the quantity has no reliable numerical estimate, or its U is a bound larger than |S|).
struct QuantityValidation {
  ValidationComparison comparison;  ///< u_input and u_D enter as 0 where the flags below are false
  bool u_input_measured = false;
  bool u_data_available = false;
  std::string flags;  ///< "u_input not measured", "u_D not available", or "" when both are in
};

/// One SRQ of one order over its grids.
struct QuantityGridStudy {
  std::string name, unit;
  std::vector<double> cell_m;                  ///< nominal Δ, fine → coarse
  std::vector<GridValue> grids;                ///< h (m) and S, fine → coarse
  std::optional<GridConvergence> convergence;  ///< absent if a value is not finite or the input unusable
  /// Which U of the finest value u_num is taken from: the Eça & Hoekstra U with ≥ 4 grids (the procedure
  /// made for four or more grids with scatter, which the dam break's particle probes have), else Celik's
  /// GCI_fine (absolute). "" without a convergence result.
  std::string procedure;
  double uncertainty = not_computed;  ///< U of the finest value by `procedure`, units of the SRQ
  /// φ_0 (least squares) or φ_ext^21 (three grids) by `procedure`; not computed when not reliable.
  double extrapolated = not_computed;
  std::vector<double> uncertainty_per_grid;  ///< U of each grid's value, fine → coarse like `grids`
  /// The standard numerical uncertainty of each grid's value, fine → coarse like `grids`, NaN where none:
  /// U/1.15 where U was formed with F_s = 1.25, U/√3 where it is a bound (standard_numerical_uncertainty).
  std::vector<double> u_num;
  bool reliable = false;             ///< the grids support the estimate (GridConvergence reliable)
  std::string no_reliable_estimate;  ///< why not; "" when reliable
  double lower_bound = -std::numeric_limits<double>::infinity();  ///< the SRQ's, GridStudySettings::lower_bound
  double u_input = not_computed;  ///< GridStudyOptions::u_input of this SRQ; NaN if not measured
  std::string note;
  ExperimentalValue experiment;
  std::optional<QuantityValidation> validation;  ///< absent without S, D or U
  std::string no_validation;                     ///< why `validation` is absent ("" when it is there)
};

/// One refinement series over its grids: a basis order of wcbsmpm's runs, or another solver's series.
struct OrderGridStudy {
  int order = 0;        ///< the B-spline order of a wcbsmpm series (0 for another solver's)
  std::string series;   ///< e.g. "wcbsmpm-q2", "pysph-wcsph"
  std::string solver;
  bool native = true;   ///< wcbsmpm's own runs
  /// "q = 2" for a wcbsmpm order, the series name otherwise.
  std::string name() const;
  std::vector<std::string> runs;  ///< labels, fine → coarse
  std::vector<double> cell_m;     ///< fine → coarse
  std::vector<double> h_m;
  std::vector<QuantityGridStudy> quantities;  ///< in the SRQ order of the runs' values
};

struct DambreakGridStudy {
  double formal_order = dambreak_study::formal_order;
  std::vector<QuantityDescription> definitions;  ///< filled by dambreak_grid_study
  std::vector<ExperimentalValue> experiment;
  /// Every series with ≥ dambreak_study::min_grids resolutions: wcbsmpm's orders ascending, then the other
  /// solvers' series by name.
  std::vector<OrderGridStudy> orders;
  std::vector<std::string> skipped;    ///< runs and orders not in the study, with the reason
};

/// The U the study uses, from grid_convergence() of that quantity.
struct UsedUncertainty {
  std::string procedure;                     ///< "" if neither estimate gives one
  double uncertainty = not_computed;         ///< U of the finest value, units of the quantity
  double extrapolated = not_computed;        ///< φ_0 (least squares) or φ_ext^21 (three grids); NaN if not reliable
  std::vector<double> uncertainty_per_grid;  ///< U of every grid (fine → coarse; three entries for Celik's)
  double safety_factor = not_computed;       ///< F_s of U (1.25: a GCI; else a bound)
  bool data_range = false;                   ///< U from the data-range rule
  bool reliable = false;
  std::string no_reliable_estimate;
};

/// The Eça & Hoekstra U with ≥ 4 grids (the procedure made for four or more grids with scatter, which the
/// dam break's particle probes have), else Celik's GCI_fine (absolute). One rule for every SRQ and for the
/// report's pointwise bands (report/gauge_uncertainty.hpp).
UsedUncertainty used_uncertainty(const GridConvergence& convergence);

/// The SRQ `name` of wcbsmpm's order `order` in the study, nullptr if absent.
const QuantityGridStudy* find_quantity(const DambreakGridStudy& study, int order, const std::string& name);
/// The SRQ `name` of the series `series` in the study, nullptr if absent.
const QuantityGridStudy* find_quantity(const DambreakGridStudy& study, const std::string& series,
                                       const std::string& name);

/// q.u_num at the grid of nominal Δ = cell_m (same_cell), NaN if that Δ is not in the study.
double u_num_at(const QuantityGridStudy& q, double cell_m);

/// The study on SRQ values already computed: runs grouped by series, series with ≥ 3 resolutions studied.
/// Every run must list the same SRQ names in the same order. \throws std::runtime_error for two runs
/// of one series at the same Δ (an exact duplicate) or differing SRQ lists.
DambreakGridStudy grid_study(const std::vector<RunQuantities>& runs, const std::vector<ExperimentalValue>& experiment,
                             const GridStudyOptions& options = {});

/// The representative cell size of a 2D run (Celik et al. eq. 1 for uniform cells): √(hx·hy) with
/// hx = grid.spacing_m[0] of the manifest (RunSettings::spacing_x_m, Δ if 0) and hy = Ly/N,
/// N = max(1, round(Ly/Δ)), the solver's rule for the number of cells (case_config). For the paper's
/// tank hx = 0.04025, 0.019877, 0.01 m at Δ = 0.04, 0.02, 0.01 m and hy = Δ.
/// Another solver's run (RunSettings::native false): its resolution_m.
double representative_cell_size(const RunSettings& settings);

/// The study on run folders: runs in their refinement series (RunSettings::in_series: any solver's run, a
/// wcbsmpm run in the paper's set-up; status "completed") are grouped by series, refined by their resolution
/// (Δ, run.json "resolution_m"); other runs are listed in `skipped`. D, u_D from the experiment
/// (wall L* of the first such run). \throws as grid_study.
DambreakGridStudy dambreak_grid_study(const std::vector<RunData>& runs, const Experiment& experiment,
                                      const GridStudyOptions& options = {});

/// "orders": wcbsmpm's series, "peer_series": the other solvers'. Per series, per SRQ: the grids' Δ, h and values, p, type, extrapolated value, GCI, U and "U_per_grid",
/// "u_num" (per grid), "reliable", "no_reliable_estimate", "u_input", note, D and the V&V 20 row ("E",
/// "u_num", "u_input", "u_D", "u_val", "k", "interval", "verdict" PASS/FAIL/INCONCLUSIVE, "meaning"). NaN is
/// written as null.
nlohmann::json to_json(const DambreakGridStudy& study);

/// One grid-convergence table per order and one V&V 20 table (Markdown, no HTML).
std::string grid_study_markdown(const DambreakGridStudy& study);

}  // namespace wcbsmpm::validation
