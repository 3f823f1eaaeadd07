// Building the solver's objects from a validated CaseConfig.
#pragma once

#include "wcbsmpm/boundary.hpp"
#include "wcbsmpm/case_config.hpp"
#include "wcbsmpm/fluid.hpp"
#include "wcbsmpm/grid.hpp"
#include "wcbsmpm/particles.hpp"
#include "wcbsmpm/wall_pressure.hpp"

#include <vector>

namespace wcbsmpm {

/// The box and its DOF space: N_a = max(1, round(L_a/Δ)) cells, spacing L_a/N_a.
template <int Dim>
Grid<Dim> make_grid(const CaseConfig& config);

/// The fluid blocks as particles on a lattice. block.placement uniform: per
/// axis n = max(1, round(extent/spacing · ppc)) particles at the centres of
/// equal sub-boxes; gauss_legendre: ppc Gauss–Legendre points per axis in
/// every piece of the block between grid lines, volumes from the Gauss
/// weights. Either way the particle volumes add up to the block volume.
template <int Dim>
Particles<Dim> make_particles(const CaseConfig& config, const Grid<Dim>& grid, const TaitEquationOfState& eos);

WeaklyCompressibleFluid make_fluid(const CaseConfig& config);
Gate make_gate(const CaseConfig& config);
WallContacts make_wall_contacts(const CaseConfig& config);

/// The case's [[pressure_probe]] sensors, in their order.
template <int Dim>
std::vector<WallPressureProbe<Dim>> make_pressure_probes(const CaseConfig& config, const Grid<Dim>& grid);

template <int Dim>
Vec<Dim> make_vector(const std::vector<double>& values) {
  Vec<Dim> v;
  for (int a = 0; a < Dim; ++a) v[a] = values[static_cast<std::size_t>(a)];
  return v;
}

}  // namespace wcbsmpm
