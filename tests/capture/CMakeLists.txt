btfx_add_test_suite(btfx_capture_tests LABELS cpu SOURCES
  format_tests.cpp
  render_tests.cpp
  synth_tests.cpp
  LIBS btfx_capture)
# synth_tests.cpp reads PLY files back with OpenMesh, whose templates trip GCC 12's maybe-uninitialized.
set_source_files_properties(synth_tests.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)

# A benchmark, not a test (timings never decide pass or fail): build it in a Release tree.
add_executable(btfx_capture_bench synth_bench.cpp)
target_link_libraries(btfx_capture_bench PRIVATE btfx_capture)
btfx_target_defaults(btfx_capture_bench)
