btfx_add_test_suite(btfx_base_tests LABELS cpu SOURCES
  error_tests.cpp
  atomic_file_tests.cpp
  json_tests.cpp
  LIBS btfx_base)
