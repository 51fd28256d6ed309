btfx_add_test_suite(btfx_capture_tests LABELS cpu SOURCES
  format_tests.cpp
  render_tests.cpp
  synth_tests.cpp
  LIBS btfx_capture)

# A benchmark, not a test (timings never decide pass or fail): build it in a Release tree.
add_executable(btfx_capture_bench synth_bench.cpp)
target_link_libraries(btfx_capture_bench PRIVATE btfx_capture)
btfx_target_defaults(btfx_capture_bench)
