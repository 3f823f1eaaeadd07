# End-to-end solver checks on short, coarse dam-break runs (issue: the reference solver).
# T* = 1 is t = 1/√(9.81/0.3) = 0.1749 s.
# numerics.mass_threshold = 0 (only exactly empty DOFs are skipped): the default threshold compares m_I with a
# fraction of a particle's mass, and a DOF's share of it differs between the 2D stencil and the 3D stencil with
# its z layers, so the 3D run would skip other DOFs than the 2D one and the two could not agree to round-off.
wcbsmpm_case_run(dambreak_d004_2d dambreak_lobovsky_h300.toml LABELS smoke GROUP dambreak_d004
  SET domain.cell=0.04 time.end=0.175 output.vtu_dt=0.05 output.snapshot_times=[] numerics.mass_threshold=0)
wcbsmpm_case_run(dambreak_d004_3d dambreak_lobovsky_h300_3d.toml LABELS smoke GROUP dambreak_d004
  SET domain.cell=0.04 time.end=0.175 output.vtu_dt=0.05 output.snapshot_times=[] numerics.mass_threshold=0)
wcbsmpm_case_run(dambreak_d004_2d_2threads dambreak_lobovsky_h300.toml LABELS smoke THREADS 2 GROUP dambreak_d004
  SET domain.cell=0.04 time.end=0.175 output.vtu_dt=0.05 output.snapshot_times=[] numerics.mass_threshold=0)

wcbsmpm_gtest(dambreak_smoke_test smoke dambreak_smoke_test.cpp)
gtest_discover_tests(dambreak_smoke_test
  PROPERTIES LABELS smoke FIXTURES_REQUIRED dambreak_d004)
