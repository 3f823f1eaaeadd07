// Stepper<Dim,Order>: runs steps 1–9 of the paper's algorithm in order; owns no physics itself.
#pragma once

#include "wcbsmpm/boundary.hpp"
#include "wcbsmpm/fluid.hpp"
#include "wcbsmpm/grid.hpp"
#include "wcbsmpm/parallel_region.hpp"
#include "wcbsmpm/particles.hpp"
#include "wcbsmpm/strip_schedule.hpp"
#include "wcbsmpm/team_barrier.hpp"
#include "wcbsmpm/transfer.hpp"
#include "wcbsmpm/weights.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <exception>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace wcbsmpm {

/// What went wrong in a step, for the blow-up diagnostic.
struct StepFailure {
  bool failed = false;
  std::string what;                 ///< "non-finite state", "particle left the box", "density out of range"
  std::size_t particle = 0;         ///< index of the first offending particle (its id: id_p[particle])
};

/// Sanity bounds checked after every step.
struct StepChecks {
  double min_density = 0.0;  ///< kg/m³
  double max_density = std::numeric_limits<double>::infinity();
};

/// One explicit MUSL step (SPEC §2.2) of the weakly compressible fluid.
template <int Dim, int Order, class Fluid = WeaklyCompressibleFluid>
class Stepper {
 public:
  /// relative_mass_threshold: DOFs with m_I below this fraction of the
  /// smallest particle mass are empty. walls: how the walls act (SPEC §2.4).
  Stepper(Grid<Dim> grid, Particles<Dim> particles, Fluid fluid, Vec<Dim> gravity, Gate gate,
          double relative_mass_threshold, StepChecks checks = {},
          WallContacts walls = {})
      : grid_(std::move(grid)),
        particles_(std::move(particles)),
        fluid_(fluid),
        gravity_(gravity),
        gate_(gate),
        checks_(checks),
        basis_(grid_.knot_vectors()),
        walls_(grid_, walls),
        schedule_(grid_, Order),
        weights_(particles_.n_particles()) {
    double m_min = std::numeric_limits<double>::infinity();
    for (const double m : particles_.m_p) m_min = std::min(m_min, m);
    mass_threshold_ = relative_mass_threshold * (particles_.n_particles() ? m_min : 1.0);
    sort_buffers_.reserve(particles_.n_particles());
  }

  /// Advance by dt (s): steps 1–9 with the weights of x_p^k.
  void step(double dt) {
    step_while(dt, [] { return 0.0; });
  }

  /// Steps until the caller stops them, all in one parallel region: first a
  /// step of dt (s), then, after each step, next_dt() on one thread of the
  /// region while the others wait, which returns the next step's dt or 0 to
  /// stop. next_dt() sees every step, a failed one too (failure()), but no
  /// step follows a failed one. An exception of next_dt() ends the steps and
  /// leaves with the region. On two threads a region per step costs its fork
  /// and join, 2 % of a 2D step at Δ = 0.01 m (docs/performance_threads.md);
  /// two TeamBarriers between the steps take their place. The same doubles as
  /// separate steps: the kernels run as in step(), between the same barriers.
  void step_while(double dt, const std::function<double()>& next_dt);

  /// Steps between two reorderings of the particles (sort_particles): in 50
  /// steps at the CFL limit of the sound speed, a particle moves less than a
  /// cell, a fraction of a strip. The sort costs about one pass over the
  /// particle arrays, under 2 % of the steps between two sorts.
  static constexpr std::int64_t sort_interval = 50;

  double time() const { return time_; }
  std::int64_t n_steps() const { return n_steps_; }
  /// The compensated clock's running error (for an exact checkpoint).
  double clock_error() const { return clock_error_; }
  /// Resume from a checkpoint: the particles are restored separately.
  void restore_clock(double time, double clock_error, std::int64_t n_steps) {
    time_ = time;
    clock_error_ = clock_error;
    n_steps_ = n_steps;
  }
  const Particles<Dim>& particles() const { return particles_; }
  Particles<Dim>& particles() { return particles_; }
  const Grid<Dim>& grid() const { return grid_; }
  const Fluid& fluid() const { return fluid_; }
  const Gate& gate() const { return gate_; }
  const TensorBasis<Dim, Order>& basis() const { return basis_; }
  double mass_threshold() const { return mass_threshold_; }
  /// Set after a step whose state is not sane; the state is kept as it is.
  const StepFailure& failure() const { return failure_; }

  /// Where the threads' time went (ThreadTimes of thread t) over the steps
  /// since reset_times(), and the steps' wall time (s).
  ThreadTimes thread_times(int t) const { return schedule_.total_times(t); }
  double step_seconds() const { return step_seconds_; }
  void reset_times() {
    schedule_.reset_times();
    step_seconds_ = 0.0;
  }
  /// The particle loops' split among the threads, and the grid loops' by the
  /// same fractions of their columns (StripSchedule::fix_shares): fixed
  /// shares, or the balance back with an empty list. Results do not change.
  void fix_thread_shares(const std::vector<double>& shares) { schedule_.fix_shares(shares); }
  /// Each thread's fraction of the particles in its slab at the last step.
  std::vector<double> thread_shares() const { return schedule_.slab_shares(); }

 private:
  // One thread, before a step's kernels: the clock to t^{k+1} (the gate's time in step 5), the schedule and the
  // offence records for the team.
  void begin_step(double dt, int threads) {
    step_started_ = seconds_now();
    advance_clock(dt);
    const std::size_t n = particles_.n_particles();
    schedule_.prepare(n, threads);
    first_bad_.assign(static_cast<std::size_t>(threads), {n, n, n});  // allocates only when the thread count grows
    schedule_.start_region();
  }

  // One thread, after every thread has finished a step's kernels: the threads' times, the failure, the sort.
  void finish_step(int threads) {
    close_step(threads);
    if (sort_due() && !failure_.failed) sort_particles();
    count_step();
  }
  // The parts of finish_step: the times and the failure (one thread), then, after the sort, the step counted.
  void close_step(int threads) {
    schedule_.end_region(threads);
    report_first_bad_particle();
  }
  void count_step() {
    ++n_steps_;
    step_seconds_ += seconds_now() - step_started_;
  }
  bool sort_due() const { return n_steps_ % sort_interval == 0; }

  // Compensated sum so that t = k·Δt stays exact enough to hit output times.
  void advance_clock(double dt) {
    const double y = dt - clock_error_;
    const double t = time_ + y;
    clock_error_ = (t - time_) - y;
    time_ = t;
  }

  // Put the particles in the strip order of the last schedule build, each column in the order of the cells
  // (StripSchedule::order_columns_by_cell: a cell's particles one after another for the scatters' runs): each
  // particle loop then streams the particle arrays, and a thread's slab is
  // one block of them. The next build sees the particles already in order,
  // so the order stays close to the strip order. Measured (bench --scaling,
  // q = 2, 1 thread, one sort at the start): at 1e5 and 1e6 particles the
  // step took 70 and 70 ns per particle instead of 96 and 120, and the cost
  // per particle varied by 1.18x from 1e3 to 1e6 particles instead of 1.88x.
  // The order is the same for any thread count; ids keep particles named.
  void sort_particles() {
    schedule_.order_columns_by_cell(weights_);
    particles_.sort_by(schedule_.order(), sort_buffers_);
    schedule_.forget_order();
  }
  // sort_particles by every thread of a team of `team`, between the steps, with sort_buffers_ sized: each thread
  // gathers the new positions of its next step's block (its stress loop's particles, about its slab), so that
  // their data is written by the core that uses it, and thread 0 takes each round's fields after the team's
  // barrier. (On thread 0 alone the sort took the other threads' time as well, unseen by their waits:
  // docs/performance_threads.md.) The caller's barrier after it ends the last round.
  void sort_particles_in_team(int team) {
    schedule_.order_columns_by_cell(weights_);  // each thread the columns of its slab
    between_steps_.arrive_and_wait(team);        // the order complete
    const IndexBlock mine = schedule_.block(particles_.n_particles());
    for (int round = 0; round < Particles<Dim>::sort_rounds; ++round) {
      particles_.gather_round(round, schedule_.order(), sort_buffers_, mine.begin, mine.end);
      between_steps_.arrive_and_wait(team);  // every range gathered
      if (thread_index() == 0) particles_.take_round(round, sort_buffers_);
      if (round + 1 < Particles<Dim>::sort_rounds) between_steps_.arrive_and_wait(team);  // the fields taken
    }
    if (thread_index() == 0) schedule_.forget_order();
  }

  // Steps 1–9 and the check, by every thread of the calling region (or by the
  // calling thread outside one). Steps 5–6 and 7–9 + check are each one pass
  // over the particles (the same results as the separate kernels, bit for
  // bit). Six barriers: two in the build, one after each of P2G, the grid
  // update, G2P + remap and the remapped velocity. The schedule times each
  // thread's waits at them (StripSchedule, ThreadTimes). step_while adds two
  // between steps (their waits count as region_end and region_start) and, on
  // a step that sorts, eight (sort_particles_in_team), whose waits no sync
  // point counts.
  void run_kernels(double dt, double t_new) {
    schedule_.enter_region();
    // No barrier after the clear: the build's two come before P2G.
    grid_.clear(schedule_.clear_box(grid_));
    schedule_.end_clear();  // its time to the clear's own balance, which splits it
    // The weights on the schedule's bin_block() (compute_weights' thread_block
    // unless balanced): the build bins the same block without a barrier.
    const IndexBlock mine = schedule_.bin_block(particles_.n_particles());
    for (std::size_t p = mine.begin; p < mine.end; ++p) basis_.compute(particles_.x_p[p], weights_[p]);
    schedule_.build(weights_);
    scatter_particles_to_grid(particles_, weights_, schedule_, grid_, walls_.faces_in_contact_rule());  // steps 1–2
    update_grid(dt, mass_threshold_, gravity_, walls_, grid_, schedule_);          // steps 3–4
    grid_to_particles_and_remap(weights_, schedule_, dt, gate_, t_new, mass_threshold_, walls_, particles_,
                                grid_);                                            // steps 5–6
    update_stress_and_check(dt);                                                   // steps 7–9
    schedule_.leave_region();
  }

  // Steps 7–9 and the after-step sanity check of each particle: finite state,
  // inside the box, density in range. Each thread records the lowest index of
  // each kind of offence among its particles; no barrier (the region's end).
  void update_stress_and_check(double dt) {
    const std::size_t n = particles_.n_particles();
    const Vec<Dim> size = grid_.size();
    std::array<std::size_t, 3> bad = {n, n, n};  // non-finite, outside the box, density out of range
    schedule_.for_each_owned_batch<stress_batch>(n, [&](const auto& batch, std::size_t count) {
      update_particle_stresses(grid_, weights_, dt, fluid_, particles_, batch, count);
      for (std::size_t b = 0; b < count; ++b) {
        const std::size_t p = batch[b];
        const Vec<Dim>& x = particles_.x_p[p];
        const double rho = particles_.rho_p[p];
        // One sum: a NaN or an infinity in any entry makes it non-finite (Eigen's allFinite() was an out-of-line
        // call per vector, 13 % of a q = 1 step).
        if (!std::isfinite(x.sum() + particles_.v_p[p].sum() + rho + particles_.sigma_p[p].sum()))
          bad[0] = std::min(bad[0], p);
        else if ((x.array() < 0.0).any() || (x.array() > size.array()).any())
          bad[1] = std::min(bad[1], p);
        else if (rho < checks_.min_density || rho > checks_.max_density)
          bad[2] = std::min(bad[2], p);
      }
    });
    first_bad_[static_cast<std::size_t>(thread_index())] = bad;
  }

  // After the region: the first offending particle (lowest index) of the
  // first kind of offence found, over all threads' records.
  void report_first_bad_particle() {
    const std::size_t n = particles_.n_particles();
    std::array<std::size_t, 3> first = {n, n, n};
    for (const auto& bad : first_bad_)
      for (std::size_t kind = 0; kind < 3; ++kind) first[kind] = std::min(first[kind], bad[kind]);
    static const char* const what[3] = {"non-finite state", "particle left the box", "density out of range"};
    for (std::size_t kind = 0; kind < 3; ++kind)
      if (first[kind] < n) {
        failure_ = {true, what[kind], first[kind]};
        return;
      }
  }

  Grid<Dim> grid_;
  Particles<Dim> particles_;
  Fluid fluid_;
  Vec<Dim> gravity_;
  Gate gate_;
  StepChecks checks_;
  TensorBasis<Dim, Order> basis_;
  SlipWalls<Dim> walls_;
  StripSchedule schedule_;
  std::vector<ParticleWeights<Dim, Order>> weights_;
  typename Particles<Dim>::SortBuffers sort_buffers_;
  double mass_threshold_ = 0.0;
  double time_ = 0.0;
  double clock_error_ = 0.0;
  std::int64_t n_steps_ = 0;
  StepFailure failure_;
  std::vector<std::array<std::size_t, 3>> first_bad_;  // [thread]: lowest index of each kind of offence
  double step_seconds_ = 0.0;
  double step_started_ = 0.0;
  TeamBarrier between_steps_;  // step_while's two barriers between steps
};

// Not inline: with the explicit instantiations below, a file that steps the dam-break fluid compiles
// none of the kernels (they are compiled once, in stepper_2d.cpp and stepper_3d.cpp).
template <int Dim, int Order, class Fluid>
void Stepper<Dim, Order, Fluid>::step_while(double dt, const std::function<double()>& next_dt) {
  const int threads = region_threads();
  if (threads == 1) {  // no region at all on one thread: libgomp's team of one costs system calls (in_parallel_region)
    do {
      begin_step(dt, 1);
      run_kernels(dt, time_);
      finish_step(1);
      dt = next_dt();
    } while (dt > 0.0 && !failure_.failed);
    return;
  }
  std::exception_ptr error;
  bool stop = false;
  begin_step(dt, threads);
#pragma omp parallel num_threads(threads)
  {
    const int team = team_size();
    for (;;) {
      const bool sort = sort_due();  // read before thread 0 counts the step
      run_kernels(dt, time_);  // dt and t^{k+1}, which begin_step set before the barrier
      between_steps_.arrive_and_wait(team);  // in place of the region's join
      if (thread_index() == 0) {
        close_step(threads);
        if (sort) sort_buffers_.resize(particles_.n_particles());
      }
      if (sort) {
        between_steps_.arrive_and_wait(team);  // the failure and the next step's blocks known to all
        if (!failure_.failed) sort_particles_in_team(team);
      }
      if (thread_index() == 0) {
        count_step();
        try {
          dt = next_dt();
        } catch (...) {  // must not leave the region: carried out of it
          error = std::current_exception();
          dt = 0.0;
        }
        stop = !(dt > 0.0) || failure_.failed;
        if (!stop) begin_step(dt, threads);
      }
      between_steps_.arrive_and_wait(team);  // in place of the next region's fork
      if (stop) break;
    }
  }
  if (error) std::rethrow_exception(error);
}

// The solver's orders (basis.order = 1 to 5) in 2D and 3D with the weakly compressible fluid.
extern template class Stepper<2, 1>;
extern template class Stepper<2, 2>;
extern template class Stepper<2, 3>;
extern template class Stepper<2, 4>;
extern template class Stepper<2, 5>;
extern template class Stepper<3, 1>;
extern template class Stepper<3, 2>;
extern template class Stepper<3, 3>;
extern template class Stepper<3, 4>;
extern template class Stepper<3, 5>;

}  // namespace wcbsmpm
