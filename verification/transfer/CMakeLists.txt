# label: transfer (see verification/README.md) — layer 2, single-particle transfers.
wcbsmpm_gtest(single_particle_transfer_test transfer
  single_particle_transfer_test.cpp
  single_particle_motion_test.cpp)
gtest_discover_tests(single_particle_transfer_test PROPERTIES LABELS transfer
  # One particle, ~1000 DOFs: OpenMP start-up would dominate, and the machine is shared.
  ENVIRONMENT OMP_NUM_THREADS=1)

# The stepper's fused passes and parallel region against the separate kernels (sets its own thread counts).
wcbsmpm_gtest(fused_passes_test transfer fused_passes_test.cpp)
gtest_discover_tests(fused_passes_test PROPERTIES LABELS transfer PROCESSORS 2)

# Many steps in one parallel region (Stepper::step_while): the doubles of one step at a time, the caller's Δt, no
# step after a failed one, an exception carried out of the region; 1–3 threads.
wcbsmpm_gtest(steps_in_one_region_test transfer steps_in_one_region_test.cpp)
gtest_discover_tests(steps_in_one_region_test PROPERTIES LABELS transfer PROCESSORS 2)

# The step's barrier (TeamBarrier): nobody leaves before all arrive, writes before it are seen after it; 1–4 threads;
# spin_until's spins before a yield by team size.
wcbsmpm_gtest(team_barrier_test transfer team_barrier_test.cpp)
gtest_discover_tests(team_barrier_test PROPERTIES LABELS transfer PROCESSORS 2)

# The stepper's reordering of the particles for locality: fields move with their particle, ids name them.
wcbsmpm_gtest(particle_order_test transfer particle_order_test.cpp)
gtest_discover_tests(particle_order_test PROPERTIES LABELS transfer ENVIRONMENT OMP_NUM_THREADS=1)

# The grid loops on the DOFs the stencils cover (StripSchedule::grid_box): particles moved across the grid.
wcbsmpm_gtest(grid_box_test transfer grid_box_test.cpp)
gtest_discover_tests(grid_box_test PROPERTIES LABELS transfer ENVIRONMENT OMP_NUM_THREADS=1)

# The separable walls through the stepper: a blob thrown at the ceiling falls back, one moving away from a side
# wall leaves it (both fail with the holding walls, which the tests also run), no particle crosses a wall by rounding.
wcbsmpm_gtest(wall_contact_test transfer wall_contact_test.cpp)
gtest_discover_tests(wall_contact_test PROPERTIES LABELS transfer ENVIRONMENT OMP_NUM_THREADS=1)

# The wall pressure sensors (issue 18): face weights against the B-spline integrals, the reactions' impulse against
# the momentum the fluid takes from the wall, a column at rest against the exact Tait pressure.
wcbsmpm_gtest(wall_pressure_test transfer wall_pressure_test.cpp)
gtest_discover_tests(wall_pressure_test PROPERTIES LABELS transfer ENVIRONMENT OMP_NUM_THREADS=1)

# The bed shear stress of walls.bed_drag: its law integrated exactly, and a blob sliding on the bed losing the
# traction's impulse through the stepper.
wcbsmpm_gtest(bed_drag_test transfer bed_drag_test.cpp)
gtest_discover_tests(bed_drag_test PROPERTIES LABELS transfer ENVIRONMENT OMP_NUM_THREADS=1)

# Runs of particles that share a stencil: the stepper's sort puts them next to one another (stable, by cell within
# a column, on one thread and two), and P2G on runs gives the doubles of one particle at a time.
wcbsmpm_gtest(stencil_runs_test transfer stencil_runs_test.cpp)
gtest_discover_tests(stencil_runs_test PROPERTIES LABELS transfer PROCESSORS 2)
