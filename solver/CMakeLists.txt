# The solver library (the method, its I/O and its run loop; linked once by the CLI, the tests and the benchmarks)
# and the wcbsmpm executable (its `bench` verb is bench/'s harness).

# Version header, regenerated at every build so the git hash is never stale.
set(WCBSMPM_VERSION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/wcbsmpm/version.hpp)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _build_type_upper)
add_custom_target(wcbsmpm_version
  COMMAND ${CMAKE_COMMAND}
    -DOUTPUT=${WCBSMPM_VERSION_HEADER}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DVERSION=${PROJECT_VERSION}
    -DCOMPILER=${CMAKE_CXX_COMPILER_ID}-${CMAKE_CXX_COMPILER_VERSION}
    -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    "-DFLAGS=${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_build_type_upper}} ${WCBSMPM_CXX_FLAGS_PROJECT}"
    -P ${PROJECT_SOURCE_DIR}/solver/write_version.cmake
  BYPRODUCTS ${WCBSMPM_VERSION_HEADER}
  COMMENT "version header")

# The case loader alone (TOML + --set overrides → CaseConfig) and a run's description (run.json from its manifest):
# what the fuzzers and the validation tool link, without the kernels.
add_library(wcbsmpm_case src/case_config.cpp src/run_description.cpp)
target_include_directories(wcbsmpm_case PUBLIC include)
target_link_libraries(wcbsmpm_case PUBLIC nlohmann_json::nlohmann_json PRIVATE fmt::fmt tomlplusplus::tomlplusplus wcbsmpm_warnings)

add_library(wcbsmpm_solver
  src/bspline_basis.cpp
  src/checkpoint.cpp
  src/gauss_legendre.cpp
  src/grid.cpp
  src/log.cpp
  src/output.cpp
  src/runner.cpp
  src/setup.cpp
  src/stepper_2d.cpp
  src/stepper_3d.cpp
  src/wall_pressure.cpp)
add_dependencies(wcbsmpm_solver wcbsmpm_version)
target_include_directories(wcbsmpm_solver PUBLIC include ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(wcbsmpm_solver
  PUBLIC wcbsmpm_case Eigen3::Eigen OpenMP::OpenMP_CXX fmt::fmt
  PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json wcbsmpm_warnings)
target_sources(wcbsmpm_solver PRIVATE src/knot_vector.cpp)
target_compile_definitions(wcbsmpm_solver PRIVATE WCBSMPM_OPENMP=1)

add_executable(wcbsmpm app/wcbsmpm.cpp)
target_link_libraries(wcbsmpm PRIVATE wcbsmpm_solver wcbsmpm_bench_harness CLI11::CLI11 fmt::fmt wcbsmpm_warnings)

include(GNUInstallDirs)
install(TARGETS wcbsmpm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
