// Particle–grid transfers of one WC-BSMPM step, one kernel each (paper eqs. 5–14).
//
// The kernels share out their loops among the threads of a parallel region
// (thread_block, StripSchedule): called by every thread of the region
// (Stepper::step), they split the work and end in a barrier (compute_weights
// excepted); called outside one, they run on the calling thread.
#pragma once

#include "wcbsmpm/boundary.hpp"
#include "wcbsmpm/grid.hpp"
#include "wcbsmpm/lanes.hpp"
#include "wcbsmpm/particles.hpp"
#include "wcbsmpm/strip_schedule.hpp"
#include "wcbsmpm/weights.hpp"

#include <vector>

namespace wcbsmpm {

/// S_Ip and ∇S_Ip of every particle at its position x_p^k: each thread its
/// thread_block of the particles, no barrier at the end (StripSchedule::build
/// reads the same blocks, and its barriers publish the weights).
template <int Dim, int Order>
void compute_weights(const TensorBasis<Dim, Order>& basis, const Particles<Dim>& particles,
                     std::vector<ParticleWeights<Dim, Order>>& weights) {
  const IndexBlock mine = thread_block(particles.n_particles());
  for (std::size_t p = mine.begin; p < mine.end; ++p) basis.compute(particles.x_p[p], weights[p]);
}

/// Particles of a stencil run (for_each_stencil_run) that a scatter holds at most at once: a cell's in 3D
/// (2 × 2 × 2), twice a cell's in 2D.
inline constexpr std::size_t max_stencil_run = 8;

/// f(run, count) for the runs of particles[0, n) with the same stencil
/// (weights' first DOF): run[0, count) consecutive in that order, at most
/// MaxRun of them. A scatter holds a run's DOF records in registers
/// while it adds each particle's share in turn, so every DOF still gets its
/// contributions in the order of the particles: the same doubles as one
/// particle at a time, with one load and store of a record a run instead of a
/// particle.
template <std::size_t MaxRun = max_stencil_run, int Dim, int Order, class F>
__attribute__((always_inline)) inline void for_each_stencil_run(const std::vector<ParticleWeights<Dim, Order>>& weights,
                                                                const std::size_t* particles, std::size_t n, F&& f) {
  const auto same_stencil = [&](const std::array<int, Dim>& a, const std::array<int, Dim>& b) {
    bool same = true;
    for (std::size_t k = 0; k < Dim; ++k) same &= a[k] == b[k];  // not operator==: a call of memcmp
    return same;
  };
  for (std::size_t i = 0; i < n;) {
    const std::array<int, Dim>& first = weights[particles[i]].first;
    std::size_t j = i + 1;
    while (j < n && j - i < MaxRun && same_stencil(weights[particles[j]].first, first)) ++j;
    f(particles + i, j - i);
    i = j;
  }
}

/// Step 1–2: mass (eq. 5), momentum (numerator of eq. 6) and internal force
/// −Σ ∇S_Ip·σ_p V_p (eq. 7) on the DOFs, and the walls that fluid touches
/// (Grid::faces_touched_I). The body force of eq. 8,
/// Σ S_Ip m_p b, is m_I b for a uniform b and is added by update_grid().
/// The sums are added to those on the grid: scatter_particles_to_grid() on a
/// cleared grid (Grid::clear), or particles_to_grid(), which clears it first.
/// faces: the faces_touched() bits to record (SlipWalls::faces_in_contact_rule: the holding walls need none).
/// MaxRun: the particles that share a stencil added at once (for_each_stencil_run); any gives the same doubles.
template <int Dim, int Order, std::size_t MaxRun = max_stencil_run>
void scatter_particles_to_grid(const Particles<Dim>& particles, const std::vector<ParticleWeights<Dim, Order>>& weights,
                               const StripSchedule& schedule, Grid<Dim>& grid, std::uint8_t faces = 0xFF) {
  using Sums = typename Grid<Dim>::Sums;
  constexpr int f = Grid<Dim>::force_offset;
  constexpr int s = Order + 1;
  static_assert(Grid<Dim>::momentum_offset + Dim <= f && f + 4 == Sums::RowsAtCompileTime, "[m, mv] then [f, 0…]");
  const Vec<Dim> box_size = grid.size();
  // always_inline: into the schedule's strip loop. Left to GCC, how much of a particle's work it inlined there
  // changed with the loop around it: the 3D q = 2 step took 8 % longer with the same kernels (perf: G2P + remap).
  schedule.for_each_range([&](const std::size_t* range, std::size_t n) __attribute__((always_inline)) {
    for_each_stencil_run<MaxRun>(weights, range, n, [&](const std::size_t* run, std::size_t count) __attribute__((always_inline)) {
      // The grid's array and stride in locals of the run: the closure lives in the caller's frame, so the
      // compiler must assume that a store to a record changes what it captured, and would load both again for
      // every DOF.
      Sums* const sums_I = grid.sums_I.data();
      const std::size_t x_stride = grid.stride(0);
      // Each particle's [m, 0, mv] (2D) or [m, mv] (3D) and the columns of σV, padded to four lanes.
      Lanes4 mass_momentum[MaxRun], sigmaV_col[MaxRun][Dim];  // plain arrays: see Lanes4
      std::uint8_t touched = 0;
      for (std::size_t i = 0; i < count; ++i) {
        const std::size_t p = run[i];
        // The walls this particle's extent meets, on every DOF of its stencil (SlipWalls acts on those).
        touched |= faces & faces_touched(particles.x_p[p], particles.half_size_p[p], box_size);
        const double m_p = particles.m_p[p];
        const Vec<Dim> mv_p = m_p * particles.v_p[p];
        const Mat<Dim> sigmaV_p = particles.sigma_p[p] * particles.V_p[p];
        if constexpr (Dim == 2) {
          mass_momentum[i] = Lanes4{m_p, 0.0, mv_p[0], mv_p[1]};
          for (int k = 0; k < 2; ++k) sigmaV_col[i][k] = Lanes4{sigmaV_p(0, k), sigmaV_p(1, k), 0.0, 0.0};
        } else {
          mass_momentum[i] = Lanes4{m_p, mv_p[0], mv_p[1], mv_p[2]};
          for (int k = 0; k < 3; ++k) sigmaV_col[i][k] = Lanes4{sigmaV_p(0, k), sigmaV_p(1, k), sigmaV_p(2, k), 0.0};
        }
      }
      const ParticleWeights<Dim, Order>& w_run = weights[run[0]];
      if (touched)
        for_each_stencil_dof(grid, w_run, [&](DofIndex I, double, const auto&) { grid.faces_touched_I[I] |= touched; });
      // Row by row, the row's s records held in registers while each particle of the run adds to them:
      // σV·∇S_Ip = dS_x·(S_t σV e_x) + S_x·(Σ_k dS_t[k] σV e_{k+1}), on the record's two halves, [m, 0, mv] (2D) or
      // [m, mv] (3D), and [f, 0…]: lane by lane m += S_x S_t m_p, mv += S_x S_t m_p v_p and
      // f −= S_x Σ_k dS_t[k] σV e_{k+1} + dS_x S_t σV e_x, the padding lanes staying +0 (S_x ≥ 0). The force's two
      // products are summed in the order whose contraction into an FMA gives the doubles of the earlier per-field
      // (Eigen) form at q = 1, 2; the other order changes the state checksums.
      // (Unrolled by pragma: GCC left the loops over a rolled, and the records went through the stack, a
      // store-forwarding stall each, the run form 0.80–0.86x of the particle form at q = 2 and 3.)
      for_each_stencil_row_index<Dim, Order>(grid, grid.first_dof(w_run), [&](DofIndex I_row, int b, int c) {
        Lanes4 head[s], tail[s];
#pragma GCC unroll 8
        for (int a = 0; a < s; ++a) {
          const double* const sums = sums_I[Grid<Dim>::along_x(I_row, a, x_stride)].data();
          load_lanes(head[a], sums);
          load_lanes(tail[a], sums + f);
        }
        for (std::size_t i = 0; i < count; ++i) {
          const ParticleWeights<Dim, Order>& w = weights[run[i]];
          const RowFactors<Dim> row = stencil_row_factors(w, b, c);
          const Lanes4 mass_momentum_row = row.S_t * mass_momentum[i];
          const Lanes4 along_x = row.S_t * sigmaV_col[i][0];
          Lanes4 across = row.dS_t[0] * sigmaV_col[i][1];
          if constexpr (Dim == 3) across += row.dS_t[1] * sigmaV_col[i][2];
#pragma GCC unroll 8
          for (int a = 0; a < s; ++a) {
            const double S_x = w.S[0][a], dS_x = w.dS[0][a];
            head[a] += S_x * mass_momentum_row;
            tail[a] -= S_x * across + dS_x * along_x;
          }
        }
#pragma GCC unroll 8
        for (int a = 0; a < s; ++a) {
          double* const sums = sums_I[Grid<Dim>::along_x(I_row, a, x_stride)].data();
          store_lanes(sums, head[a]);
          store_lanes(sums + f, tail[a]);
        }
      });
    });
  });
}

/// Steps 1–2 on a grid cleared first.
template <int Dim, int Order>
void particles_to_grid(const Particles<Dim>& particles, const std::vector<ParticleWeights<Dim, Order>>& weights,
                       const StripSchedule& schedule, Grid<Dim>& grid) {
  grid.clear();
  scatter_particles_to_grid(particles, weights, schedule, grid);
}

/// Steps 1–2 with the body force summed over particles as written in eq. 8,
/// Σ S_Ip m_p b (for a non-uniform b; pair with the update_grid() without b).
template <int Dim, int Order>
void particles_to_grid(const Particles<Dim>& particles, const std::vector<ParticleWeights<Dim, Order>>& weights,
                       const StripSchedule& schedule, const Vec<Dim>& gravity, Grid<Dim>& grid) {
  particles_to_grid(particles, weights, schedule, grid);
  schedule.for_each_particle([&](std::size_t p) __attribute__((always_inline)) {
    const Vec<Dim> mb_p = particles.m_p[p] * gravity;
    for_each_stencil_dof(grid, weights[p], [&](DofIndex I, double S_Ip, const Vec<Dim>&) {
      grid.sums_I[I].template segment<Dim>(Grid<Dim>::force_offset) += S_Ip * mb_p;
    });
  });
}

/// Step 3–4: v_I = mv_I/m_I, a_I = (f_int_I + m_I b)/m_I (eqs. 8–9),
/// v_I^{k+1} = v_I + a_I Δt (eq. 10), then the slip walls stop the motion
/// into them (SlipWalls::stop_motion_into_walls) and, with walls.bed_drag,
/// the bed brakes the flow along it (SlipWalls::brake_on_bed). DOFs lighter than
/// mass_threshold (kg) are empty: zero velocity and acceleration. Each thread
/// of a region updates the DOFs of its `box` (StripSchedule::grid_box), then
/// the walls on them; no barrier (the callers below end in one).
template <int Dim>
void update_grid_dofs(double dt, double mass_threshold, const Vec<Dim>& gravity, const SlipWalls<Dim>& walls,
                      Grid<Dim>& grid, const DofBox<Dim>& box) {
  grid.for_each_dof(box, [&](DofIndex I) {
    const double m_I = grid.m_I(I);
    auto a_I = grid.a_I(I);
    auto v_I = grid.v_I(I);
    if (m_I > mass_threshold) {
      a_I = grid.f_I(I) / m_I + gravity;
      v_I = grid.mv_I(I) / m_I + dt * a_I;
    } else {
      a_I.setZero();
      v_I.setZero();
    }
  });
  walls.stop_motion_into_walls(grid.a_v_I, 0, Grid<Dim>::padded, dt, grid.faces_touched_I, box);
  walls.brake_on_bed(grid, dt, mass_threshold, box);
}

/// update_grid_dofs on each thread's `box`, then one barrier.
template <int Dim>
void update_grid(double dt, double mass_threshold, const Vec<Dim>& gravity, const SlipWalls<Dim>& walls, Grid<Dim>& grid,
                 const DofBox<Dim>& box) {
  update_grid_dofs(dt, mass_threshold, gravity, walls, grid, box);
#pragma omp barrier
}

/// update_grid_dofs on the schedule's grid_box, then its timed barrier
/// (StripSchedule::end_grid_update: the update counts as grid time, the
/// barrier's wait as waiting). The Stepper's form.
template <int Dim>
void update_grid(double dt, double mass_threshold, const Vec<Dim>& gravity, const SlipWalls<Dim>& walls, Grid<Dim>& grid,
                 const StripSchedule& schedule) {
  update_grid_dofs(dt, mass_threshold, gravity, walls, grid, schedule.grid_box(grid));
  schedule.end_grid_update();
}

/// The same on all DOFs, each thread of a region its Grid::thread_band.
template <int Dim>
void update_grid(double dt, double mass_threshold, const Vec<Dim>& gravity, const SlipWalls<Dim>& walls, Grid<Dim>& grid) {
  update_grid(dt, mass_threshold, gravity, walls, grid, grid.thread_band());
}

/// Steps 3–4 when f_I already holds the body force (eq. 8 summed over particles).
template <int Dim>
void update_grid(double dt, double mass_threshold, const SlipWalls<Dim>& walls, Grid<Dim>& grid) {
  update_grid(dt, mass_threshold, Vec<Dim>::Zero().eval(), walls, grid);
}

/// Eqs. 11–12 for particle p (FLIP): v_p += Δt Σ S_Ip a_I, x_p += Δt Σ S_Ip v_I^{k+1}.
template <int Dim, int Order>
inline void interpolate_grid_motion(const Grid<Dim>& grid, const ParticleWeights<Dim, Order>& w, double dt,
                                    Particles<Dim>& particles, std::size_t p) {
  using Motion = typename Grid<Dim>::Motion;
  // In locals, not read through `grid` at every DOF: the particle stores of the pass may alias the grid object.
  const Motion* const a_v_I = grid.a_v_I.data();
  const std::size_t x_stride = grid.stride(0);
  Motion a_v_p = Motion::Zero();  // [Σ S_Ip a_I, Σ S_Ip v_I^{k+1}]
  for_each_stencil_row(grid, w, [&](DofIndex I_row, double S_t, const auto&) {
    Motion a_v_row = Motion::Zero();
    for (int a = 0; a <= Order; ++a) a_v_row += w.S[0][a] * a_v_I[Grid<Dim>::along_x(I_row, a, x_stride)];
    a_v_p += S_t * a_v_row;
  });
  particles.v_p[p] += dt * a_v_p.template head<Dim>();
  particles.x_p[p] += dt * a_v_p.template segment<Dim>(Grid<Dim>::padded);
}

/// Step 5 for particle p: eqs. 11–12, then the gate contact at the new time
/// t_new (Gate::enforce) and the walls' (SlipWalls::keep_inside).
template <int Dim, int Order>
inline void grid_to_particle(const Grid<Dim>& grid, const ParticleWeights<Dim, Order>& w, double dt, const Gate& gate,
                             double t_new, const SlipWalls<Dim>& walls, Particles<Dim>& particles, std::size_t p) {
  const double x_old = particles.x_p[p][0];
  interpolate_grid_motion(grid, w, dt, particles, p);
  gate.enforce(x_old, particles.half_size_p[p][0], particles.x_p[p], particles.v_p[p], t_new);
  walls.keep_inside(particles.x_p[p], particles.v_p[p]);
}

/// Step 5 for every particle.
template <int Dim, int Order>
void grid_to_particles(const Grid<Dim>& grid, const std::vector<ParticleWeights<Dim, Order>>& weights, double dt,
                       const Gate& gate, double t_new, const SlipWalls<Dim>& walls, Particles<Dim>& particles) {
  const auto n = static_cast<std::ptrdiff_t>(particles.n_particles());
#pragma omp for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const auto p = static_cast<std::size_t>(i);
    grid_to_particle(grid, weights[p], dt, gate, t_new, walls, particles, p);
  }
}

/// Eqs. 11–12 alone for every particle (no gate, no wall contact).
template <int Dim, int Order>
void grid_to_particles(const Grid<Dim>& grid, const std::vector<ParticleWeights<Dim, Order>>& weights, double dt,
                       Particles<Dim>& particles) {
  const auto n = static_cast<std::ptrdiff_t>(particles.n_particles());
#pragma omp for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) interpolate_grid_motion(grid, weights[static_cast<std::size_t>(i)], dt, particles, static_cast<std::size_t>(i));
}

/// Step 6, the scatter of particle p (numerator of eq. 13): mv̄_I += S_Ip m_p v_p^{k+1}, with the weights of x_p^k.
template <int Dim, int Order>
inline void scatter_remapped_momentum(const Particles<Dim>& particles, const ParticleWeights<Dim, Order>& w,
                                      std::size_t p, Grid<Dim>& grid) {
  using Padded = typename Grid<Dim>::Padded;
  const Vec<Dim> mv = particles.m_p[p] * particles.v_p[p];
  Padded* const mv_bar_I = grid.mv_bar_padded_I.data();  // in locals: as in interpolate_grid_motion
  const std::size_t x_stride = grid.stride(0);
  if constexpr (Dim == 3) {
    // [m_p v_p, 0] built in a register (a Lanes4; an Eigen 4-vector built from the 3-vector went through the
    // stack, a store-forwarding stall a particle), the multiply-adds lane by lane as Eigen's.
    const Lanes4 mv_p{mv[0], mv[1], mv[2], 0.0};
    for_each_stencil_row(grid, w, [&](DofIndex I_row, double S_t, const auto&) {
      const Lanes4 mv_row = S_t * mv_p;
      for (int a = 0; a <= Order; ++a) {
        double* const mv_bar = mv_bar_I[Grid<Dim>::along_x(I_row, a, x_stride)].data();
        Lanes4 sum;
        load_lanes(sum, mv_bar);
        sum += w.S[0][a] * mv_row;
        store_lanes(mv_bar, sum);
      }
    });
  } else {
    for_each_stencil_row(grid, w, [&](DofIndex I_row, double S_t, const auto&) {
      const Padded mv_row = S_t * mv;
      for (int a = 0; a <= Order; ++a) mv_bar_I[Grid<Dim>::along_x(I_row, a, x_stride)] += w.S[0][a] * mv_row;
    });
  }
}

/// Step 6, the scatter of a run of particles that share a stencil
/// (for_each_stencil_run): scatter_remapped_momentum of each in turn, with the
/// run's DOF records held in registers (the same doubles).
template <int Dim, int Order>
inline void scatter_remapped_momentum(const Particles<Dim>& particles,
                                      const std::vector<ParticleWeights<Dim, Order>>& weights, const std::size_t* run,
                                      std::size_t count, Grid<Dim>& grid) {
  using Padded = typename Grid<Dim>::Padded;
  using Record = Lanes<Grid<Dim>::padded>;  // a Padded in registers
  constexpr int s = Order + 1;
  Padded* const mv_bar_I = grid.mv_bar_padded_I.data();  // in locals: as in interpolate_grid_motion
  const std::size_t x_stride = grid.stride(0);
  Record mv_p[max_stencil_run];  // m_p [v_p, 0…]
  for (std::size_t i = 0; i < count; ++i) {
    const Vec<Dim> mv = particles.m_p[run[i]] * particles.v_p[run[i]];
    if constexpr (Dim == 3)
      mv_p[i] = Record{mv[0], mv[1], mv[2], 0.0};
    else
      mv_p[i] = Record{mv[0], mv[1]};
  }
  for_each_stencil_row_index<Dim, Order>(grid, grid.first_dof(weights[run[0]]), [&](DofIndex I_row, int b, int c) {
    Record sum[s];
#pragma GCC unroll 8
    for (int a = 0; a < s; ++a) load_lanes(sum[a], mv_bar_I[Grid<Dim>::along_x(I_row, a, x_stride)].data());
    for (std::size_t i = 0; i < count; ++i) {
      const ParticleWeights<Dim, Order>& w = weights[run[i]];
      const Record mv_row = stencil_row_factors(w, b, c).S_t * mv_p[i];
#pragma GCC unroll 8
      for (int a = 0; a < s; ++a) sum[a] += w.S[0][a] * mv_row;
    }
#pragma GCC unroll 8
    for (int a = 0; a < s; ++a) store_lanes(mv_bar_I[Grid<Dim>::along_x(I_row, a, x_stride)].data(), sum[a]);
  });
}

/// Step 6 on the DOFs (eq. 13): v̄_I = mv̄_I / m_I, then the slip walls on
/// v̄_I (SlipWalls::stop_remapped_velocity: the contact step 4 decided); each
/// thread the DOFs of its box, as in update_grid_dofs(); no barrier.
template <int Dim>
void remapped_velocity_on_dofs(double mass_threshold, const SlipWalls<Dim>& walls, Grid<Dim>& grid, const DofBox<Dim>& box) {
  grid.for_each_dof(box, [&](DofIndex I) {
    const double m_I = grid.m_I(I);
    if (m_I > mass_threshold)
      grid.v_bar_padded_I[I] = grid.mv_bar_padded_I[I] / m_I;
    else
      grid.v_bar_padded_I[I].setZero();
  });
  walls.stop_remapped_velocity(grid.v_bar_padded_I, 0, grid.a_v_I, Grid<Dim>::padded, grid.faces_touched_I, box);
}

/// remapped_velocity_on_dofs on the schedule's grid_box, then its timed
/// barrier (StripSchedule::end_grid_update).
template <int Dim>
void remapped_velocity_on_grid(double mass_threshold, const SlipWalls<Dim>& walls, Grid<Dim>& grid,
                               const StripSchedule& schedule) {
  remapped_velocity_on_dofs(mass_threshold, walls, grid, schedule.grid_box(grid));
  schedule.end_grid_update();
}

/// Step 6 (eq. 13, MUSL remap): v̄_I = Σ m_p v_p^{k+1} S_Ip / m_I with the
/// weights of x_p^k, then the slip walls on v̄_I.
template <int Dim, int Order>
void remap_velocity(const Particles<Dim>& particles, const std::vector<ParticleWeights<Dim, Order>>& weights,
                    const StripSchedule& schedule, double mass_threshold, const SlipWalls<Dim>& walls,
                    Grid<Dim>& grid) {
  schedule.for_each_particle([&](std::size_t p) { scatter_remapped_momentum(particles, weights[p], p, grid); });
  remapped_velocity_on_grid(mass_threshold, walls, grid, schedule);
}

/// Steps 5 and 6 in one pass over the particles: each particle's update
/// (step 5) is followed at once by its remap scatter, which needs only its own
/// v_p^{k+1}. Step 5 reads a_I and v_I, step 6 writes mv̄_I, and every DOF
/// gets its contributions in the schedule's order: the same doubles, bit for
/// bit, as grid_to_particles() then remap_velocity(), with one pass less over
/// the particles and their weights.
template <int Dim, int Order>
void grid_to_particles_and_remap(const std::vector<ParticleWeights<Dim, Order>>& weights, const StripSchedule& schedule,
                                 double dt, const Gate& gate, double t_new, double mass_threshold,
                                 const SlipWalls<Dim>& walls, Particles<Dim>& particles, Grid<Dim>& grid) {
  schedule.for_each_range([&](const std::size_t* range, std::size_t n) __attribute__((always_inline)) {
    for_each_stencil_run(weights, range, n, [&](const std::size_t* run, std::size_t count) __attribute__((always_inline)) {
      for (std::size_t i = 0; i < count; ++i) grid_to_particle(grid, weights[run[i]], dt, gate, t_new, walls, particles, run[i]);
      scatter_remapped_momentum(particles, weights, run, count, grid);
    });
  });
  remapped_velocity_on_grid(mass_threshold, walls, grid, schedule);
}

/// Velocity gradient Σ_I v̄_I ⊗ ∇S_Ip at one particle (the sum inside eq. 14).
template <int Dim, int Order>
inline Mat<Dim> velocity_gradient(const Grid<Dim>& grid, const ParticleWeights<Dim, Order>& w) {
  // Row by row: Σ_a v̄ ⊗ ∇S = (S_t Σ_a dS_x v̄) e_xᵀ + Σ_k dS_t[k] (Σ_a S_x v̄) e_{k+1}ᵀ.
  // L is summed with padded columns (register-wide) and cut to Dim × Dim.
  using Padded = typename Grid<Dim>::Padded;
  const Padded* const v_bar_I = grid.v_bar_padded_I.data();  // in locals: as in interpolate_grid_motion
  const std::size_t x_stride = grid.stride(0);
  if constexpr (Dim == 2) {
    // Both column sums of a row in one register, [Σ_a dS_x v̄, Σ_a S_x v̄] += [dS_x, dS_x, S_x, S_x] ⊙ [v̄, v̄], and
    // both columns of L in another: lane by lane the multiply-adds of the form below, so the same doubles, in one
    // AVX2 multiply-add a DOF instead of two SSE ones (the stress kernel, 2D: 1.02×, 1.05×, 1.23× at q = 1, 2, 3).
    using Quad = Eigen::Matrix<double, 4, 1>;
    std::array<Quad, Order + 1> dS_S_x;
    for (int a = 0; a <= Order; ++a)
      dS_S_x[static_cast<std::size_t>(a)] << w.dS[0][a], w.dS[0][a], w.S[0][a], w.S[0][a];
    Quad L_cols = Quad::Zero();  // [L e_x, L e_y]
    for_each_stencil_row(grid, w, [&](DofIndex I_row, double S_t, const auto& dS_t) {
      Quad with_dS_S_x = Quad::Zero();
      for (int a = 0; a <= Order; ++a) {
        const Padded& v = v_bar_I[Grid<Dim>::along_x(I_row, a, x_stride)];
        with_dS_S_x += dS_S_x[static_cast<std::size_t>(a)].cwiseProduct(v.template replicate<2, 1>());
      }
      Quad row_factors;
      row_factors << S_t, S_t, dS_t[0], dS_t[0];
      L_cols += row_factors.cwiseProduct(with_dS_S_x);
    });
    return L_cols.reshaped(2, 2);
  }
  Eigen::Matrix<double, Grid<Dim>::padded, Dim> L = decltype(L)::Zero();
  for_each_stencil_row(grid, w, [&](DofIndex I_row, double S_t, const auto& dS_t) {
    Padded with_dS_x = Padded::Zero(), with_S_x = Padded::Zero();
    for (int a = 0; a <= Order; ++a) {
      const Padded& v = v_bar_I[Grid<Dim>::along_x(I_row, a, x_stride)];
      with_dS_x += w.dS[0][a] * v;
      with_S_x += w.S[0][a] * v;
    }
    L.col(0) += S_t * with_dS_x;
    for (int k = 1; k < Dim; ++k) L.col(k) += dS_t[static_cast<std::size_t>(k - 1)] * with_S_x;
  });
  return L.template topRows<Dim>();
}

/// Steps 7–9 for particle p: Δε_p = Δt/2 (L + Lᵀ) (eq. 14),
/// ρ_p ← ρ_p/(1 + tr Δε_p), V_p = m_p/ρ_p, and the stress of the fluid model
/// (eqs. 15–16) with ε̇ = Δε/Δt.
template <int Dim, int Order, class Fluid>
inline void update_particle_stress(const Grid<Dim>& grid, const ParticleWeights<Dim, Order>& w, double dt,
                                   const Fluid& fluid, Particles<Dim>& particles, std::size_t p) {
  const Mat<Dim> L = velocity_gradient(grid, w);
  const Mat<Dim> strain_rate = 0.5 * (L + L.transpose());  // Δε_p / Δt
  const double rho = particles.rho_p[p] / (1.0 + dt * strain_rate.trace());
  particles.rho_p[p] = rho;
  particles.V_p[p] = particles.m_p[p] / rho;
  const double P = fluid.pressure(rho);
  particles.pressure_p[p] = P;
  particles.sigma_p[p] = fluid.template stress<Dim>(P, strain_rate);
}

/// Particles per call of update_particle_stresses(): four register-wide
/// lanes of AVX2 twice.
inline constexpr std::size_t stress_batch = 8;

/// Steps 7–9 for the particles p[0, count), count ≤ stress_batch: the same
/// doubles as update_particle_stress() on each. The velocity gradients and
/// strain rates (eq. 14) come first, particle by particle; then ρ_p, V_p and
/// the pressure (eq. 16) of the whole batch, lane by lane in loops of
/// stress_batch (unused lanes: ρ = m = 1, no strain), so that the three
/// divisions and the power run register-wide instead of as one dependency
/// chain per particle; then the stresses (eq. 15).
template <int Dim, int Order, class Fluid>
inline void update_particle_stresses(const Grid<Dim>& grid, const std::vector<ParticleWeights<Dim, Order>>& weights,
                                     double dt, const Fluid& fluid, Particles<Dim>& particles,
                                     const std::array<std::size_t, stress_batch>& p, std::size_t count) {
  std::array<Mat<Dim>, stress_batch> strain_rate;  // Δε_p / Δt
  std::array<double, stress_batch> trace, rho, mass, V, P;
  for (std::size_t b = 0; b < stress_batch; ++b) {
    if (b < count) {
      const Mat<Dim> L = velocity_gradient(grid, weights[p[b]]);
      strain_rate[b] = 0.5 * (L + L.transpose());
      trace[b] = strain_rate[b].trace();
      rho[b] = particles.rho_p[p[b]];
      mass[b] = particles.m_p[p[b]];
    } else {
      trace[b] = 0.0;
      rho[b] = mass[b] = 1.0;
    }
  }
  for (std::size_t b = 0; b < stress_batch; ++b) {
    rho[b] = rho[b] / (1.0 + dt * trace[b]);  // ρ_p/(1 + tr Δε_p)
    V[b] = mass[b] / rho[b];
  }
  fluid.pressures(rho, P);
  for (std::size_t b = 0; b < count; ++b) {
    particles.rho_p[p[b]] = rho[b];
    particles.V_p[p[b]] = V[b];
    particles.pressure_p[p[b]] = P[b];
    particles.sigma_p[p[b]] = fluid.template stress<Dim>(P[b], strain_rate[b]);
  }
}

/// Steps 7–9 for every particle.
template <int Dim, int Order, class Fluid>
void update_stress(const Grid<Dim>& grid, const std::vector<ParticleWeights<Dim, Order>>& weights, double dt,
                   const Fluid& fluid, Particles<Dim>& particles) {
  const auto n = static_cast<std::ptrdiff_t>(particles.n_particles());
#pragma omp for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const auto p = static_cast<std::size_t>(i);
    update_particle_stress(grid, weights[p], dt, fluid, particles, p);
  }
}

}  // namespace wcbsmpm
