// StripSchedule: a deterministic, race-free order for parallel particle-to-grid scatters, and which thread owns what.
#pragma once

#include "wcbsmpm/grid.hpp"
#include "wcbsmpm/parallel_region.hpp"
#include "wcbsmpm/spin_wait.hpp"
#include "wcbsmpm/team_barrier.hpp"
#include "wcbsmpm/thread_times.hpp"
#include "wcbsmpm/weights.hpp"

#include <algorithm>
#include <atomic>
#include <array>
#include <cassert>
#include <climits>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

namespace wcbsmpm {

/// The shares of a particle loop among the threads of a region, from the
/// busy time each thread measured for its particles: per thread the time per
/// particle, smoothed over steps (a step's value moves it by `smoothing`,
/// and by at most ×1.5: a thread that the machine stopped for a time slice
/// is not that slow), and shares ∝ 1 / that time, so that the threads' busy
/// times come out equal. Deterministic given the times; the times are not.
class ThreadBalance {
 public:
  static constexpr double smoothing = 0.1;  // about 10 steps to follow a change of a core's speed
  static constexpr double largest_step = 1.5;

  /// Thread t of `threads` took `busy` s for `count` particles (ignored
  /// when it had none: its estimate stays).
  void record(std::size_t t, std::size_t threads, double busy, std::size_t count) {
    if (tau_.size() != threads) tau_.assign(threads, 0.0);
    if (count == 0 || !(busy > 0.0)) return;
    const double sample = busy / static_cast<double>(count);
    double& tau = tau_[t];
    tau = tau == 0.0 ? sample
                     : (1.0 - smoothing) * tau + smoothing * std::clamp(sample, tau / largest_step, tau * largest_step);
  }

  /// start[t]: the shares of the threads before t (start[0] = 0, start[T] =
  /// 1). A thread without a time yet counts with the mean speed of the others.
  void starts(std::vector<double>& start) const {
    double speed_sum = 0.0;
    int timed = 0;
    for (const double x : tau_)
      if (x > 0.0) speed_sum += 1.0 / x, ++timed;
    const double mean = timed > 0 ? speed_sum / timed : 1.0;
    start.resize(tau_.size() + 1);
    start[0] = 0.0;
    for (std::size_t t = 0; t < tau_.size(); ++t) start[t + 1] = start[t] + (tau_[t] > 0.0 ? 1.0 / tau_[t] : mean);
    const double total = start.back();
    for (double& x : start) x /= total;
    start.back() = 1.0;
  }

  void clear() { tau_.clear(); }

 private:
  std::vector<double> tau_;  // [thread]: smoothed s per particle (0: not measured yet)
};

/// Groups particles into strips of `width` ≥ q+1 cells along x. A particle in
/// strip s writes only DOFs of x-index [s·w, s·w + 2q], so strips s and s+2
/// never share a DOF: a DOF gets contributions from at most one even and one
/// odd strip. Within a strip the particles go by the column their stencil
/// starts in, then by ascending particle index (which the stepper's sort
/// leaves in cell order within a column: order_columns_by_cell). Every DOF receives its
/// contributions in the same order (the even strip's particles, then the odd
/// strip's, each in that order) whatever the thread count, so results are
/// bit-identical for any number of threads.
///
/// Ownership: each thread of the step's region owns a slab of consecutive
/// columns holding about 1/T of the particles, and runs every particle loop
/// of the step on its own part of the order: the scatters (for_each_particle)
/// and the per-particle loops (for_each_owned_batch, the same split of the
/// strip order). A particle's data and its DOFs then stay in one core's cache
/// from step to step; only the DOFs at a slab edge are shared. (Measured, 2D
/// q = 1, Δ = 0.01 m, P2G: strips handed out round-robin or dynamically took
/// 1.1–1.6 times the 1-thread time on 2 threads, as the DOF rows moved
/// between the cores each colour.) The width is at least 8 cells: DOFs are
/// stored x fastest, and strips of q+1 cells put the DOFs of two threads in
/// every cache line of a grid row.
///
/// A slab edge may fall inside a strip: the strip's parts then go in thread
/// order (a part waits for the one to its left, a flag), which is the
/// strip's column order, so its DOFs get their contributions as on one
/// thread. (Measured, before: slab edges on strip edges left one thread 53 %
/// of the scatters' particles at Δ = 0.01 m, and the other waited for the
/// difference, 4–7 % of the step: docs/performance_threads.md.)
///
/// Balance: the shares of the particles in the slabs and in the blocks
/// follow the busy times each thread measured per particle (ThreadBalance),
/// so that a slower core gets fewer particles; fix_shares() sets them
/// instead. The results do not depend on the shares. Slabs, not strips
/// handed out dynamically, for the cache reason above; a slab boundary moves
/// by whole columns, so the scatters balance to within a column's particles.
/// The grid loops split the columns of the DOFs the stencils cover by
/// balances of their own, on their own times: the two grid updates by one
/// (columns_of_thread), the clear by another (clear_box). Likewise the
/// weights and the binning (bin_block) and the stress loop (block) each
/// have their own shares of the particles.
/// Timing: each thread adds up where its step went (ThreadTimes): the waits
/// at the schedule's barriers and flags, its busy time in the particle
/// loops, the grid updates. Read, it changes nothing in the results.
class StripSchedule {
 public:
  template <int Dim>
  StripSchedule(const Grid<Dim>& grid, int order)
      : order_q_(order),
        width_(std::max(order + 1, 8)),
        n_strips_((grid.n_cells(axis) + width_ - 1) / width_),
        n_columns_(grid.n_cells(axis)),
        n_rows_(Dim > 1 ? grid.n_cells(1) : 1),
        offsets_(static_cast<std::size_t>(n_strips_) + 1),
        column_offsets_(static_cast<std::size_t>(n_columns_) + 1),
        done_(std::make_unique<std::atomic<std::uint64_t>[]>(static_cast<std::size_t>(n_strips_))),
        barrier_(std::make_unique<TeamBarrier>()) {
    for (std::size_t a = 0; a < Dim; ++a) box_[a] = previous_box_[a] = grid.all_dofs().range[a];  // unknown yet: all
    for (int c = 0; c < grid.n_cells(axis); ++c) strip_of_first_.push_back(std::min(c / width_, n_strips_ - 1));
  }

  /// Size the buffers for n particles and a region of `threads` threads.
  /// build() inside a region of more than one thread needs it done before
  /// the region (resizing there would race); outside one, build() does it.
  void prepare(std::size_t n, int threads) {
    const auto T = static_cast<std::size_t>(threads);
    column_of_.resize(n);
    order_.resize(n);
    if (counts_.size() < T * row_stride()) {
      counts_.resize(T * row_stride());
      cursors_.resize(T * row_stride());
      calls_.resize(T * calls_stride);
      visits_.resize(T * (static_cast<std::size_t>(n_strips_) + 1));
      stencil_bounds_.resize(T);
    }
    if (accounts_.size() < T) accounts_.resize(T);
    if (cell_scratch_.size() < T) cell_scratch_.resize(T);
    slab_begin_.reserve(T + 1);
  }

  /// Bin the particles by the x-cell of their stencil (a stable counting
  /// sort, O(n), no allocation once prepared) and split the columns among the
  /// threads of the calling region. Called by every thread of the region (or
  /// outside one). Each thread bins its bin_block() of the particles (its
  /// thread_block unless balanced), whose weights it may have computed just
  /// before without a barrier; per-thread counts and a prefix sum over
  /// (column, thread) put every particle where a serial stable sort would,
  /// whatever the blocks. Two barriers; the time since the thread's last
  /// sync point (the region's start, or end_clear) up to the first, and its
  /// work between the two, count as busy in its block and set the shares of
  /// bin_block().
  template <int Dim, int Order>
  void build(const std::vector<ParticleWeights<Dim, Order>>& weights) {
    const std::size_t n = weights.size(), C = static_cast<std::size_t>(n_columns_);
    const int T = team_size(), t = thread_index();
    if (T == 1) prepare(n, 1);
    assert(order_.size() == n && counts_.size() >= static_cast<std::size_t>(T) * row_stride());
    const IndexBlock mine = bin_block(n);
    std::size_t* count = &counts_[static_cast<std::size_t>(t) * row_stride()];
    std::fill(count, count + C, std::size_t{0});
    StencilBounds bounds;  // a local: the stores to strip_of_ may not alias it
    for (std::size_t p = mine.begin; p < mine.end; ++p) {
      const auto& first = weights[p].first;
      assert(first[axis] >= 0 && static_cast<std::size_t>(first[axis]) < strip_of_first_.size());
      const int c = first[axis];
      column_of_[p] = c;
      ++count[static_cast<std::size_t>(c)];
      for (std::size_t a = 0; a < Dim; ++a) {
        bounds.low[a] = std::min(bounds.low[a], first[a]);
        bounds.high[a] = std::max(bounds.high[a], first[a]);
      }
    }
    stencil_bounds_[static_cast<std::size_t>(t)] = bounds;
    calls_[static_cast<std::size_t>(t) * calls_stride] = 0;
    Account& account = accounts_[static_cast<std::size_t>(t)];
    account.bin_busy = seconds_now() - account.last_sync;
    account.grid_updates = 0;
    const double binned = team_barrier(account, SyncPoint::binning);
    // Column c, thread t starts after all of columns < c and thread < t's part of c.
    std::size_t* cursor = &cursors_[static_cast<std::size_t>(t) * row_stride()];
    std::size_t start = 0;
    for (std::size_t c = 0; c < C; ++c) {
      if (t == 0) column_offsets_[c] = start;
      for (int u = 0; u < T; ++u) {
        if (u == t) cursor[c] = start;
        start += counts_[static_cast<std::size_t>(u) * row_stride() + c];
      }
    }
    for (std::size_t p = mine.begin; p < mine.end; ++p) order_[cursor[static_cast<std::size_t>(column_of_[p])]++] = p;
    if (t == 0) {
      column_offsets_[C] = start;
      for (int s = 0; s <= n_strips_; ++s) offsets_[static_cast<std::size_t>(s)] = column_offsets_[static_cast<std::size_t>(strip_begin(s))];
      split_among(T);
      cover_stencils<Dim>(T);
      ordered_ = true;
      ++n_builds_;
    }
    account.bin_busy += seconds_now() - binned;
    account.step.block_busy += account.bin_busy;
    account.last_sync = team_barrier(account, SyncPoint::ordering);
  }

  /// f(p) for every particle, for a scatter; a barrier at the end: as
  /// for_each_range(), one particle at a time.
  template <class F>
  void for_each_particle(F&& f) const {
    for_each_range([&](const std::size_t* particles, std::size_t count) __attribute__((always_inline)) {
      for (std::size_t i = 0; i < count; ++i) f(particles[i]);
    });
  }

  /// f(particles, count) for every part of the order a thread takes, for a
  /// scatter: particles[0, count) consecutive in the strip order, so that a
  /// kernel may hold the DOFs that consecutive particles share; a barrier at
  /// the end. Each thread takes the strips its slab reaches, its part of each: first the
  /// even ones, then the odd ones; in each colour first the edge strips that
  /// others wait for, then those inside, then an edge strip whose part waits
  /// for the part to its left. An odd strip waits for its even neighbours
  /// (flags), not for a barrier: measured, one barrier per colour had one
  /// core waiting for the other 17–23 % of a 2-thread step. Timed: busy (its
  /// slab) and waiting (flags, barrier).
  template <class F>
  void for_each_range(F&& f) const {
    const int T = team_size(), t = thread_index();
    if (slab_begin_.size() != static_cast<std::size_t>(T) + 1) {  // not built by this team: strips round-robin
      for (int colour = 0; colour < 2; ++colour) {
#pragma omp for schedule(static, 1)
        for (int s = colour; s < n_strips_; s += 2) for_strip(s, f);
      }
      return;
    }
    // This call's mark, larger than any earlier one's: the builds counted
    // above, the calls since the last build below.
    const std::uint64_t mark = (n_builds_ << 20) + ++calls_[static_cast<std::size_t>(t) * calls_stride];
    const int b0 = slab_begin_[static_cast<std::size_t>(t)], b1 = slab_begin_[static_cast<std::size_t>(t) + 1];
    Account& account = accounts_[static_cast<std::size_t>(t)];
    const double started = seconds_now();
    double flag_wait = 0.0;
    // Strip s's progress: mark·part_codes + u + 1 once thread u's part of it is done (parts go in thread order).
    assert(T < static_cast<int>(part_codes));
    const std::uint64_t base = mark * part_codes;
    const auto wait_until = [&](int s, std::uint64_t value) {
      if (s < 0 || s >= n_strips_) return;
      if (done_[static_cast<std::size_t>(s)].load(std::memory_order_acquire) >= value) return;
      const double waiting_from = seconds_now();
      spin_until(T, [&] { return done_[static_cast<std::size_t>(s)].load(std::memory_order_acquire) >= value; });
      flag_wait += seconds_now() - waiting_from;
    };
    const auto fully_done = [&](int s) {
      return base + static_cast<std::uint64_t>(owner_of_column(strip_begin(s + 1) - 1)) + 1;
    };
    if (b0 < b1) {
      // The strips in visiting order, then one loop over them (one call site of f, which the compiler inlines).
      int* visit = &visits_[static_cast<std::size_t>(t) * (static_cast<std::size_t>(n_strips_) + 1)];
      int n_visits = 0;
      const int s_lo = strip_of_first_[static_cast<std::size_t>(b0)], s_hi = strip_of_first_[static_cast<std::size_t>(b1 - 1)];
      const bool left_split = b0 > strip_begin(s_lo);
      for (int colour = 0; colour < 2; ++colour) {
        // First the edge strips others wait for (not waiting themselves on a part to their left), then the
        // inside, then the edge strip that waits for the part to its left.
        const auto edge_first = [&](int s) { return s % 2 == colour && !(s == s_lo && left_split); };
        if (edge_first(s_hi)) visit[n_visits++] = s_hi;
        if (s_lo != s_hi && edge_first(s_lo)) visit[n_visits++] = s_lo;
        for (int s = s_lo + 2 - (s_lo + colour) % 2; s < s_hi; s += 2) visit[n_visits++] = s;
        if (s_lo % 2 == colour && left_split) visit[n_visits++] = s_lo;
      }
      for (int v = 0; v < n_visits; ++v) {
        const int s = visit[v];
        const int lo = std::max(b0, strip_begin(s)), hi = std::min(b1, strip_begin(s + 1));
        if (lo > strip_begin(s)) wait_until(s, base + static_cast<std::uint64_t>(owner_of_column(lo - 1)) + 1);
        if (s % 2 == 1) {  // after its even neighbours, whole (a neighbour of ours is done: one load)
          wait_until(s - 1, fully_done(s - 1));
          wait_until(s + 1, fully_done(s + 1));
        }
        const std::size_t begin = column_offsets_[static_cast<std::size_t>(lo)];
        f(order_.data() + begin, column_offsets_[static_cast<std::size_t>(hi)] - begin);
        done_[static_cast<std::size_t>(s)].store(base + static_cast<std::uint64_t>(t) + 1, std::memory_order_release);
      }
    }
    const bool first_scatter = calls_[static_cast<std::size_t>(t) * calls_stride] == 1;  // since the build: P2G
    account.step.slab_busy += seconds_now() - started - flag_wait;
    account.step.wait(first_scatter ? SyncPoint::p2g_flags : SyncPoint::g2p_remap_flags, flag_wait);
    account.last_sync = team_barrier(account, first_scatter ? SyncPoint::p2g_barrier : SyncPoint::g2p_remap_barrier);
  }

  /// f(batch, count) for every particle, B at a time: each thread the
  /// particles of its block() (about its slab: both split the strip order
  /// alike), in strip order (index order when not ordered), in batch[0,
  /// count) with count = B but for the last batch; no barrier at the end.
  /// Timed as busy.
  template <std::size_t B, class F>
  void for_each_owned_batch(std::size_t n, F&& f) const {
    const IndexBlock mine = block(n);
    const double started = seconds_now();
    std::array<std::size_t, B> batch{};
    for (std::size_t k = mine.begin; k < mine.end; k += B) {
      const std::size_t count = std::min(B, mine.end - k);
      for (std::size_t b = 0; b < count; ++b) batch[b] = particle(k + b);
      f(batch, count);
    }
    if (const auto t = static_cast<std::size_t>(thread_index()); t < accounts_.size())
      accounts_[t].step.block_busy += seconds_now() - started;
  }

  /// The calling thread's block of the weights and the binning (build()),
  /// the particles whose weights it computes and bins: as block(), but with
  /// shares of their own, from the time each thread took for them (the
  /// weights, the counts and its part of the ordering, up to the build's
  /// second barrier). One share for both loops left each with the other's
  /// imbalance: a thread that was slower per particle in one and not in the
  /// other made its partner wait at the build's barriers
  /// (docs/performance_threads.md).
  IndexBlock bin_block(std::size_t n) const { return share_block(n, thread_index(), team_size(), bin_start_); }

  /// The calling thread's block of a per-particle loop of n: its
  /// thread_block, or, once balance() or fix_shares() has set the shares for
  /// this team, [n·S_t, n·S_t+1) with S_t the shares of the threads before
  /// it. The stress loop of a step uses it.
  IndexBlock block(std::size_t n) const { return share_block(n, thread_index(), team_size(), block_start_); }

  /// Timing of a step's region (the Stepper calls these). Before the region,
  /// on the calling thread: its start.
  void start_region() { region_start_ = seconds_now(); }
  /// First thing in the region, each thread: how long it took to get there.
  void enter_region() const {
    Account& account = accounts_[static_cast<std::size_t>(thread_index())];
    account.last_sync = seconds_now();
    account.step.wait(SyncPoint::region_start, account.last_sync - region_start_);
  }
  /// After the clear before the build (a grid loop on clear_box), each
  /// thread: its time goes to the grid loops' times (ThreadTimes::grid) and
  /// to the clear's balance, not to the block's, which would give a thread
  /// fewer particles for a larger share of the clear.
  void end_clear() const {
    const auto t = static_cast<std::size_t>(thread_index());
    if (t >= accounts_.size()) return;  // a schedule not prepared for this team: nothing is timed
    const double now = seconds_now();
    accounts_[t].clear = now - accounts_[t].last_sync;
    accounts_[t].step.grid += accounts_[t].clear;
    accounts_[t].last_sync = now;
  }
  /// The barrier that ends a grid update (update_grid, remapped_velocity_on_grid),
  /// each thread: the time since its last sync point went to the update, the
  /// barrier's wait to waiting. A plain barrier for a schedule not prepared
  /// for this team (a kernel called on its own).
  void end_grid_update() const {
    if (accounts_.size() < static_cast<std::size_t>(team_size())) {  // the whole team takes the same barrier
#pragma omp barrier
      return;
    }
    Account& account = accounts_[static_cast<std::size_t>(thread_index())];
    account.step.grid += seconds_now() - account.last_sync;
    account.last_sync = team_barrier(account, account.grid_updates++ == 0 ? SyncPoint::grid_update_barrier
                                                                           : SyncPoint::remapped_velocity_barrier);
  }
  /// Last thing in the region, each thread.
  void leave_region() const { accounts_[static_cast<std::size_t>(thread_index())].finished = seconds_now(); }
  /// After the region of `threads` threads, on the calling thread: each
  /// thread waited from its leave_region() to the region's end; the step's
  /// times join the totals, and the shares follow the busy times (balance).
  void end_region(int threads) {
    const double joined = seconds_now();
    const auto T = static_cast<std::size_t>(threads);
    for (std::size_t t = 0; t < T; ++t) {
      accounts_[t].step.wait(SyncPoint::region_end, joined - accounts_[t].finished);
      accounts_[t].step.slab_particles = static_cast<double>(slab_size(static_cast<int>(t), threads));
      accounts_[t].step.block_particles = static_cast<double>(share_size(order_.size(), static_cast<int>(t), threads, block_start_));
    }
    if (threads > 1 && !fixed_shares_) balance(threads);
    for (std::size_t t = 0; t < T; ++t) {
      accounts_[t].total += accounts_[t].step;
      accounts_[t].step = {};
      accounts_[t].bin_busy = accounts_[t].clear = 0.0;
    }
  }
  /// Thread t's times since the last reset_times() (zero for a thread that never ran).
  ThreadTimes total_times(int t) const {
    return static_cast<std::size_t>(t) < accounts_.size() ? accounts_[static_cast<std::size_t>(t)].total : ThreadTimes{};
  }
  void reset_times() {
    for (auto& account : accounts_) account.total = {};
  }

  /// Set the shares of the particles each thread takes (one per thread,
  /// summing to 1; zero allowed: an empty slab and block), and the same
  /// fractions of the grid loops' columns (the updates' and the clear's), and
  /// keep them: the balance stops. An empty list gives the balance back, from
  /// equal shares. Whatever the shares, the results are the same, bit for bit.
  void fix_shares(const std::vector<double>& shares) {
    fixed_shares_ = !shares.empty();
    slab_start_.clear();
    block_start_.clear();
    bin_start_.clear();
    slab_balance_.clear();
    block_balance_.clear();
    bin_balance_.clear();
    column_start_.clear();
    grid_balance_.clear();
    clear_start_.clear();
    clear_balance_.clear();
    if (shares.empty()) return;
    starts_from_shares(shares, slab_start_);
    block_start_ = bin_start_ = column_start_ = clear_start_ = slab_start_;
  }

  /// The fraction of the particles in each thread's slab at the last build,
  /// one per thread of the team that built it.
  std::vector<double> slab_shares() const {
    std::vector<double> shares;
    const double n = static_cast<double>(order_.size());
    for (std::size_t t = 0; t + 1 < slab_begin_.size() && n > 0; ++t)
      shares.push_back(static_cast<double>(column_offsets_[static_cast<std::size_t>(slab_begin_[t + 1])] -
                                           column_offsets_[static_cast<std::size_t>(slab_begin_[t])]) / n);
    return shares;
  }

  /// The calling thread's share of the grid loops of a step (the DOF
  /// updates after the build): the DOFs that the stencils of this build or
  /// of the last one cover, its columns_of_thread() of them. Outside that box
  /// every DOF field is 0 and stays 0: nothing scattered there since the last
  /// clear, and the updates zeroed it when it emptied.
  template <int Dim>
  DofBox<Dim> grid_box(const Grid<Dim>&) const {
    return columns_of_thread(DofBox<Dim>::hull(box<Dim>(box_), box<Dim>(previous_box_)));
  }

  /// The calling thread's share of the clear before the next build: the
  /// DOFs the stencils of the last build cover (all the scatters wrote), its
  /// columns_of_thread() of them, with shares of the clear's own, from the
  /// clear's times (end_clear). All of the grid before the first build.
  /// (With the grid updates' shares, the clear inherited their imbalance the
  /// other way round: an update costs more on a filled DOF, a clear the same
  /// on every DOF, and one split of the two sums left a thread slower in the
  /// clear by what it was faster in the updates: docs/performance_threads.md.)
  template <int Dim>
  DofBox<Dim> clear_box(const Grid<Dim>&) const {
    return columns_of_thread(box<Dim>(box_), clear_start_);
  }

  /// The calling thread's columns (x-indices) of a box of DOFs: consecutive
  /// blocks in thread order, whose shares follow the time per column of the
  /// grid updates that each thread measured in the last steps (ThreadBalance
  /// on ThreadTimes::grid less the clear's), equal shares before this team
  /// has stepped, fix_shares()'s fractions when fixed. Every column of a box
  /// holds the same DOFs, so a share of the columns is that share of the
  /// DOFs. Any split gives the same doubles:
  /// a DOF's update reads and writes that DOF alone. (The columns were those
  /// under each thread's slab, whose DOFs its scatters had written: measured
  /// in 3D at Δ = 0.01 m, thread 0 then waited 2–3 % of the step at each of
  /// the grid updates' barriers and at the build's first, after the clear:
  /// the slabs split the particles, not the box, and the box is as tall over
  /// the shallow water as over the deep.)
  template <int Dim>
  DofBox<Dim> columns_of_thread(const DofBox<Dim>& whole) const {
    return columns_of_thread(whole, column_start_);
  }

  /// Put each column's part of the order (the last build's) in the order of
  /// the cells the stencils start in, rows (y) within layers (z), keeping
  /// the order within a cell: the particles that share a stencil then come
  /// one after another, and a scatter holds their DOFs once for all of them
  /// (for_each_stencil_run). Each thread of the region that built the order
  /// orders the columns of its slab (the calling thread all of them outside
  /// one); no barrier. The order is the same for any thread count. Binned by
  /// column alone (build), the particles of a cell drift apart as they move
  /// (2D q = 2 at Δ = 0.02 m: runs of 1.3 particles a stencil after 0.6 s
  /// of flow where a cell holds 3.7); put in this order when they are sorted
  /// (Stepper::sort_particles), they stay nearly so until the next sort.
  template <int Dim, int Order>
  void order_columns_by_cell(const std::vector<ParticleWeights<Dim, Order>>& weights) {
    const int T = team_size(), t = thread_index();
    const bool built_by_team = slab_begin_.size() == static_cast<std::size_t>(T) + 1;
    if (!built_by_team && t != 0) return;
    const int c0 = built_by_team ? slab_begin_[static_cast<std::size_t>(t)] : 0;
    const int c1 = built_by_team ? slab_begin_[static_cast<std::size_t>(t) + 1] : n_columns_;
    CellScratch& scratch = cell_scratch_[static_cast<std::size_t>(t)];
    const auto cell_key = [&](std::size_t p) {
      const auto& first = weights[p].first;
      std::size_t key = static_cast<std::size_t>(first[1]);
      if constexpr (Dim == 3) key += static_cast<std::size_t>(n_rows_) * static_cast<std::size_t>(first[2]);
      return key;
    };
    for (int c = c0; c < c1; ++c) {
      std::size_t* const part = order_.data() + column_offsets_[static_cast<std::size_t>(c)];
      const std::size_t n = column_offsets_[static_cast<std::size_t>(c) + 1] - column_offsets_[static_cast<std::size_t>(c)];
      if (n < 2) continue;
      // A stable counting sort over the keys that occur in the column.
      std::size_t low = SIZE_MAX, high = 0;
      for (std::size_t k = 0; k < n; ++k) {
        low = std::min(low, cell_key(part[k]));
        high = std::max(high, cell_key(part[k]));
      }
      scratch.starts.assign(high - low + 2, 0);
      for (std::size_t k = 0; k < n; ++k) ++scratch.starts[cell_key(part[k]) - low + 1];
      for (std::size_t key = 1; key < scratch.starts.size(); ++key) scratch.starts[key] += scratch.starts[key - 1];
      scratch.sorted.resize(n);
      for (std::size_t k = 0; k < n; ++k) scratch.sorted[scratch.starts[cell_key(part[k]) - low]++] = part[k];
      std::copy(scratch.sorted.begin(), scratch.sorted.end(), part);
    }
  }

  /// The k-th particle in strip order (k itself when not ordered).
  std::size_t particle(std::size_t k) const { return ordered_ ? order_[k] : k; }

  /// The strip order of the last build: particle indices, strip by strip (column by column within one).
  const std::vector<std::size_t>& order() const { return order_; }
  /// After the caller put the particles in order(): index order is the strip
  /// order now, and particle(k) = k until the next build.
  void forget_order() { ordered_ = false; }

  int n_strips() const { return n_strips_; }

 private:
  template <class F>
  void for_strip(int s, F& f) const {
    const std::size_t begin = offsets_[static_cast<std::size_t>(s)];
    f(order_.data() + begin, offsets_[static_cast<std::size_t>(s) + 1] - begin);
  }

  // The smallest and largest first DOF of the stencils of a thread's block, per axis.
  struct StencilBounds {
    std::array<int, 3> low{INT_MAX, INT_MAX, INT_MAX};
    std::array<int, 3> high{INT_MIN, INT_MIN, INT_MIN};
  };

  // The box the stencils of all blocks cover (empty without particles); the last one becomes previous_box_.
  template <int Dim>
  void cover_stencils(int T) {
    previous_box_ = box_;
    StencilBounds all;
    for (int u = 0; u < T; ++u)
      for (std::size_t a = 0; a < Dim; ++a) {
        all.low[a] = std::min(all.low[a], stencil_bounds_[static_cast<std::size_t>(u)].low[a]);
        all.high[a] = std::max(all.high[a], stencil_bounds_[static_cast<std::size_t>(u)].high[a]);
      }
    for (std::size_t a = 0; a < Dim; ++a)
      box_[a] = all.low[a] > all.high[a] ? IndexBlock{0, 0}
                                         : IndexBlock{static_cast<std::size_t>(all.low[a]),
                                                      static_cast<std::size_t>(all.high[a] + order_q_ + 1)};
    grid_columns_ = DofBox<Dim>::hull(box<Dim>(box_), box<Dim>(previous_box_)).range[axis];
  }

  template <int Dim>
  static DofBox<Dim> box(const std::array<IndexBlock, 3>& ranges) {
    DofBox<Dim> b;
    for (std::size_t a = 0; a < Dim; ++a) b.range[a] = ranges[a];
    return b;
  }

  // Entries from one thread's row of counts_ (or cursors_) to the next: a
  // cache line more than the strips, so that two threads' counting loops
  // never write one line.
  std::size_t row_stride() const { return static_cast<std::size_t>(n_columns_) + 8; }
  // The first column of strip s (s = n_strips_: the end).
  int strip_begin(int s) const { return s >= n_strips_ ? n_columns_ : s * width_; }
  // The thread whose slab holds column c.
  int owner_of_column(int c) const {
    int u = 0;
    while (u + 2 < static_cast<int>(slab_begin_.size()) && slab_begin_[static_cast<std::size_t>(u) + 1] <= c) ++u;
    return u;
  }

  // The calling thread's columns of a box with the cumulative shares `start` (columns_of_thread).
  template <int Dim>
  DofBox<Dim> columns_of_thread(const DofBox<Dim>& whole, const std::vector<double>& start) const {
    const int T = team_size(), t = thread_index();
    const IndexBlock x = whole.range[axis];
    const std::size_t n = x.end > x.begin ? x.end - x.begin : 0;
    const IndexBlock mine = share_block(n, t, T, start);
    return whole.with_columns({x.begin + mine.begin, x.begin + mine.end});
  }

  // Block t of T of n items (particles of a loop, columns of a box) with the cumulative shares `start`:
  // [n·start[t], n·start[t+1]), thread_block's before the shares are set for T.
  static IndexBlock share_block(std::size_t n, int t, int T, const std::vector<double>& start) {
    if (start.size() != static_cast<std::size_t>(T) + 1) return thread_block(n, t, T);
    const auto edge = [&](int u) {
      return u >= T ? n : std::min(n, static_cast<std::size_t>(static_cast<double>(n) * start[static_cast<std::size_t>(u)]));
    };
    return {edge(t), edge(t + 1)};
  }
  static std::size_t share_size(std::size_t n, int t, int T, const std::vector<double>& start) {
    const IndexBlock b = share_block(n, t, T, start);
    return b.end - b.begin;
  }

  // Slab t: columns [slab_begin_[t], slab_begin_[t+1]), the column edge
  // nearest to where thread t's share of the particles starts (thread_block's
  // start before any balance). A boundary stays where it was while it is
  // within `hysteresis` of the particles as near as the nearest: a column that
  // changes thread takes its particles' data to the other core's cache, and
  // noise in the times would move it back and forth.
  void split_among(int T) {
    const bool same_team = slab_begin_.size() == static_cast<std::size_t>(T) + 1;
    if (!same_team) slab_begin_.assign(static_cast<std::size_t>(T) + 1, n_columns_);
    slab_begin_[0] = 0;
    slab_begin_[static_cast<std::size_t>(T)] = n_columns_;
    const std::size_t n = order_.size();
    const bool balanced = slab_start_.size() == static_cast<std::size_t>(T) + 1;
    const auto distance = [&](int s, double target) {
      return std::abs(static_cast<double>(column_offsets_[static_cast<std::size_t>(s)]) - target);
    };
    for (int t = 1; t < T; ++t) {
      const double target = balanced ? static_cast<double>(n) * slab_start_[static_cast<std::size_t>(t)]
                                     : static_cast<double>(thread_block(n, t, T).begin);
      const auto it = std::lower_bound(column_offsets_.begin(), column_offsets_.end(), target);
      auto s = std::min(static_cast<int>(it - column_offsets_.begin()), n_columns_);
      if (s > 0 && distance(s - 1, target) < distance(s, target)) --s;
      const int before = slab_begin_[static_cast<std::size_t>(t)];
      if (same_team && balanced && !fixed_shares_ &&
          distance(before, target) <= distance(s, target) + hysteresis * static_cast<double>(n))
        s = before;
      slab_begin_[static_cast<std::size_t>(t)] = std::clamp(s, slab_begin_[static_cast<std::size_t>(t) - 1], n_columns_);
    }
  }

  // After a step of T threads: each thread's busy time per particle in its
  // slab and in its block (ThreadBalance) sets the next step's shares.
  void balance(int T) {
    const auto n_threads = static_cast<std::size_t>(T);
    if (slab_begin_.size() != n_threads + 1) return;  // not built by this team
    for (std::size_t t = 0; t < n_threads; ++t) {
      const auto u = static_cast<int>(t);
      slab_balance_.record(t, n_threads, accounts_[t].step.slab_busy, slab_size(u, T));
      const double bin_busy = accounts_[t].bin_busy;
      const std::size_t n = order_.size();
      bin_balance_.record(t, n_threads, bin_busy, share_size(n, u, T, bin_start_));
      block_balance_.record(t, n_threads, accounts_[t].step.block_busy - bin_busy, share_size(n, u, T, block_start_));
      const IndexBlock x = grid_columns_;  // the step's grid updates ran on these, split by column_start_
      const std::size_t n_x = x.end > x.begin ? x.end - x.begin : 0;
      const double clear = accounts_[t].clear;
      grid_balance_.record(t, n_threads, accounts_[t].step.grid - clear, share_size(n_x, u, T, column_start_));
      const IndexBlock cleared = previous_box_[axis];  // the box of the build before this step's: clear_box's
      const std::size_t n_c = cleared.end > cleared.begin ? cleared.end - cleared.begin : 0;
      clear_balance_.record(t, n_threads, clear, share_size(n_c, u, T, clear_start_));
    }
    slab_balance_.starts(slab_start_);
    bin_balance_.starts(bin_start_);
    block_balance_.starts(block_start_);
    grid_balance_.starts(column_start_);
    clear_balance_.starts(clear_start_);
  }

  // The particles in slab t of this build (0 when this team did not build it).
  std::size_t slab_size(int t, int T) const {
    if (slab_begin_.size() != static_cast<std::size_t>(T) + 1) return 0;
    return column_offsets_[static_cast<std::size_t>(slab_begin_[static_cast<std::size_t>(t) + 1])] -
           column_offsets_[static_cast<std::size_t>(slab_begin_[static_cast<std::size_t>(t)])];
  }

  static void starts_from_shares(const std::vector<double>& shares, std::vector<double>& start) {
    start.assign(shares.size() + 1, 0.0);
    for (std::size_t t = 0; t < shares.size(); ++t) start[t + 1] = start[t] + std::max(shares[t], 0.0);
    const double total = start.back();
    for (double& x : start) x /= total;
    start.back() = 1.0;
  }

  static constexpr int axis = 0;
  static constexpr std::size_t calls_stride = 8;  // one cache line per thread's counter
  static constexpr std::uint64_t part_codes = 2048;  // a strip's progress codes per scatter: threads' parts + 1
  // Of the particles, before a slab boundary moves: under a third of a column (a sixtieth of the particles in 2D at
  // Δ = 0.01 m), so that a boundary follows its target to the nearest column. 0.02 held it up to 1.2 columns off,
  // and the thread with the larger slab kept 4 % more scatter time than its partner, which waited for it at the
  // scatters' barriers (docs/performance_threads.md).
  static constexpr double hysteresis = 0.005;

  // One thread's times, on a cache line of its own: this step's, the totals, and its last sync point and end.
  struct alignas(64) Account {
    ThreadTimes step;
    ThreadTimes total;
    double last_sync = 0.0;
    double finished = 0.0;
    int grid_updates = 0;  // since the last build: the first is steps 3–4, the second the remapped velocity
    double bin_busy = 0.0;  // this step's in build(): the weights, the counts, its part of the ordering
    double clear = 0.0;     // this step's clear (end_clear)
  };

  // The team's barrier (TeamBarrier), its wait added to the thread's account at `point`; returns when it left.
  double team_barrier(Account& account, SyncPoint point) const {
    const double arrived = seconds_now();
    barrier_->arrive_and_wait(team_size());
    const double left = seconds_now();
    account.step.wait(point, left - arrived);
    return left;
  }

  int order_q_;
  int width_;
  int n_strips_;
  int n_columns_;
  int n_rows_;  // cells along y: the stride of the z-index in order_columns_by_cell's key
  // The strip of a stencil whose first x-DOF is c, min(c / width_, n_strips_ − 1), for c < the x cells: a load
  // where the division was an idiv per particle, 3 % of a 2D q = 2 step (perf).
  std::vector<int> strip_of_first_;
  std::vector<std::size_t> offsets_;         // [strip]: where its particles start in order_ ([n_strips_]: n)
  std::vector<std::size_t> column_offsets_;  // [column]: where the particles whose stencil starts there start in order_
  std::vector<std::size_t> counts_;   // [thread · row_stride() + column]: particles of the thread's block in the column
  std::vector<std::size_t> cursors_;  // [thread · row_stride() + column]: where the thread puts its next one of it
  std::vector<int> column_of_;        // [particle]: the column its stencil starts in (the build's bin)
  std::vector<std::size_t> order_;
  bool ordered_ = false;
  std::vector<int> slab_begin_;  // T+1 column edges for the team that built it
  std::uint64_t n_builds_ = 0;
  std::vector<StencilBounds> stencil_bounds_;  // [thread]
  std::array<IndexBlock, 3> box_{};            // DOFs the stencils of the last build cover, per axis
  std::array<IndexBlock, 3> previous_box_{};   // those of the build before
  IndexBlock grid_columns_{};                  // the x-range of grid_box's hull of the two, before the split
  mutable std::vector<std::uint64_t> calls_;                // [thread · calls_stride]: scatters since the last build
  mutable std::vector<Account> accounts_;                   // [thread]
  double region_start_ = 0.0;
  bool fixed_shares_ = false;
  std::vector<double> slab_start_;   // T+1 cumulative shares for the slabs of the next build (empty: thread_block's)
  std::vector<double> block_start_;  // T+1 cumulative shares for the blocks (empty: thread_block)
  std::vector<double> bin_start_;    // the same for the build's blocks (bin_block)
  ThreadBalance slab_balance_;       // of the scatters, from their busy times
  ThreadBalance block_balance_;      // of the stress loop
  ThreadBalance bin_balance_;        // of the weights and the binning
  std::vector<double> column_start_; // T+1 cumulative shares of the grid updates' columns (empty: equal)
  ThreadBalance grid_balance_;       // of the grid updates, from their times
  std::vector<double> clear_start_;  // the same for the clear's (clear_box)
  ThreadBalance clear_balance_;      // of the clear, from its times
  // A thread's buffers for order_columns_by_cell.
  struct CellScratch {
    std::vector<std::size_t> starts;  // [key − the column's lowest + 1]: the counting sort's offsets
    std::vector<std::size_t> sorted;  // the column's part of the order, sorted
  };
  std::vector<CellScratch> cell_scratch_;  // [thread]
  mutable std::vector<int> visits_;  // [thread · (n_strips_ + 1) + k]: the k-th strip a scatter of the thread visits
  std::unique_ptr<std::atomic<std::uint64_t>[]> done_;      // [strip]: its progress in the last scatter (for_each_particle)
  std::unique_ptr<TeamBarrier> barrier_;                    // the step's barriers (a pointer: the schedule moves)
};

}  // namespace wcbsmpm
