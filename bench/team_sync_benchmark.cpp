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
// their mean), region_wait_max (the region's start and end alone). BM_SplitBoxStreaming: what splitting a
// row-major box by columns costs a team against splitting it by rows (why the grid is stored x slowest).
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

// A box of grid-like records, stored row by row, cleared and then updated by a team between barriers: split by
// columns (each thread a piece of every row, as the grid loops were before the grid stored x slowest) or by rows
// (each thread one contiguous stretch), against one thread on all of it (docs/performance_threads.md, "The grid
// stored with x slowest"). Arguments: the split (0: one thread, 1: columns, 2: rows), rows, columns. Counters:
// clear_us and update_us, a pass, the slowest thread's.
struct alignas(64) BoxRecord {
  double fields[8];
};
// Each thread's time in the two passes, on a cache line of its own.
struct alignas(64) PassTimes {
  double clear = 0.0;
  double update = 0.0;
};

void BM_SplitBoxStreaming(benchmark::State& b) {
  const auto split = static_cast<int>(b.range(0));
  const auto rows = static_cast<std::size_t>(b.range(1)), columns = static_cast<std::size_t>(b.range(2));
  const int T = split == 0 ? 1 : region_threads();
  if (split != 0 && T < 2) {
    b.SkipWithError("needs two threads or more (OMP_NUM_THREADS)");
    return;
  }
  std::vector<BoxRecord> box(rows * columns, BoxRecord{});
  std::vector<PassTimes> times(static_cast<std::size_t>(T));
  constexpr int passes = 100;
  for (auto _ : b) {
#pragma omp parallel num_threads(T)
    {
      const auto t = static_cast<std::size_t>(thread_index());
      const IndexBlock c = split == 1 ? thread_block(columns) : IndexBlock{0, columns};
      const IndexBlock r = split == 2 ? thread_block(rows) : IndexBlock{0, rows};
      for (int pass = 0; pass < passes; ++pass) {
        const double started = seconds_now();
        for (std::size_t j = r.begin; j < r.end; ++j)
          for (std::size_t i = c.begin; i < c.end; ++i) box[j * columns + i] = BoxRecord{};
        const double cleared = seconds_now();
        for (std::size_t j = r.begin; j < r.end; ++j)
          for (std::size_t i = c.begin; i < c.end; ++i) {
            double* f = box[j * columns + i].fields;
            f[0] += 1.0;
            f[6] = 0.5 * f[0] + f[1];
          }
        const double updated = seconds_now();
        benchmark::DoNotOptimize(box.data());
        times[t].clear += cleared - started;
        times[t].update += updated - cleared;
#pragma omp barrier
      }
    }
  }
  double clear_max = 0.0, update_max = 0.0;
  for (const PassTimes& th : times) {
    clear_max = std::max(clear_max, th.clear);
    update_max = std::max(update_max, th.update);
  }
  const double n = static_cast<double>(b.iterations()) * passes;
  b.counters["clear_us"] = 1e6 * clear_max / n;
  b.counters["update_us"] = 1e6 * update_max / n;
  b.counters["threads"] = T;
}

// The 2D box of the Lobovský case at Δ = 0.01 m (about 32 rows of 160 columns), split three ways.
BENCHMARK(BM_SplitBoxStreaming)
    ->ArgsProduct({{0, 1, 2}, {32}, {160}})
    ->ArgNames({"split", "rows", "columns"})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

}  // namespace

// Two threads unless OMP_NUM_THREADS says otherwise.
int main(int argc, char** argv) { return wcbsmpm::run_benchmarks(argc, argv, 2); }
