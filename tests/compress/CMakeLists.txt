btfx_add_test_suite(btfx_compress_tests LABELS cpu SOURCES
  tensor_tests.cpp
  power_method_tests.cpp
  channel_compressor_tests.cpp
  polygon_compressor_tests.cpp
  refine_tests.cpp
  missing_tests.cpp
  tucker_tests.cpp
  factored_dc_tests.cpp
  subspace_tests.cpp
  LIBS btfx_compress btfx_bench)
