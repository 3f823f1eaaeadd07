// The acoustic standing wave of issue 5: its linearised exact solution, runs of the Stepper, particle error norms.
#pragma once

#include "wcbsmpm/types.hpp"

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace wcbsmpm::verification {

/// Linearised solution of the fluid in [0, L] between slip walls started
/// with u = A sin(kx), k = π/L, ω = ck (period T = 2L/c):
/// u = A sin(kX) cos(ωt), ξ = (A/ω) sin(kX) sin(ωt), P = −ρ0 c A cos(kX) sin(ωt).
struct LinearStandingWave {
  double length_m;
  double amplitude_m_per_s;
  double rho0_kg_per_m3;
  double sound_speed_m_per_s;

  double wavenumber() const { return M_PI / length_m; }                            ///< k (1/m)
  double angular_frequency() const { return sound_speed_m_per_s * wavenumber(); }  ///< ω (1/s)
  double period() const { return 2.0 * length_m / sound_speed_m_per_s; }           ///< T (s)
  double velocity(double X, double t) const {
    return amplitude_m_per_s * std::sin(wavenumber() * X) * std::cos(angular_frequency() * t);
  }
  double displacement(double X, double t) const {
    return amplitude_m_per_s / angular_frequency() * std::sin(wavenumber() * X) * std::sin(angular_frequency() * t);
  }
  double pressure(double X, double t) const {
    return -rho0_kg_per_m3 * sound_speed_m_per_s * amplitude_m_per_s * std::cos(wavenumber() * X) *
           std::sin(angular_frequency() * t);
  }
};

/// One level of a standing-wave study: the case file's box refined to N
/// cells along the wave, `cells_across` cells across it (W = cells_across·Δ).
struct StandingWaveLevel {
  int order = 2;               ///< B-spline order q
  int n_cells = 32;            ///< N = L/Δ
  int particles_per_cell = 2;  ///< per axis
  int cells_across = 4;
  std::string placement = "uniform";  ///< block[0].placement: "uniform" (the paper) or "gauss" (the q = 3 fix)
  double amplitude_m_per_s = 1.0e-5;  ///< A
  double cfl = 0.1;                   ///< Δt = cfl·Δ/c (fixed)
};

/// The particle state of a run at one measurement time.
struct ParticleSample {
  double t = 0.0;               ///< s
  double dt = 0.0;              ///< s; the scheme's particle velocity belongs to t − dt/2
  std::vector<Vec<2>> X, x, v;  ///< initial position (m), position (m), velocity (m/s)
  std::vector<double> m, p;     ///< mass (kg/m), pressure (Pa)
};

/// Run one level of the case file (its values other than the refinement are
/// kept) with the Stepper and sample the particles at each of `times` (s,
/// increasing, each a whole number of steps). `threads` sets OpenMP's count.
std::vector<ParticleSample> run_standing_wave(const std::string& case_file, const StandingWaveLevel& level,
                                              const std::vector<double>& times, int threads = 1);

/// A reference solution at one measurement time, as profiles over the
/// Lagrangian coordinate X along the wave: velocity at t − Δt/2 (m/s),
/// displacement (m) and pressure (Pa) at t.
struct WaveProfiles {
  std::function<double(double)> velocity, displacement, pressure;
};

/// Mass-weighted L2 norms over the particles, each divided by its scale:
/// ‖v_p − (u(X_p), 0)‖, ‖x_p − X_p − (ξ(X_p), 0)‖, ‖P_p − P(X_p)‖.
struct WaveErrors {
  double velocity = 0.0, displacement = 0.0, pressure = 0.0;
};

/// Normalisation of the errors: A, A/ω, ρ0 c A.
struct WaveScales {
  double velocity, displacement, pressure;
};

WaveErrors wave_errors(const ParticleSample& sample, const WaveProfiles& reference, const WaveScales& scales);

/// The linear solution's profiles at the sample's time (velocity at t − Δt/2).
WaveProfiles linear_profiles(const LinearStandingWave& wave, const ParticleSample& sample);

}  // namespace wcbsmpm::verification
