btfx_add_test_suite(btfx_scene_tests LABELS cpu SOURCES
  scene_reader_tests.cpp
  LIBS btfx_scene)
