btfx_add_test_suite(btfx_compress_tests LABELS cpu SOURCES
  base_error_tests.cpp
  base_atomic_file_tests.cpp
  base_json_tests.cpp
  tensor_tests.cpp
  power_method_tests.cpp
  channel_compressor_tests.cpp
  btf_database_tests.cpp
  model_format_tests.cpp
  polygon_compressor_tests.cpp
  refine_tests.cpp
  missing_tests.cpp
  tucker_tests.cpp
  LIBS btfx_compress)
