// Fig. 5's numerical-uncertainty band (issue 16): the grid study's procedure applied pointwise to the gauges' H*(T*)
// series of its runs, so that the finest solution is drawn with its U at every sample, as Fig. 4's bars are at the
// front SRQs.
#pragma once

#include <string>
#include <vector>

#include "report/report_inputs.hpp"
#include "validation/metrics.hpp"

namespace wcbsmpm::report {

/// One grid's curve: its representative cell size (the study's h) and its series.
struct GridCurve {
  double h_m = 0.0;
  validation::Series curve;
};

/// The finest curve's value at one sample and its U.
struct BandPoint {
  double t_star = 0.0;
  double value = 0.0;        ///< the finest grid's value (its own sample, not interpolated)
  double uncertainty = 0.0;  ///< U, units of the value
};

/// At each sample T* of the finest curve (smallest h) that lies inside every curve's range: the value of every grid
/// there (linear interpolation between its samples, validation::value_at), and U of the finest one by the SRQs'
/// procedure, validation::grid_convergence() with formal_order and validation::used_uncertainty() (Eça & Hoekstra with
/// four or more grids, else Celik's GCI_fine). A sample where the procedure gives no U is left out.
/// \throws std::invalid_argument for fewer than 3 curves or a repeated h.
std::vector<BandPoint> pointwise_uncertainty(std::vector<GridCurve> grids, double formal_order);

/// figures/data/gauge_uncertainty.csv for fig5_gauges.gp (variable unc): columns order,cell_m,gauge,T_star,H_star,U,
/// one row per band point of each gauge H1–H4 and each order of validation/grid_study.json, on that order's finest
/// grid, from the runs listed in validation/grid_study_runs.txt (the study's h per Δ). Header only without a study.
std::string gauge_uncertainty_csv(const ReportInputs& in);

}  // namespace wcbsmpm::report
