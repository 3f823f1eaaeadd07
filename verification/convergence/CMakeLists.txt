# label: convergence — observed orders of accuracy on problems with exact solutions (issue 5; see README.md here).
#
# Each refinement study runs once as a CTest fixture (convergence_runs, one
# thread) into ${WCBSMPM_RUNS_DIR}/convergence/<study>/ and writes its
# ConvergenceStudy tables there (CSV, for the report); the gtest checks read
# them. Studies are independent, so `ctest -L convergence -j2` overlaps them.

add_executable(convergence_runs convergence_runs.cpp standing_wave.cpp hydrostatic_pressure.cpp)
target_link_libraries(convergence_runs PRIVATE wcbsmpm_verification_support CLI11::CLI11 fmt::fmt wcbsmpm_warnings)

set(_runs ${WCBSMPM_RUNS_DIR}/convergence)
set(_wave ${WCBSMPM_CASES_DIR}/acoustic_standing_wave.toml)
set(_column ${WCBSMPM_CASES_DIR}/hydrostatic_column.toml)

# convergence_study(NAME ARGS...): one run of `convergence_runs ARGS --out runs/convergence/NAME`.
# All studies set up the one fixture convergence_studies: gtest_discover_tests
# would split a list of fixture names into separate property arguments.
# Each study is also listed as "NAME ARGS..." in studies.txt here, from which reports/generate_report.sh --quick
# runs its reduced study (convergence_runs ARGS --coarsest 3).
set(_studies "")
function(convergence_study name)
  add_test(NAME convergence.run.${name}
    COMMAND convergence_runs ${ARGN} --out ${_runs}/${name} --threads 1)
  set_tests_properties(convergence.run.${name} PROPERTIES
    FIXTURES_SETUP convergence_studies LABELS convergence PROCESSORS 1 ENVIRONMENT OMP_NUM_THREADS=1)
  list(JOIN ARGN " " _args)
  set(_studies "${_studies}${name} ${_args}\n" PARENT_SCOPE)
endfunction()

# 1. Acoustic standing wave, small amplitude (A/c = 1e-7), N = 32 … 256, CFL 0.1,
#    measured at T/4 and T; N = 128 rerun at CFL 0.05 (the time-step check).
set(_small wave --case ${_wave} --levels 32,64,128,256 --times 0.25,1 --tags T4,T --cfl 0.1)
convergence_study(wave_q1_uniform_ppc2 ${_small} --order 1 --ppc 2 --check-level 128)
convergence_study(wave_q2_uniform_ppc2 ${_small} --order 2 --ppc 2 --check-level 128)
# q = 3: the paper's clamped configuration (particles at sub-box centres) per
# ppc, and the wall-quadrature fix (block[].placement = "gauss").
foreach(ppc 2 3 4)
  convergence_study(wave_q3_uniform_ppc${ppc} ${_small} --order 3 --ppc ${ppc})
endforeach()
convergence_study(wave_q3_gauss_ppc2 ${_small} --order 3 --ppc 2 --placement gauss --check-level 128)
convergence_study(wave_q3_gauss_ppc3 ${_small} --order 3 --ppc 3 --placement gauss)

# 2. Grid crossing: displacement amplitude A/ω = L/64 (2 to 16 times Δ/4 over
#    the levels, A = 4.9 m/s, A/c = 0.05), against the Lagrangian1D reference
#    with 2048 cells; measured at T/4, T/2 and T (the wave breaks at ≈ 1.6 T).
set(_crossing wave --case ${_wave} --levels 32,64,128,256 --times 0.25,0.5,1 --tags T4,T2,T --cfl 0.1
  --displacement-amplitude 0.015625 --reference-cells 2048)
convergence_study(crossing_q1_uniform_ppc2 ${_crossing} --order 1 --ppc 2)
convergence_study(crossing_q2_uniform_ppc2 ${_crossing} --order 2 --ppc 2)

# 3. Hydrostatic pressure, Δ = 0.04 … 0.005 m, to 0.05 s (four periods 4h/c of
#    the column's slowest acoustic mode) from the exact Tait column; q = 1
#    also from the case file's own (linear-pressure) start (3 levels show its floor).
set(_hydro hydrostatic --case ${_column} --cells 0.04,0.02,0.01,0.005 --end 0.05)
convergence_study(hydrostatic_q1_uniform_ppc2 ${_hydro} --order 1 --start tait)
convergence_study(hydrostatic_q2_uniform_ppc2 ${_hydro} --order 2 --start tait)
convergence_study(hydrostatic_q3_uniform_ppc2 ${_hydro} --order 3 --start tait)
convergence_study(hydrostatic_q3_gauss_ppc2 ${_hydro} --order 3 --start tait --placement gauss)

# Written only when the list changes (the main job reruns its reduced study when this file is newer than its tables).
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/studies.txt.new "${_studies}")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/studies.txt.new ${CMAKE_CURRENT_BINARY_DIR}/studies.txt COPYONLY)

# The helpers are checked before they judge anything.
wcbsmpm_gtest(convergence_study_test convergence convergence_study_test.cpp)
gtest_discover_tests(convergence_study_test PROPERTIES LABELS convergence)
wcbsmpm_gtest(lagrangian_1d_test convergence lagrangian_1d_test.cpp)
gtest_discover_tests(lagrangian_1d_test PROPERTIES LABELS convergence)

# The checks of the studies, and the literature claims L1, L2 (JSON for the report).
wcbsmpm_gtest(convergence_order_test convergence
  acoustic_convergence_test.cpp grid_crossing_test.cpp hydrostatic_convergence_test.cpp literature_claims_test.cpp
  study_results.cpp)
target_link_libraries(convergence_order_test PRIVATE nlohmann_json::nlohmann_json)
gtest_discover_tests(convergence_order_test NO_PRETTY_VALUES PROPERTIES LABELS convergence FIXTURES_REQUIRED convergence_studies)
