# label: unit (see verification/README.md) — layer 1, the B-spline basis.
wcbsmpm_gtest(bspline_basis_test unit
  bspline_basis_properties_test.cpp
  bspline_evaluators_test.cpp)
gtest_discover_tests(bspline_basis_test PROPERTIES LABELS unit)
