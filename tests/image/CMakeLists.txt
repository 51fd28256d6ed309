btfx_add_test_suite(btfx_image_tests LABELS cpu SOURCES
  image_data_tests.cpp
  image_diff_tests.cpp
  LIBS btfx_image OpenEXR::OpenEXR opencv_videoio)
