// Google Benchmark micro-benchmarks of the step's kernels, in ns per particle, per order and dimension.
//
// State: the Lobovský dam break at Δ = 0.02 m after 2000 steps (t = 0.02 s),
// so that particles have left the lattice and weights are not all alike.
// Each kernel runs as in the stepper: in one parallel region on several
// threads (OMP_NUM_THREADS), on the calling thread alone on one.
#include "wcbsmpm/case_config.hpp"
#include "wcbsmpm/setup.hpp"
#include "wcbsmpm/stepper.hpp"

#include <benchmark/benchmark.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include <cstdlib>
#include <memory>
#include <string>

namespace {

using namespace wcbsmpm;

template <int Dim, int Order>
struct KernelState {
  KernelState() {
    const std::string file = std::string(WCBSMPM_CASES_DIR) + (Dim == 2 ? "/dambreak_lobovsky_h300.toml" : "/dambreak_lobovsky_h300_3d.toml");
    const CaseConfig config = load_case(file, {"basis.order=" + std::to_string(Order)});
    fluid = make_fluid(config);
    gravity = make_vector<Dim>(config.gravity_m_per_s2);
    auto grid0 = make_grid<Dim>(config);
    auto particles0 = make_particles<Dim>(config, grid0, fluid.eos);
    Stepper<Dim, Order> stepper(std::move(grid0), std::move(particles0), fluid, gravity, make_gate(config),
                                config.relative_mass_threshold);
    for (int k = 0; k < 2000; ++k) stepper.step(dt);
    particles = std::make_unique<Particles<Dim>>(stepper.particles());
    grid = std::make_unique<Grid<Dim>>(stepper.grid());
    basis = std::make_unique<TensorBasis<Dim, Order>>(grid->knot_vectors());
    walls = std::make_unique<SlipWalls<Dim>>(*grid);
    schedule = std::make_unique<StripSchedule>(*grid, Order);
    weights.resize(particles->n_particles());
    compute_weights(*basis, *particles, weights);
    // Built by the team that runs the kernels, so that they use its thread slabs (not the round-robin fallback).
    in_parallel_region([&] { schedule->build(weights); });
    threshold = stepper.mass_threshold();
  }
  static constexpr double dt = 1e-5;
  WeaklyCompressibleFluid fluid;
  Vec<Dim> gravity;
  std::unique_ptr<Particles<Dim>> particles;
  std::unique_ptr<Grid<Dim>> grid;
  std::unique_ptr<TensorBasis<Dim, Order>> basis;
  std::unique_ptr<SlipWalls<Dim>> walls;
  std::unique_ptr<StripSchedule> schedule;
  std::vector<ParticleWeights<Dim, Order>> weights;
  double threshold = 0.0;
};

template <int Dim, int Order>
KernelState<Dim, Order>& state() {
  static KernelState<Dim, Order> s;
  return s;
}

template <int Dim, int Order>
void per_particle(benchmark::State& b) {
  b.SetItemsProcessed(static_cast<std::int64_t>(b.iterations()) * static_cast<std::int64_t>(state<Dim, Order>().particles->n_particles()));
}

template <int Dim, int Order>
void BM_Weights(benchmark::State& b) {
  auto& s = state<Dim, Order>();
  for (auto _ : b) {
    in_parallel_region([&] { compute_weights(*s.basis, *s.particles, s.weights); });
    benchmark::ClobberMemory();
  }
  per_particle<Dim, Order>(b);
}

template <int Dim, int Order>
void BM_ParticlesToGrid(benchmark::State& b) {
  auto& s = state<Dim, Order>();
  for (auto _ : b) {
    in_parallel_region([&] { particles_to_grid(*s.particles, s.weights, *s.schedule, *s.grid); });
    benchmark::ClobberMemory();
  }
  per_particle<Dim, Order>(b);
}

template <int Dim, int Order>
void BM_GridUpdate(benchmark::State& b) {
  auto& s = state<Dim, Order>();
  particles_to_grid(*s.particles, s.weights, *s.schedule, *s.grid);
  for (auto _ : b) {
    in_parallel_region([&] { update_grid(s.dt, s.threshold, s.gravity, *s.walls, *s.grid); });
    benchmark::ClobberMemory();
  }
  b.SetItemsProcessed(static_cast<std::int64_t>(b.iterations()) * static_cast<std::int64_t>(s.grid->n_dofs()));
  b.SetLabel("items = DOFs");
}

template <int Dim, int Order>
void BM_GridToParticlesAndRemap(benchmark::State& b) {
  auto& s = state<Dim, Order>();
  particles_to_grid(*s.particles, s.weights, *s.schedule, *s.grid);
  update_grid(s.dt, s.threshold, s.gravity, *s.walls, *s.grid);
  Particles<Dim> work = *s.particles;
  const Gate no_gate;
  for (auto _ : b) {
    std::fill(s.grid->mv_bar_padded_I.begin(), s.grid->mv_bar_padded_I.end(), Grid<Dim>::Padded::Zero());
    in_parallel_region([&] {
      grid_to_particles_and_remap(s.weights, *s.schedule, s.dt, no_gate, 0.0, s.threshold, *s.walls, work, *s.grid);
    });
    benchmark::ClobberMemory();
  }
  per_particle<Dim, Order>(b);
}

template <int Dim, int Order>
void BM_StressUpdate(benchmark::State& b) {
  auto& s = state<Dim, Order>();
  Particles<Dim> work = *s.particles;
  for (auto _ : b) {
    in_parallel_region([&] { update_stress(*s.grid, s.weights, s.dt, s.fluid, work); });
    benchmark::ClobberMemory();
  }
  per_particle<Dim, Order>(b);
}

#define WCBSMPM_KERNELS(DIM, ORDER)                                        \
  BENCHMARK(BM_Weights<DIM, ORDER>)->Unit(benchmark::kMicrosecond);          \
  BENCHMARK(BM_ParticlesToGrid<DIM, ORDER>)->Unit(benchmark::kMicrosecond);  \
  BENCHMARK(BM_GridUpdate<DIM, ORDER>)->Unit(benchmark::kMicrosecond);       \
  BENCHMARK(BM_GridToParticlesAndRemap<DIM, ORDER>)->Unit(benchmark::kMicrosecond); \
  BENCHMARK(BM_StressUpdate<DIM, ORDER>)->Unit(benchmark::kMicrosecond)

WCBSMPM_KERNELS(2, 1);
WCBSMPM_KERNELS(2, 2);
WCBSMPM_KERNELS(2, 3);
WCBSMPM_KERNELS(3, 1);
WCBSMPM_KERNELS(3, 2);
WCBSMPM_KERNELS(3, 3);

}  // namespace

// One thread unless OMP_NUM_THREADS says otherwise (the paper's numbers are serial).
int main(int argc, char** argv) {
#ifdef _OPENMP
  if (!std::getenv("OMP_NUM_THREADS")) omp_set_num_threads(1);
#endif
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
