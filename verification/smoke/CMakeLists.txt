# End-to-end solver checks on short, coarse dam-break runs (issue: the reference solver).
# T* = 1 is t = 1/√(9.81/0.3) = 0.1749 s.
wcbsmpm_case_run(dambreak_d004_2d dambreak_lobovsky_h300.toml LABELS smoke GROUP dambreak_d004
  SET domain.cell=0.04 time.end=0.175 output.vtu_dt=0.05 output.snapshot_times=[])
wcbsmpm_case_run(dambreak_d004_3d dambreak_lobovsky_h300_3d.toml LABELS smoke GROUP dambreak_d004
  SET domain.cell=0.04 time.end=0.175 output.vtu_dt=0.05 output.snapshot_times=[])
wcbsmpm_case_run(dambreak_d004_2d_2threads dambreak_lobovsky_h300.toml LABELS smoke THREADS 2 GROUP dambreak_d004
  SET domain.cell=0.04 time.end=0.175 output.vtu_dt=0.05 output.snapshot_times=[])

wcbsmpm_gtest(dambreak_smoke_test smoke dambreak_smoke_test.cpp)
gtest_discover_tests(dambreak_smoke_test
  PROPERTIES LABELS smoke FIXTURES_REQUIRED dambreak_d004)
