// Google Benchmark micro-benchmarks of the step's kernels, in ns per particle, per order and dimension, with the
// roofline's counters (roofline_counts.hpp, docs/roofline.md): flops and bytes per particle, their rates (FLOPS,
// BYTES: per second) and the intensity; and the machine's peaks on one thread, BM_PeakFma (GFLOP/s) and
// BM_StreamTriad (GB/s).
//
// State: the Lobovský dam break at Δ = 0.02 m after 2000 steps (t = 0.02 s),
// so that particles have left the lattice and weights are not all alike.
// Each kernel runs as in the stepper: in one parallel region on several
// threads (OMP_NUM_THREADS), on the calling thread alone on one.
#include "wcbsmpm/case_config.hpp"
#include "wcbsmpm/setup.hpp"
#include "wcbsmpm/stepper.hpp"

#include "benchmark_main.hpp"
#include "roofline_counts.hpp"

#include <benchmark/benchmark.h>

#include <memory>
#include <new>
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

// The DOFs of the grid loops as the stepper runs them (StripSchedule::grid_box, all columns outside a region)
// and the filled ones among them (heavier than the mass threshold).
template <int Dim, int Order>
void count_dofs(const KernelState<Dim, Order>& s, double& n_box, double& n_filled) {
  n_box = n_filled = 0.0;
  s.grid->for_each_dof(s.schedule->grid_box(*s.grid), [&](DofIndex I) {
    n_box += 1.0;
    if (s.grid->m_I(I) > s.threshold) n_filled += 1.0;
  });
}

// Items = particles, and the roofline counters of kernel k from roofline_counts.hpp: per particle (the DOF part
// through this state's DOFs per particle), the rates FLOPS and BYTES (per second), the intensity (flop/byte).
template <int Dim, int Order>
void per_particle(benchmark::State& b, roofline::Kernel k) {
  const auto& s = state<Dim, Order>();
  const double n_p = static_cast<double>(s.particles->n_particles());
  b.SetItemsProcessed(static_cast<std::int64_t>(b.iterations()) * static_cast<std::int64_t>(n_p));
  double n_box = 0.0, n_filled = 0.0;
  count_dofs(s, n_box, n_filled);
  const roofline::Counts c = roofline::counts<Dim, Order>(k);
  const double flops = c.flops(n_p, n_filled), bytes = c.bytes(n_p, n_box);
  const auto it = static_cast<double>(b.iterations());
  b.counters["particles"] = n_p;
  b.counters["dofs_per_particle"] = n_box / n_p;
  b.counters["filled_dofs_per_particle"] = n_filled / n_p;
  b.counters["flops_per_particle"] = flops / n_p;
  b.counters["bytes_per_particle"] = bytes / n_p;
  b.counters["intensity"] = flops / bytes;
  b.counters["FLOPS"] = benchmark::Counter(flops * it, benchmark::Counter::kIsRate);
  b.counters["BYTES"] = benchmark::Counter(bytes * it, benchmark::Counter::kIsRate);
}

template <int Dim, int Order>
void BM_Weights(benchmark::State& b) {
  auto& s = state<Dim, Order>();
  for (auto _ : b) {
    in_parallel_region([&] { compute_weights(*s.basis, *s.particles, s.weights); });
    benchmark::ClobberMemory();
  }
  per_particle<Dim, Order>(b, roofline::Kernel::weights);
}

template <int Dim, int Order>
void BM_ParticlesToGrid(benchmark::State& b) {
  auto& s = state<Dim, Order>();
  for (auto _ : b) {
    in_parallel_region([&] { particles_to_grid(*s.particles, s.weights, *s.schedule, *s.grid); });
    benchmark::ClobberMemory();
  }
  per_particle<Dim, Order>(b, roofline::Kernel::p2g);
}

template <int Dim, int Order>
void BM_GridUpdate(benchmark::State& b) {
  auto& s = state<Dim, Order>();
  particles_to_grid(*s.particles, s.weights, *s.schedule, *s.grid);
  // On the DOFs the stepper updates (its grid_box), each thread its share.
  for (auto _ : b) {
    in_parallel_region([&] { update_grid(s.dt, s.threshold, s.gravity, *s.walls, *s.grid, s.schedule->grid_box(*s.grid)); });
    benchmark::ClobberMemory();
  }
  per_particle<Dim, Order>(b, roofline::Kernel::grid_update);
  double n_box = 0.0, n_filled = 0.0;
  count_dofs(s, n_box, n_filled);
  b.counters["s_per_dof"] = benchmark::Counter(n_box * static_cast<double>(b.iterations()),
                                                benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

template <int Dim, int Order>
void BM_GridToParticlesAndRemap(benchmark::State& b) {
  auto& s = state<Dim, Order>();
  particles_to_grid(*s.particles, s.weights, *s.schedule, *s.grid);
  update_grid(s.dt, s.threshold, s.gravity, *s.walls, *s.grid);
  Particles<Dim> work = *s.particles;
  const Gate no_gate;
  for (auto _ : b) {
    // The remap sums onto a cleared mv_bar, as after the stepper's clear (its box only).
    s.grid->for_each_dof(s.schedule->grid_box(*s.grid), [&](DofIndex I) { s.grid->mv_bar_padded_I[I].setZero(); });
    in_parallel_region([&] {
      grid_to_particles_and_remap(s.weights, *s.schedule, s.dt, no_gate, 0.0, s.threshold, *s.walls, work, *s.grid);
    });
    benchmark::ClobberMemory();
  }
  per_particle<Dim, Order>(b, roofline::Kernel::g2p_remap);
}

template <int Dim, int Order>
void BM_StressUpdate(benchmark::State& b) {
  auto& s = state<Dim, Order>();
  Particles<Dim> work = *s.particles;
  const std::size_t n = work.n_particles();
  for (auto _ : b) {
    // The stepper's form: batches of stress_batch particles in the schedule's order.
    in_parallel_region([&] {
      s.schedule->template for_each_owned_batch<stress_batch>(n, [&](const auto& batch, std::size_t count) {
        update_particle_stresses(*s.grid, s.weights, s.dt, s.fluid, work, batch, count);
      });
    });
    benchmark::ClobberMemory();
  }
  per_particle<Dim, Order>(b, roofline::Kernel::stress);
}

// The FMA peak of one core as this build compiles (x86-64-v3: AVX2, 4 doubles a register): `chains`
// independent chains of register-wide multiply-adds, more than the FMA latency times the FMA ports, so that the
// loop is bound by throughput. Values stay bounded (a contraction towards c / (1 - m)).
#if defined(__AVX512F__)
constexpr int simd_doubles = 8;
#elif defined(__AVX__)
constexpr int simd_doubles = 4;
#else
constexpr int simd_doubles = 2;
#endif
using SimdDouble = double __attribute__((vector_size(8 * simd_doubles)));

void BM_PeakFma(benchmark::State& b) {
  constexpr int chains = 16;
  constexpr std::int64_t steps = 1 << 16;
  SimdDouble acc[chains];
  for (int i = 0; i < chains; ++i) acc[i] = SimdDouble{} + (1.0 + 0.01 * i);
  SimdDouble m = SimdDouble{} + 0.999999, c = SimdDouble{} + 1e-6;
  for (auto _ : b) {
    benchmark::DoNotOptimize(m);
    benchmark::DoNotOptimize(c);
    for (std::int64_t k = 0; k < steps; ++k)
#pragma GCC unroll 16
      for (int i = 0; i < chains; ++i) acc[i] = acc[i] * m + c;  // one FMA (-ffp-contract=fast)
    for (int i = 0; i < chains; ++i) benchmark::DoNotOptimize(acc[i]);
  }
  const double flops = 2.0 * simd_doubles * chains * static_cast<double>(steps);
  b.counters["FLOPS"] = benchmark::Counter(flops * static_cast<double>(b.iterations()), benchmark::Counter::kIsRate);
  b.counters["simd_doubles"] = simd_doubles;
}

// STREAM's triad a = b + s c on one thread, on arrays of 2^24 doubles (128 MiB each, far beyond the last-level
// cache): 24 bytes a element (two reads, one write; no write-allocate read counted, as STREAM counts).
void BM_StreamTriad(benchmark::State& b) {
  const std::size_t n = std::size_t{1} << 24;
  std::unique_ptr<double[]> x(new double[n]), y(new double[n]), z(new double[n]);
  for (std::size_t i = 0; i < n; ++i) x[i] = 0.0, y[i] = 1.0, z[i] = 2.0;  // touched: pages mapped before timing
  const double scale = 3.0;
  for (auto _ : b) {
    double* __restrict a = x.get();
    const double* __restrict bb = y.get();
    const double* __restrict cc = z.get();
    for (std::size_t i = 0; i < n; ++i) a[i] = bb[i] + scale * cc[i];
    benchmark::ClobberMemory();
  }
  b.counters["BYTES"] = benchmark::Counter(24.0 * static_cast<double>(n) * static_cast<double>(b.iterations()),
                                           benchmark::Counter::kIsRate);
}

BENCHMARK(BM_PeakFma)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StreamTriad)->Unit(benchmark::kMillisecond);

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
int main(int argc, char** argv) { return wcbsmpm::run_benchmarks(argc, argv, 1); }
