// Construction of grid, particles, fluid and gate from a CaseConfig.
#include "wcbsmpm/setup.hpp"

#include <cmath>

namespace wcbsmpm {

template <int Dim>
Grid<Dim> make_grid(const CaseConfig& config) {
  std::array<int, Dim> n{};
  const auto cells = config.n_cells();
  for (int a = 0; a < Dim; ++a) n[static_cast<std::size_t>(a)] = cells[static_cast<std::size_t>(a)];
  return Grid<Dim>(make_vector<Dim>(config.domain_size_m), n, config.order);
}

template <int Dim>
Particles<Dim> make_particles(const CaseConfig& config, const Grid<Dim>& grid, const TaitEquationOfState& eos) {
  Particles<Dim> particles;
  const double g = -config.gravity_m_per_s2[1];
  for (const auto& block : config.blocks) {
    std::array<int, Dim> n{};
    Vec<Dim> step;
    double volume = 1.0;
    std::size_t total = 1;
    for (int a = 0; a < Dim; ++a) {
      const auto i = static_cast<std::size_t>(a);
      const double extent = block.max_m[i] - block.min_m[i];
      n[i] = std::max(1, static_cast<int>(std::lround(extent / grid.spacing()[a] * block.particles_per_cell)));
      step[a] = extent / n[i];
      volume *= step[a];
      total *= static_cast<std::size_t>(n[i]);
    }
    const Vec<Dim> v0 = make_vector<Dim>(block.velocity_m_per_s);
    for (std::size_t k = 0; k < total; ++k) {
      Vec<Dim> x;
      std::size_t rest = k;
      for (int a = 0; a < Dim; ++a) {
        const auto i = static_cast<std::size_t>(a);
        x[a] = block.min_m[i] + (static_cast<double>(rest % static_cast<std::size_t>(n[i])) + 0.5) * step[a];
        rest /= static_cast<std::size_t>(n[i]);
      }
      const double pressure = block.hydrostatic_density ? eos.rho0 * g * (block.max_m[1] - x[1]) : 0.0;
      const double density = block.hydrostatic_density ? eos.density(pressure) : eos.rho0;
      Vec<Dim> v = v0;
      const int axis = config.sine_velocity_axis;
      v[axis] += config.sine_velocity_amplitude_m_per_s * std::sin(M_PI * x[axis] / grid.size()[axis]);
      particles.add(x, v, density * volume, density, pressure);
    }
  }
  return particles;
}

WeaklyCompressibleFluid make_fluid(const CaseConfig& config) {
  return {{config.rho0_kg_per_m3, config.sound_speed_m_per_s, config.gamma}, {config.viscosity_pa_s}, config.clamp_negative_pressure};
}

Gate make_gate(const CaseConfig& config) {
  Gate gate;
  gate.present = config.has_gate;
  gate.position = config.gate_x_m;
  gate.speed = config.gate_speed_m_per_s;
  return gate;
}

template Grid<2> make_grid<2>(const CaseConfig&);
template Grid<3> make_grid<3>(const CaseConfig&);
template Particles<2> make_particles<2>(const CaseConfig&, const Grid<2>&, const TaitEquationOfState&);
template Particles<3> make_particles<3>(const CaseConfig&, const Grid<3>&, const TaitEquationOfState&);

}  // namespace wcbsmpm
