// Google Benchmark of the floor under the step's waits: a team whose threads do equal work between the step's
// synchronisations. Each "step" has the stepper's structure (stepper.hpp, run_kernels): one parallel region, seven
// phases of work separated by six TeamBarriers, the region's join. In every phase each thread computes the 2D q = 1
// weights of its own, equally long run of particles of the Lobovský case at Δ = 0.01 m, so the split is as even as
// a split can be: what the threads still wait is what the machine's noise and the synchronisations cost, whatever
// the balance (docs/performance_threads.md, "The floor under the waits").
//
// Arguments: particles per thread per phase (the step's length), and steps per parallel region: 1 is the stepper's
// region per step; 10 puts ten steps in one region with a TeamBarrier between them instead of a join and a fork
// (what a region kept across steps would save). Counters per step: step_us, wait_max and wait_mean (a thread's
// waits at the barriers and for the region's start and end, over the wall time; the largest over the threads and
// their mean), region_wait_max (the region's start and end alone).
#include "wcbsmpm/case_config.hpp"
#include "wcbsmpm/parallel_region.hpp"
#include "wcbsmpm/setup.hpp"
#include "wcbsmpm/team_barrier.hpp"
#include "wcbsmpm/weights.hpp"

#include "benchmark_main.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace wcbsmpm;

constexpr int phases_per_step = 7;  // weights + binning, ordering, P2G, grid update, G2P + remap, velocity, stress

struct TeamWork {
  TeamWork() {
    const CaseConfig config =
        load_case(std::string(WCBSMPM_CASES_DIR) + "/dambreak_lobovsky_h300.toml", {"domain.cell=0.01", "basis.order=1"});
    Grid<2> grid = make_grid<2>(config);
    x_p = make_particles<2>(config, grid, make_fluid(config).eos).x_p;
    basis = std::make_unique<TensorBasis<2, 1>>(grid.knot_vectors());
  }
  std::vector<Vec<2>> x_p;
  std::unique_ptr<TensorBasis<2, 1>> basis;
};

const TeamWork& team_work() {
  static const TeamWork w;
  return w;
}

// Each thread's clocks over the timed steps, on a cache line of its own.
struct alignas(64) ThreadWaits {
  double barriers = 0.0;     // s waited at the TeamBarriers
  double first_clock = 0.0;  // the thread's first clock read in the current region
  double last_clock = 0.0;   // and its last
  double region = 0.0;       // s waited for the region's start and end
};

void BM_EqualWorkTeamStep(benchmark::State& b) {
  const auto per_thread = static_cast<std::size_t>(b.range(0));
  const auto steps_per_region = static_cast<int>(b.range(1));
  const int T = region_threads();
  if (T < 2) {
    b.SkipWithError("needs two threads or more (OMP_NUM_THREADS)");
    return;
  }
  const TeamWork& work = team_work();
  const std::size_t n = work.x_p.size();
  std::vector<ThreadWaits> waits(static_cast<std::size_t>(T));
  std::vector<std::vector<ParticleWeights<2, 1>>> out(static_cast<std::size_t>(T),
                                                      std::vector<ParticleWeights<2, 1>>(per_thread));
  TeamBarrier barrier;
  double wall = 0.0;
  for (auto _ : b) {
    const double started = seconds_now();
#pragma omp parallel num_threads(T)
    {
      const int t = thread_index();
      ThreadWaits& mine = waits[static_cast<std::size_t>(t)];
      mine.first_clock = seconds_now();
      auto& w = out[static_cast<std::size_t>(t)];
      for (int s = 0; s < steps_per_region; ++s)
        for (int phase = 0; phase < phases_per_step; ++phase) {
          for (std::size_t i = 0; i < per_thread; ++i)
            work.basis->compute(work.x_p[(static_cast<std::size_t>(t) * per_thread + i) % n], w[i]);
          benchmark::DoNotOptimize(w.data());
          const bool last = s + 1 == steps_per_region && phase + 1 == phases_per_step;
          if (last) break;  // the region's join ends the last phase
          const double arrived = seconds_now();
          barrier.arrive_and_wait(T);
          mine.barriers += seconds_now() - arrived;
        }
      mine.last_clock = seconds_now();
    }
    const double ended = seconds_now();
    for (ThreadWaits& th : waits) th.region += (th.first_clock - started) + (ended - th.last_clock);
    wall += ended - started;
  }
  double wait_max = 0.0, wait_sum = 0.0, region_max = 0.0;
  for (const ThreadWaits& th : waits) {
    wait_max = std::max(wait_max, th.barriers + th.region);
    wait_sum += th.barriers + th.region;
    region_max = std::max(region_max, th.region);
  }
  const double steps = static_cast<double>(b.iterations()) * steps_per_region;
  b.counters["step_us"] = 1e6 * wall / steps;
  b.counters["wait_max"] = wait_max / wall;
  b.counters["wait_mean"] = wait_sum / (T * wall);
  b.counters["region_wait_max"] = region_max / wall;
  b.counters["threads"] = T;
}

// Phases of 256 to 16384 particles a thread: steps of about 25 µs to 0.9 ms on two threads, around the 2D steps at
// Δ = 0.01 m (0.15-0.3 ms) and the 3D ones (0.6-2 ms).
BENCHMARK(BM_EqualWorkTeamStep)
    ->ArgsProduct({{256, 1024, 2048, 3072, 4096, 8192, 16384}, {1, 10}})
    ->ArgNames({"particles", "steps_per_region"})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

}  // namespace

// Two threads unless OMP_NUM_THREADS says otherwise.
int main(int argc, char** argv) { return wcbsmpm::run_benchmarks(argc, argv, 2); }
