# Acquisition: silhouettes, carving, ICP, textures, re-indexing, alpha, end to end on the small rig.
file(GLOB btfx_acquire_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_tests.cpp)
if(btfx_acquire_test_sources)
  btfx_add_test_suite(btfx_acquire_tests LABELS cpu SOURCES ${btfx_acquire_test_sources} LIBS btfx_acquire)
endif()

# A benchmark, not a test (timings never decide pass or fail): build it in a Release tree.
add_executable(btfx_geometry_bench geometry_bench.cpp)
target_link_libraries(btfx_geometry_bench PRIVATE btfx_acquire)
btfx_target_defaults(btfx_geometry_bench)
