btfx_add_test_suite(btfx_capture_tests LABELS cpu SOURCES
  format_tests.cpp
  render_tests.cpp
  synth_tests.cpp
  LIBS btfx_capture)
