btfx_add_test_suite(btfx_scene_tests LABELS cpu SOURCES
  scene_reader_tests.cpp
  gltf_mesh_tests.cpp
  view_script_tests.cpp
  LIBS btfx_scene)

btfx_add_test_suite(btfx_scene_gpu_tests LABELS gpu SOURCES
  scene_shadow_tests.cpp
  scene_texture_tests.cpp
  viewer_tests.cpp
  LIBS btfx_scene btfx_compress
  ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)
