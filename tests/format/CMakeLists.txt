btfx_add_test_suite(btfx_format_tests LABELS cpu SOURCES
  btf_database_tests.cpp
  model_format_tests.cpp
  LIBS btfx_format btfx_compress btfx_bench)
