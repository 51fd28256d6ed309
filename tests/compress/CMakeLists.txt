btfx_add_test_suite(btfx_compress_tests LABELS cpu SOURCES
  base_error_tests.cpp
  base_atomic_file_tests.cpp
  base_json_tests.cpp
  LIBS btfx_compress)
