# The bench library: Table 2's row statistics and its row list, the demo's compression stage and its
# report, the bench report's check and held-back captures, and (on the GPU) the frame-time benchmark's rows.
btfx_add_test_suite(btfx_bench_tests LABELS cpu SOURCES
  table2_bench_tests.cpp
  demo_tests.cpp
  fidelity_tests.cpp
  report_tests.cpp
  LIBS btfx_bench btfx_capture)

btfx_add_test_suite(btfx_bench_gpu_tests LABELS gpu SOURCES
  render_bench_tests.cpp
  LIBS btfx_bench
  ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)
