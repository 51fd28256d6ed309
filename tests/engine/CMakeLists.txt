btfx_add_test_suite(btfx_engine_cpu_tests LABELS cpu SOURCES
  camera_tests.cpp
  sampling_tests.cpp
  rotation_fit_tests.cpp
  frame_plan_tests.cpp
  decode_prefetch_tests.cpp
  deformation_tests.cpp
  mesh_tests.cpp
  LIBS btfx_engine btfx_bench)

# GPU tests: lavapipe with the validation layer on. The Vulkan loader and lavapipe keep allocations
# past exit in modules they have unloaded, which LeakSanitizer cannot attribute, so leak checking is off
# for these (ASan's other checks and UBSan stay on); the CPU suites keep it.
btfx_add_test_suite(btfx_engine_gpu_tests LABELS gpu SOURCES
  device_tests.cpp
  shader_reflection_tests.cpp
  decode_pass_tests.cpp
  raster_tests.cpp
  model_decode_tests.cpp
  btf_model_tests.cpp
  shadow_map_tests.cpp
  LIBS btfx_engine btfx_bench
  ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)
