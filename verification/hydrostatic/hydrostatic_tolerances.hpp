// Named tolerances and acceptance bounds of layer 3 (the hydrostatic column), each with its justification.
#pragma once

namespace wcbsmpm::verification::hydrostatic::tolerance {

/// Relative L2 error of the particle pressures at the end (t = 0.5 s) against the
/// hydrostatic profile, at Δ ≤ 0.02 m: the acceptance bound of issue 3. The
/// discretisation error it has to cover is the particle quadrature of the
/// pressure gradient near the walls, measured 2e-4 (q = 1) to 4e-3 (q = 2,
/// Δ = 0.02 m); a wall-driven circulation such as the q = 3 defect gives 0.2–2.
inline constexpr double pressure_l2 = 1.0e-2;

/// Largest particle speed (m/s) at any probe sample of the run: the bound of
/// issue 3, 1/2000 of the column's gravity-wave speed √(g h) = 1.7 m/s. The
/// at-rest start is the exact Tait column, out of discrete equilibrium only by
/// the particle quadrature near the walls, which drives acoustic motions of a
/// few μm/s (measured ≤ 1.1e-4 m/s at q = 2, Δ = 0.02 m).
inline constexpr double max_speed_m_per_s = 1.0e-3;

/// Surface drift, as a fraction of Δ: the bound of issue 3. The surface is
/// the largest particle y; the at-rest column compresses by
/// ~P/(ρ0 c²)·h ≈ 4e-5 m at most.
inline constexpr double surface_drift_cells = 0.1;

/// Initial mass against the analytic integral L_x ∫ ρ(P(y)) dy = L_x P(h)/g: the particle
/// sum is a midpoint (or Gauss) rule of a smooth integrand, error
/// ≤ s²/24·max|ρ''|/ρ0 ≈ 1e-10 relative at sub-cell spacing s ≤ 0.02 m
/// (|ρ''|/ρ0 ≤ 6e-6 1/m² for the Tait density), plus the round-off of summing
/// ≤ 1e4 terms (~1e-12). 1e-9 is that with a margin of 10.
inline constexpr double initial_mass_rel = 1.0e-9;

/// Settling start: the largest kinetic energy may exceed the linear-acoustic
/// energy of the initial compression, E0 = L_x (ρ0 g)² h³ / (6 ρ0 c²), only by
/// the Tait non-linearity (γ P/(ρ0 c²) ≈ 2e-3) and the difference between the
/// discrete and the continuous equilibrium (O((Δ/h)²) ≈ 2e-2 at Δ = 0.04 m);
/// 3 % bounds both. A scheme that generated energy would exceed it.
inline constexpr double settling_energy_excess = 3.0e-2;

/// Settling start "does not settle": over the last 0.1 s of the run (2 s), the kinetic
/// energy still reaches this fraction of E0. The physical viscous decay time
/// of the fundamental acoustic mode, 3/(2 ν k²) with k = π/(2h), is ~5e4 s,
/// so an undamped scheme keeps ~E0; a scheme that settled the column would
/// fall far below one half.
inline constexpr double settling_energy_retained = 0.5;

}  // namespace wcbsmpm::verification::hydrostatic::tolerance
