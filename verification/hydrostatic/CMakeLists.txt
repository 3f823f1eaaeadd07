# label: hydrostatic (see verification/README.md) — layer 3, the hydrostatic column and the q = 3 wall-quadrature pitfall.
#
# Each run is a CTest fixture (the CLI, once); the gtest checks read its
# probes.csv, manifest.json and the CSV snapshots at t = 0 and 0.5 s.
#
# Sanitizer-sized (WCBSMPM_SANITIZER_SIZED, set by the debug-asan preset): ASan + UBSan make the solver about 16
# times slower (q = 1, Δ = 0.04 m column: 1.5 s Release, 24.6 s sanitised), and the full label would take about 28
# min on 2 cores. That build looks for memory errors and undefined behaviour on every code path of the label, not
# for the physics verdicts, which the Release ctest gives at full size: it runs every check of the column and the
# settling start, with the same tolerances, on shorter runs — the column to 0.05 s (4 acoustic periods 4h/c) instead
# of 0.5 s, Δ = 0.04 and 0.02 m (no 0.01 m), the settling start to 0.12 s (10 periods; its check reads the last 0.1
# s) instead of 2 s, the paper's q = 3 layout to 0.1 s (its circulation needs that long to grow more at Δ = 0.02 m
# than at 0.04 m: at 0.05 s it is still 0.013 against 0.014 m/s) — and leaves out the one-cell slab, whose finding
# needs 0.2 s of growth (the three slab runs took 305 s sanitised, the q = 3 column at Δ = 0.02 m to 0.1 s 158 s:
# the longest tests of the step; the slab's 3D q = 3 code paths run sanitised in the transfer label's wall tests).
if(WCBSMPM_SANITIZER_SIZED)
  set(_column_end 0.05)
  set(_paper_end 0.1)
  set(_settling_end 0.12)
  set(_cells 004 002)
  set(_finest_cell 0.02)
else()
  set(_column_end 0.5)
  set(_paper_end 0.5)
  set(_settling_end 2.0)
  set(_cells 004 002 001)
  set(_finest_cell 0.01)
endif()
set(_snap output.snapshot_times=[0,${_column_end}] output.snapshot_csv=true time.end=${_column_end})
set(_paper_snap output.snapshot_times=[0,${_paper_end}] output.snapshot_csv=true time.end=${_paper_end})
set(_run_sizes WCBSMPM_COLUMN_END_S=${_column_end} WCBSMPM_PAPER_COLUMN_END_S=${_paper_end}
               WCBSMPM_SETTLING_END_S=${_settling_end}
               WCBSMPM_FINEST_CELL_M=${_finest_cell})
# The q = 3 fix (verification/README.md): Gauss–Legendre placement, 3 particles per cell per axis.
set(_q3_fix "block[0].placement=\"gauss\"" block[0].ppc=3)
set(_cell_004 0.04)
set(_cell_002 0.02)
set(_cell_001 0.01)

# Runs join a fixture GROUP; each group of checks requires its group
# (gtest_discover_tests cannot pass a list of fixtures).
foreach(d IN LISTS _cells)
  # At-rest start, q = 1 and 2 in the paper's configuration (2 particles per
  # cell per axis at the centres of equal sub-boxes), q = 3 in the fixed one
  # (_q3_fix; verification/README.md, "The q = 3 pitfall").
  foreach(q 1 2)
    wcbsmpm_case_run(hydrostatic_q${q}_d${d} hydrostatic_column.toml LABELS hydrostatic GROUP hydrostatic_at_rest
      SET basis.order=${q} domain.cell=${_cell_${d}} ${_snap})
  endforeach()
  wcbsmpm_case_run(hydrostatic_q3_d${d} hydrostatic_column.toml LABELS hydrostatic GROUP hydrostatic_at_rest
    SET basis.order=3 domain.cell=${_cell_${d}} ${_q3_fix} ${_snap})
endforeach()

# The paper's configuration at q = 3: the defect, characterised at Δ = 0.04 and
# 0.02 m (Δ = 0.01 m, 80 s more on a loaded machine, is measured once and
# reported in verification/README.md).
foreach(d 004 002)
  wcbsmpm_case_run(hydrostatic_q3_paper_d${d} hydrostatic_column.toml LABELS hydrostatic GROUP hydrostatic_q3_paper
    SET basis.order=3 domain.cell=${_cell_${d}} ${_paper_snap})
endforeach()

# Settling start (uniform density ρ0, P = 0 everywhere) at Δ = 0.04 m to 2 s,
# kinetic energy sampled every millisecond (the acoustic period is 4h/c = 12 ms).
foreach(q 1 2 3)
  set(_placement)
  if(q EQUAL 3)
    set(_placement ${_q3_fix})
  endif()
  wcbsmpm_case_run(settling_q${q}_d004 hydrostatic_column.toml LABELS hydrostatic GROUP hydrostatic_settling
    SET basis.order=${q} domain.cell=0.04 "block[0].density=\"uniform\"" ${_placement}
        time.end=${_settling_end} output.dt=0.001)
endforeach()

# Reading a run's outputs and the reference profiles, shared by the checks below.
add_library(wcbsmpm_hydrostatic_support STATIC run_outputs.cpp)
target_link_libraries(wcbsmpm_hydrostatic_support PUBLIC wcbsmpm_verification_support PRIVATE nlohmann_json::nlohmann_json wcbsmpm_warnings)

# Each group of checks waits only for the runs it reads.
wcbsmpm_gtest(hydrostatic_column_test hydrostatic hydrostatic_column_test.cpp)
target_link_libraries(hydrostatic_column_test PRIVATE wcbsmpm_hydrostatic_support)
target_compile_definitions(hydrostatic_column_test PRIVATE ${_run_sizes})
gtest_discover_tests(hydrostatic_column_test PROPERTIES LABELS hydrostatic FIXTURES_REQUIRED hydrostatic_at_rest)

wcbsmpm_gtest(paper_cubic_configuration_test hydrostatic paper_cubic_configuration_test.cpp)
target_link_libraries(paper_cubic_configuration_test PRIVATE wcbsmpm_hydrostatic_support)
target_compile_definitions(paper_cubic_configuration_test PRIVATE ${_run_sizes})
gtest_discover_tests(paper_cubic_configuration_test PROPERTIES LABELS hydrostatic FIXTURES_REQUIRED hydrostatic_q3_paper)

wcbsmpm_gtest(settling_column_test hydrostatic settling_column_test.cpp)
target_link_libraries(settling_column_test PRIVATE wcbsmpm_hydrostatic_support)
target_compile_definitions(settling_column_test PRIVATE ${_run_sizes})
gtest_discover_tests(settling_column_test PROPERTIES LABELS hydrostatic FIXTURES_REQUIRED hydrostatic_settling)

# The mechanism of the q = 3 defect and the placement option that fixes it, in process (no run needed).
wcbsmpm_gtest(wall_quadrature_test hydrostatic wall_quadrature_test.cpp particle_placement_test.cpp)
gtest_discover_tests(wall_quadrature_test PROPERTIES LABELS hydrostatic)

if(NOT WCBSMPM_SANITIZER_SIZED)
  # The one-cell slab in tension (issue 17, verification/README.md "The one-cell slab"): the same column at rest
  # hanging in tension and standing in compression, q = 3 and q = 2, to 0.2 s.
  wcbsmpm_case_run(slab_tension_q3 tension_slab_3d.toml LABELS hydrostatic GROUP slab_tension)
  wcbsmpm_case_run(slab_compression_q3 tension_slab_3d.toml LABELS hydrostatic GROUP slab_tension
    SET "gravity=[0.0,-500.0,0.0]")
  wcbsmpm_case_run(slab_tension_q2 tension_slab_3d.toml LABELS hydrostatic GROUP slab_tension SET basis.order=2)
  wcbsmpm_gtest(slab_tension_test hydrostatic slab_tension_test.cpp)
  gtest_discover_tests(slab_tension_test PROPERTIES LABELS hydrostatic FIXTURES_REQUIRED slab_tension)
endif()
