// Named bounds of the convergence checks (issue 5), each with the error model or measurement behind it.
#pragma once


#include <cstddef>

namespace wcbsmpm::verification::convergence {

// ---- Fits ------------------------------------------------------------------
/// Least-squares fits use the finest 3 of the 4 levels (N = 64, 128, 256)
/// unless the issue asks for a 4-level fit: the coarsest level (N = 32,
/// 3 cells per quarter wavelength) is pre-asymptotic for the higher-order terms.
inline constexpr std::size_t finest_levels = 3;
inline constexpr std::size_t all_levels = 4;

// ---- Acoustic standing wave, small amplitude -------------------------------
/// Expected order 2 for displacement (and q = 1 velocity): the lumped DOF mass
/// makes the dispersion (phase) error O(Δ²) for every q, and q = 1 interpolates
/// to O(Δ²). The margin 0.2 covers the O(Δ⁴)/O(Δ³) terms over N = 64 … 256
/// (issue 5: "order ≥ 1.8").
inline constexpr double second_order = 1.8;
/// Expected order 1 for the q = 1 particle pressure: the density, hence P, is
/// updated from a velocity gradient that is piecewise constant per cell, an
/// O(Δ) representation of a smooth field. Margin 0.1 (issue 5: "≥ 0.9").
inline constexpr double first_order_q1_pressure = 0.9;
/// q = 2 velocity and pressure: at least first order on the 4-level fit
/// (issue 5). The particle velocity carries an FLIP null-space oscillation of
/// wavelength 2 particle spacings, largest next to the walls (measured), that
/// converges at ≈ 1.65 (velocity) and ≈ 1.3 (pressure); 1.0 is the bound.
inline constexpr double first_order = 1.0;
/// The time-step check: halving Δt (CFL 0.1 → 0.05) at N = 128 changes each
/// asserted error by less than 10 %, i.e. the time error is below ~13 % of
/// the total and shifts a 3-level order by < log2(1.1) ≈ 0.14.
inline constexpr double time_step_sensitivity = 0.10;

// ---- q = 3 in the paper's configuration: characterisation of the defect ------
/// "Convergence has stopped": the fitted order over the finest 3 levels of
/// displacement (T/4, T) and pressure (T/4) is at most 0.3 (measured
/// 0.01 … 0.05 for ppc = 2, 3, 4); a converging scheme would show ≥ 1.8. The
/// velocity is still approaching its plateau at ppc = 4 (0.22) and is reported only.
inline constexpr double plateau_max_order = 0.3;
/// "The plateau is set by particles per cell": the N = 256 displacement error
/// falls with ppc ∈ {2, 3, 4} as ppc^−s with s ∈ [1.5, 2.5] (measured 1.9; a
/// midpoint-type quadrature over ppc sub-cells has an error ∝ ppc^−2).
inline constexpr double plateau_ppc_exponent_min = 1.5;
inline constexpr double plateau_ppc_exponent_max = 2.5;

// ---- Grid crossing (A/ω = L/64) ---------------------------------------------
/// q = 1: once particles cross cells the error does not fall with refinement:
/// the fitted order over the finest 3 levels is ≤ 0 (errors grow; measured
/// −0.19 … −0.91 over the 9 quantity/time pairs).
inline constexpr double crossing_q1_max_order = 0.0;
/// q = 1: and the errors are large, ≥ 5 % of the scale at the finest level
/// (measured 0.068 … 0.55), not a small error that merely stopped converging.
inline constexpr double crossing_q1_min_finest_error = 0.05;
/// q = 2: every normalised error at every level and time stays ≤ 0.05
/// (measured maximum 0.033: pressure at N = 32, t = T; 1.5× margin). The
/// q = 1 errors at the same levels are 0.024 … 0.55.
inline constexpr double crossing_q2_bound = 0.05;
/// The Lagrangian1D reference error (Richardson estimate |u_2048 − u_1024|/3)
/// is below 1 % of the smallest MPM error it judges.
inline constexpr double reference_error_fraction = 0.01;

// ---- Hydrostatic pressure (time-max error over 0 … 0.05 s) -------------------
/// q = 1 and q = 3 with the fix: second order (the remaining error is the
/// O(Δ²) representation of the Tait profile's curvature; measured 2.0 and 2.5).
inline constexpr double hydrostatic_second_order = 1.8;
/// q = 2 in the paper's configuration: the wall DOFs' quadrature error of the
/// sub-box-centre particles leaves an O(Δ) force error in a layer one cell
/// thick, an L2 error ∝ Δ^1.5 (measured 1.49 over the finest 3 levels; with
/// Gauss placement the q = 2 error is round-off, 1e-11). Margin 0.3.
inline constexpr double hydrostatic_q2_order = 1.2;
/// q = 3 in the paper's configuration: the pressure error converges at most
/// at 0.8 (measured 0.52 over the finest 3 levels), far below the 1.8 of the fix, and the spurious
/// circulation speed does not fall with Δ (order ≤ 0.2, measured ≈ 0).
inline constexpr double hydrostatic_q3_paper_max_order = 0.8;
inline constexpr double hydrostatic_q3_paper_max_speed_order = 0.2;
/// The case file's hydrostatic start against the exact Tait column of the
/// verification oracle (TaitHydrostatics, written from the column's mass
/// rather than its height): the two formulas agree to the round-off of a
/// std::pow of a number near 1 (≈ 1e-16 relative) times the condition number of
/// B·(u^{γ/(γ−1)} − 1) at small depth, B/(ρ0 g d) ≤ c²/(γ g Δ/4) ≈ 3e5 for the
/// shallowest particle at Δ = 0.02 m: 1e-10 relative to ρ0 g h covers it.
inline constexpr double case_start_relative_pressure = 1e-10;

}  // namespace wcbsmpm::verification::convergence
