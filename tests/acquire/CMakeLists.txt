# Acquisition: silhouettes, carving, ICP, textures, re-indexing, alpha, end to end on the small rig.
file(GLOB btfx_acquire_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_tests.cpp)
if(btfx_acquire_test_sources)
  btfx_add_test_suite(btfx_acquire_tests LABELS cpu SOURCES ${btfx_acquire_test_sources} LIBS btfx_acquire)
endif()
