# label: unit (see verification/README.md) — layer 1, the B-spline basis.
wcbsmpm_gtest(bspline_basis_test unit
  bspline_basis_properties_test.cpp
  bspline_evaluators_test.cpp)
gtest_discover_tests(bspline_basis_test PROPERTIES LABELS unit)
# label: unit — `wcbsmpm bench`'s scaled case and table layout (no timing asserted).
wcbsmpm_gtest(cost_benchmark_test unit cost_benchmark_test.cpp)
gtest_discover_tests(cost_benchmark_test PROPERTIES LABELS unit)
